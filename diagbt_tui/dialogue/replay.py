"""Playing a transcript on a session and checking its expectations.

The session comes from the caller (the replay command builds the world and memory), so
this module stays in the core. `play` yields one `TurnResult` per turn, in order, so
the command can print as it goes; `check_expect` is the whole meaning of `expect:`.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui.dialogue.session import Reply, Session
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.transcript import (
    MAX_IDLE_SECONDS,
    SKILLS_FOLDER_RE,
    ExpectTurn,
    MoveTurn,
    Transcript,
    Turn,
    UserTurn,
    WaitTurn,
    skill_digest,
    world_digest,
)
from diagbt_tui.dialogue.world_access import DialogueWorld
from diagbt_tui.errors import DiagbtError, FileFormatError


@dataclass
class TurnResult:
    """What happened on one turn; `failures` is empty when every check held."""

    index: int
    turn: Turn
    replies: list[Reply] = field(default_factory=list)
    sim_time: float = 0.0
    status: str = "NONE"
    failures: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.failures

    def to_dict(self) -> dict[str, Any]:
        turn = self.turn
        out: dict[str, Any] = {"turn": self.index + 1, "sim_seconds": round(self.sim_time, 2),
                               "status": self.status}
        if isinstance(turn, UserTurn):
            out["user"] = turn.text
        elif isinstance(turn, WaitTurn):
            out["wait"] = "idle" if turn.idle else turn.seconds
        elif isinstance(turn, MoveTurn):
            out["move"] = {"thing": turn.thing, "to": turn.to}
        else:
            out["expect"] = dict(turn.checks)
            out["ok"] = self.ok
        if self.replies:
            out["robot"] = [r.to_dict() for r in self.replies]
        if self.failures:
            out["failures"] = self.failures
        return out


def play(session: Session, transcript: Transcript, strict: bool = False) -> Iterator[TurnResult]:
    """Run every turn of `transcript` on `session`, yielding results as they happen."""
    heard: list[Reply] = list(session.startup)
    for index, turn in enumerate(transcript.turns):
        result = TurnResult(index, turn)
        if isinstance(turn, UserTurn):
            if turn.at is not None and turn.at > session.sim_time:
                session.step(turn.at - session.sim_time)
            session.pop_events()
            result.replies = session.say(turn.text)
            heard = list(result.replies)
            if strict and turn.robot is not None:
                said = " ".join(r.text for r in result.replies)
                if said.strip() != turn.robot.strip():
                    result.failures.append(f"robot said {said!r}, recorded {turn.robot!r}")
        elif isinstance(turn, WaitTurn):
            if turn.idle:
                if not session.run_until_idle(MAX_IDLE_SECONDS) and strict:
                    result.failures.append(f"still busy after {MAX_IDLE_SECONDS:g} sim seconds")
            else:
                session.step(turn.seconds or 0.0)
            result.replies = session.pop_events()
            heard += result.replies
        elif isinstance(turn, MoveTurn):
            result.failures = move_thing(session.world, turn)
        else:
            result.failures = check_expect(session, turn, heard)
        result.sim_time = session.sim_time
        result.status = session.status
        yield result


def move_thing(world: DialogueWorld, turn: MoveTurn) -> list[str]:
    """Move the thing as the turn says; the reason as a failure when the world refuses."""
    try:
        world.move_thing(turn.thing, turn.to)
    except DiagbtError as err:
        return [f"move: {err}"]
    return []


def check_expect(session: Session, turn: ExpectTurn, heard: Sequence[Reply]) -> list[str]:
    """Every way the state differs from `turn.checks` (empty: all hold)."""
    checks = turn.checks
    failures: list[str] = []
    if "reply" in checks:
        failures += _check_reply(checks["reply"], heard)
    if "startup" in checks:
        failures += _check_reply(checks["startup"], session.startup, "at start")
    if "status" in checks:
        want = str(checks["status"]).upper()
        if session.status != want:
            failures.append(f"status is {session.status}, expected {want}")
    if "world" in checks:
        failures += _subset("world", checks["world"], session.facts())
    if "skills" in checks:
        failures += _check_skills(session, checks["skills"])
    if "tree" in checks:
        failures += _check_tree(session, checks["tree"])
    if "asked" in checks:
        asked = session.pending is not None
        if bool(checks["asked"]) != asked:
            failures.append("a question is pending" if asked else "no question is pending")
    return failures


def _check_reply(want: Any, heard: Sequence[Reply], where: str = "") -> list[str]:
    if not isinstance(want, Mapping):
        want = {"contains": want}
    kind = want.get("kind")
    contains = want.get("contains")
    needles = [contains] if isinstance(contains, str) else list(contains or [])
    for reply in heard:
        if kind is not None and reply.kind != kind:
            continue
        if all(str(n).lower() in reply.text.lower() for n in needles):
            return []
    said = " | ".join(f"{r.kind}: {r.text}" for r in heard) or "nothing"
    what = f"a {kind} reply" if kind else "a reply"
    if needles:
        what += " containing " + ", ".join(repr(n) for n in needles)
    return [f"expected {what}{' ' + where if where else ''}; the robot said: {said}"]


def _subset(path: str, want: Any, have: Any) -> list[str]:
    if isinstance(want, Mapping) and set(want) == {"not"}:
        return [f"{path} is {have!r}, expected anything else"] if have == want["not"] else []
    if isinstance(want, Mapping):
        if not isinstance(have, Mapping):
            return [f"{path} is {have!r}, expected {dict(want)!r}"]
        out: list[str] = []
        for key, value in want.items():
            if key not in have:
                out.append(f"{path}.{key} is missing")
            else:
                out += _subset(f"{path}.{key}", value, have[key])
        return out
    if isinstance(want, (int, float)) and isinstance(have, (int, float)) and not isinstance(
            want, bool):
        return [] if abs(float(want) - float(have)) < 1e-6 else [
            f"{path} is {have!r}, expected {want!r}"]
    return [] if want == have else [f"{path} is {have!r}, expected {want!r}"]


def _check_skills(session: Session, want: Any) -> list[str]:
    names = set(session.store.names())
    out = []
    for name in want.get("has", []) or []:
        if name not in names:
            out.append(f"skill {name!r} is not in the memory")
    for name in want.get("lacks", []) or []:
        if name in names:
            out.append(f"skill {name!r} is in the memory")
    if "problems" in want:
        count = len(session.store.problems)
        if count != int(want["problems"]):
            out.append(f"{count} unreadable skill file(s), expected {want['problems']}")
    for name, params in (want.get("params") or {}).items():
        skill = session.store.get(name)
        have_params = [p.name for p in skill.params] if skill else None
        if have_params != list(params or []):
            out.append(f"skill {name!r} has parameters {have_params}, expected {params}")
    for name, leaves in (want.get("leaves") or {}).items():
        skill = session.store.get(name)
        have_leaves = ([leaf.describe() for leaf in skill.tree.leaves()]
                       if skill is not None and skill.tree is not None else None)
        if have_leaves != list(leaves or []):
            out.append(f"skill {name!r} has steps {have_leaves}, expected {leaves}")
    for name, phrases in (want.get("synonyms") or {}).items():
        skill = session.store.get(name)
        have = {s.lower() for s in (skill.synonyms if skill else ())}
        for phrase in phrases:
            if phrase.lower() not in have:
                out.append(f"skill {name!r} has no synonym {phrase!r}")
    return out


def _labels(session: Session) -> list[tuple[str, str]]:
    snap = session.snapshot()
    if snap is not None:
        return [(s.id, s.node.describe()) for s in snap.nodes]
    if session.tree is None:
        return []
    from diagbt_tui.bt.spec import iter_nodes

    return [(i, n.describe()) for i, n in iter_nodes(session.tree)]


def _check_tree(session: Session, want: Any) -> list[str]:
    labels = _labels(session)
    out = []

    def found(item: str, among: list[tuple[str, str]]) -> bool:
        return any(label == item or label.startswith(item + "(") or item in label
                   for _, label in among)

    for item in want.get("has", []) or []:
        if not found(str(item), labels):
            out.append(f"the tree has no {item}")
    for item in want.get("lacks", []) or []:
        if found(str(item), labels):
            out.append(f"the tree still has {item}")
    edited = [(i, label) for i, label in labels if i in set(session.last_edit_ids)]
    for item in want.get("edited", []) or []:
        if not found(str(item), edited):
            out.append(f"no {item} among the nodes the last edit changed")
    snap = session.snapshot()
    for status in ("succeeded", "failed"):
        wanted = "SUCCESS" if status == "succeeded" else "FAILURE"
        states = [(s.id, s.node.describe()) for s in snap.nodes
                  if s.status.value == wanted] if snap is not None else []
        for item in want.get(status, []) or []:
            if not found(str(item), states):
                out.append(f"no {item} {status} in the tree")
    if "count" in want:
        name = str(want["count"].get("name"))
        n = sum(1 for _, label in labels if label.startswith(name + "("))
        if n != int(want["count"].get("is", 0)):
            out.append(f"the tree has {n} {name} node(s), expected {want['count'].get('is')}")
    return out


def seed_memory(transcript: Transcript, tmp: str, path: Path) -> Path:
    """A fresh memory folder holding the skills the transcript starts with.

    They come only from what the transcript carries: its `skills_at_start` (each skill
    embedded whole), and its `skills:` folder, which must be the plain name of a folder
    beside the transcript (`skills: memory_corrupt`), never a path. From that folder
    only regular `*.yaml` / `*.yml` files directly in it are copied, and of those only
    the ones `learned_at_start` names (if it is given): a name is never a path.
    """
    from diagbt_tui.loading import read_bytes, regular_files

    source = transcript.skills
    folder = None
    if source not in ("", "shipped"):  # checked before anything is written
        if not SKILLS_FOLDER_RE.fullmatch(source):
            raise FileFormatError(path, f"skills: {source!r} must be 'shipped' or the name of "
                                  "a folder beside the transcript (not a path)")
        folder = path.parent / source
        if folder.is_symlink() or not folder.is_dir():
            raise FileFormatError(path, f"skills: {source} is not a folder beside the "
                                  "transcript")
    embedded = transcript.meta.get("skills_at_start") or {}
    for name, data in embedded.items():
        if data.get("name") != name:
            raise FileFormatError(path, f"skills_at_start: the skill under {name!r} is "
                                  f"called {data.get('name')!r}")
    target = Path(tmp) / "skills"
    target.mkdir()
    for name, data in embedded.items():
        (target / f"{name}.yaml").write_text(
            yaml.safe_dump(dict(data), sort_keys=False, allow_unicode=True), encoding="utf-8")
    if folder is None:
        return target
    keep = transcript.meta.get("learned_at_start")
    for file in [*regular_files(folder, "*.yaml"), *regular_files(folder, "*.yml")]:
        if file.is_symlink() or file.stem in embedded:
            continue
        if isinstance(keep, list) and file.stem not in keep:
            continue  # a recorded session: the skills it had, not those it learned since
        (target / file.name).write_bytes(read_bytes(file))
    return target


def missing_skill(transcript: Transcript, store: SkillMemory) -> str:
    """What keeps the memory from being the one the transcript started with, or "".

    Every skill `learned_at_start` or `skills_sha256` names must be in `store`, the same
    as the one embedded, and of the recorded digest (an embedded copy edited by hand
    differs from its digest):

    >>> missing_skill(transcript, store)
    "the transcript starts with skill 'find', which is not in the memory"
    """
    embedded = transcript.meta.get("skills_at_start") or {}
    digests = transcript.meta.get("skills_sha256") or {}
    names = dict.fromkeys([*(transcript.meta.get("learned_at_start") or ()), *digests])
    for name in names:
        have = store.get(name)
        if have is None:
            return f"the transcript starts with skill {name!r}, which is not in the memory"
        if name in embedded and _differs(have, embedded[name]):
            return (f"skill {name!r} in the memory is not the one the transcript started "
                    "with (its tree or parameters differ)")
        if name in digests and skill_digest(have.to_dict()) != digests[name]:
            return (f"skill {name!r} is not the one the transcript started with (its "
                    "content differs from the digest recorded in skills_sha256)")
    return ""


def _differs(have: Any, recorded: Mapping[str, Any]) -> bool:
    from diagbt_tui.errors import DiagbtError
    from diagbt_tui.memory.skill import Skill

    try:
        want = Skill.from_dict(recorded)
    except DiagbtError:
        return True
    return (want.tree, want.params) != (have.tree, have.params)


def different_world(transcript: Transcript, world: str | None = None) -> str:
    """Why `world` (default: the one the transcript names) is not the world file the
    transcript was recorded in, or "". A transcript without `world_sha256` (one written
    by hand) plays in any world.

    >>> different_world(saved_in_the_apartment, "office")
    "the transcript was recorded in world 'apartment'; 'office' is another world file"
    """
    recorded = transcript.meta.get("world_sha256")
    if recorded is None or world_digest(world or transcript.world) == recorded:
        return ""
    if world and world != transcript.world:
        return (f"the transcript was recorded in world {transcript.world!r}; {world!r} is "
                "another world file (play it without --world)")
    return (f"the world file of {transcript.world!r} is not the one the transcript was "
            "recorded in (its content changed)")

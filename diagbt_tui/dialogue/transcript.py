"""The transcript format: what the TUI records and `diagbt replay` plays.

    diagbt_transcript: 1
    world: apartment
    seed: 0
    skills: shipped           # or a folder to start from
    turns:
      - user: go to the bedroom
        at: 0.0               # sim seconds (optional: right after the previous turn)
        robot: I'll open the bedroom door and go to the bedroom.
      - wait: idle            # until the tree ends or the robot asks (<= 300 sim s)
      - wait: 5               # or this many sim seconds (at most 3600)
      - move: {thing: remote, to: coffee_table}   # someone else moves a thing
      - expect:
          reply: {kind: question, contains: which}
          status: SUCCESS
          world: {robot_room: bedroom, objects: {phone: user}}
          skills: {has: [find]}
          tree: {has: [avoid_obstacle], lacks: [], edited: [go_to]}

Loading checks every field and names the turn that is wrong (FileFormatError with the
line); dumping writes the same form back, so a recorded session replays as it was.
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Union

import yaml

from diagbt_tui.dialogue.phrases import WordsLoader
from diagbt_tui.errors import FileFormatError
from diagbt_tui.loading import FastLoader, parse_yaml, read_bytes, read_text, unknown_key

FORMAT_VERSION = 1
EXPECT_KEYS = frozenset({"reply", "status", "world", "skills", "tree", "asked", "startup"})
STATUSES = frozenset({"SUCCESS", "FAILURE", "RUNNING", "INVALID", "NONE"})
MAX_IDLE_SECONDS = 300.0


@dataclass(frozen=True)
class UserTurn:
    """The user says `text` (at sim second `at`, if given); `robot` is what was recorded."""

    text: str
    at: float | None = None
    robot: str | None = None
    line: int | None = None


@dataclass(frozen=True)
class WaitTurn:
    """Run the world: until idle (`seconds` None) or for `seconds` sim seconds."""

    seconds: float | None = None
    line: int | None = None

    @property
    def idle(self) -> bool:
        return self.seconds is None


@dataclass(frozen=True)
class ExpectTurn:
    """Checks on the state after the previous turns (see the module docstring)."""

    checks: Mapping[str, Any]
    line: int | None = None


@dataclass(frozen=True)
class MoveTurn:
    """Someone else moves object `thing` to place `to` (the robot does not see it done)."""

    thing: str
    to: str
    line: int | None = None


Turn = Union[UserTurn, WaitTurn, ExpectTurn, MoveTurn]


@dataclass(frozen=True)
class Transcript:
    """One conversation: the world, seed, starting skills and the turns."""

    world: str = "apartment"
    seed: int = 0
    skills: str = "shipped"
    turns: tuple[Turn, ...] = ()
    path: str | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)


# --- reading ------------------------------------------------------------------------

#: The top-level fields of a transcript; anything else is refused with its line.
FIELDS = frozenset({"diagbt_transcript", "world", "seed", "skills", "turns",
                    "learned_at_start", "skills_at_start", "skills_sha256", "world_sha256"})
#: The longest `wait:` or gap between two `at:` a transcript may ask for, in sim
#: seconds (a longer one is refused: `wait: 1000000000` would run for ever).
MAX_WAIT_SECONDS = 3600.0
_LIST_CHECKS = ("has", "lacks", "edited", "succeeded", "failed")
#: A `skills:` folder: a plain name of a folder beside the transcript, no slash, no `..`.
SKILLS_FOLDER_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*")


class _LineLoader(FastLoader):  # type: ignore[misc, valid-type]
    """A safe loader that remembers the line of every mapping (for error messages), and
    reads "yes", "no", "on", "off" as words, as the phrase book does."""


_LineLoader.yaml_implicit_resolvers = WordsLoader.yaml_implicit_resolvers


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> dict[str, Any]:
    mapping: dict[str, Any] = dict(loader.construct_mapping(node, deep=True))
    mapping["__line__"] = node.start_mark.line + 1
    return mapping


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _strip_lines(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _strip_lines(v) for k, v in value.items() if k != "__line__"}
    if isinstance(value, list):
        return [_strip_lines(v) for v in value]
    return value


def load_transcript(path: str | Path) -> Transcript:
    """Read and validate a transcript file (through `diagbt_tui.loading`: a regular,
    UTF-8 file of bounded size, depth and numbers, no aliases, no duplicate keys)."""
    return parse_transcript(read_text(path), Path(path))


def parse_transcript(text: str, path: str | Path = "<transcript>") -> Transcript:
    """Validate the YAML text of a transcript."""
    data, root = parse_yaml(text, path, _LineLoader)
    if not isinstance(data, dict):
        raise FileFormatError(path, "a transcript is a mapping with diagbt_transcript, turns", 1)
    unknown = unknown_key(path, root, FIELDS, "a transcript")
    if unknown is not None:
        raise unknown
    version = data.get("diagbt_transcript")
    if version != FORMAT_VERSION:
        raise FileFormatError(
            path, f"expected 'diagbt_transcript: {FORMAT_VERSION}', got {version!r}", 1
        )
    raw_turns = data.get("turns") or []
    if not isinstance(raw_turns, list):
        raise FileFormatError(path, "turns must be a list", _key_line(root, "turns"))
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise FileFormatError(path, f"seed must be a whole number, got {seed!r}",
                              _key_line(root, "seed"))
    for key in ("world", "skills"):
        if key in data and not isinstance(data[key], str):
            raise FileFormatError(path, f"{key} must be a name, got {data[key]!r}",
                                  _key_line(root, key))
    turns = tuple(_turn(t, path, i) for i, t in enumerate(raw_turns))
    _check_gaps(turns, path)
    meta = {k: _strip_lines(v) for k, v in data.items()
            if k not in ("diagbt_transcript", "world", "seed", "skills", "turns", "__line__")}
    _check_meta(meta, path, root)
    return Transcript(
        world=str(data.get("world", "apartment")),
        seed=seed,
        skills=str(data.get("skills", "shipped")),
        turns=turns,
        path=str(path),
        meta=meta,
    )


def _key_line(root: yaml.Node | None, key: str) -> int | None:
    if isinstance(root, yaml.MappingNode):
        for k, _ in root.value:
            if isinstance(k, yaml.ScalarNode) and k.value == key:
                return k.start_mark.line + 1
    return None


def _check_meta(meta: Mapping[str, Any], path: str | Path, root: yaml.Node | None) -> None:
    """`learned_at_start` is a list of skill names; `skills_at_start` maps each to its
    skill; `world_sha256` is a hex digest."""
    from diagbt_tui.memory.skillfile import NAME_RE

    names = meta.get("learned_at_start", [])
    if not isinstance(names, list) or not all(
            isinstance(n, str) and NAME_RE.fullmatch(n) for n in names):
        raise FileFormatError(path, f"learned_at_start must be a list of skill names, got "
                              f"{names!r}", _key_line(root, "learned_at_start"))
    embedded = meta.get("skills_at_start", {})
    if not isinstance(embedded, Mapping) or not all(
            isinstance(n, str) and NAME_RE.fullmatch(n) and isinstance(s, Mapping)
            for n, s in embedded.items()):
        raise FileFormatError(path, "skills_at_start must map skill names to skills",
                              _key_line(root, "skills_at_start"))
    digest = meta.get("world_sha256")
    if digest is not None and not _is_digest(digest):
        raise FileFormatError(path, "world_sha256 must be a SHA-256 hex digest",
                              _key_line(root, "world_sha256"))
    digests = meta.get("skills_sha256", {})
    if not isinstance(digests, Mapping) or not all(
            isinstance(n, str) and NAME_RE.fullmatch(n) and _is_digest(d)
            for n, d in digests.items()):
        raise FileFormatError(path, "skills_sha256 must map skill names to SHA-256 hex digests",
                              _key_line(root, "skills_sha256"))


def _is_digest(value: Any) -> bool:
    return isinstance(value, str) and re.fullmatch(r"[0-9a-f]{64}", value) is not None


def _seconds(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and \
        math.isfinite(value) and value >= 0


def _turn(raw: Any, path: str | Path, index: int) -> Turn:
    where = f"turn {index + 1}"
    if not isinstance(raw, dict):
        raise FileFormatError(path, f"{where}: expected user, wait or expect, got {raw!r}")
    line = raw.get("__line__")
    keys = set(raw) - {"__line__"}
    if "user" in keys:
        extra = keys - {"user", "at", "robot"}
        if extra:
            listed = ", ".join(sorted(extra))
            raise FileFormatError(path, f"{where}: unknown field(s) {listed}", line)
        text, robot, at = raw["user"], raw.get("robot"), raw.get("at")
        if text is not None and not isinstance(text, (str, int, float)) or isinstance(
                text, bool):
            raise FileFormatError(path, f"{where}: 'user' must be text, got {text!r}", line)
        if robot is not None and not isinstance(robot, str):
            raise FileFormatError(path, f"{where}: 'robot' must be text, got {robot!r}", line)
        if at is not None and not _seconds(at):
            raise FileFormatError(path, f"{where}: 'at' must be sim seconds >= 0, got {at!r}", line)
        return UserTurn(str(text if text is not None else ""),
                        None if at is None else float(at), robot, line)
    if keys == {"wait"}:
        wait = raw["wait"]
        if wait == "idle":
            return WaitTurn(None, line)
        if not _seconds(wait):
            raise FileFormatError(path, f"{where}: wait is 'idle' or seconds, got {wait!r}", line)
        if wait > MAX_WAIT_SECONDS:
            raise FileFormatError(path, f"{where}: wait {wait:g} is longer than "
                                  f"{MAX_WAIT_SECONDS:g} sim seconds, the most a turn may wait",
                                  line)
        return WaitTurn(float(wait), line)
    if keys == {"move"}:
        return _move_turn(raw["move"], path, where, line)
    if keys == {"expect"}:
        checks = raw["expect"]
        if not isinstance(checks, dict):
            raise FileFormatError(path, f"{where}: expect must be a mapping", line)
        unknown = set(checks) - EXPECT_KEYS - {"__line__"}
        if unknown:
            raise FileFormatError(
                path, f"{where}: unknown expectation(s) {', '.join(sorted(unknown))} "
                f"(known: {', '.join(sorted(EXPECT_KEYS))})", line)
        status = checks.get("status")
        if status is not None and str(status).upper() not in STATUSES:
            raise FileFormatError(path, f"{where}: unknown status {status!r}", line)
        problem = _check_shapes(_strip_lines(checks))
        if problem:
            raise FileFormatError(path, f"{where}: expect: {problem}", line)
        return ExpectTurn(_strip_lines(checks), line)
    raise FileFormatError(path, f"{where}: expected one of user, wait, move, expect", line)


def _move_turn(move: Any, path: str | Path, where: str, line: int | None) -> MoveTurn:
    """`move: {thing: ID, to: ID}`, both names of the world's ids."""
    fields = _strip_lines(move) if isinstance(move, dict) else None
    if not isinstance(fields, dict) or set(fields) != {"thing", "to"} or not all(
            isinstance(v, str) for v in fields.values()):
        raise FileFormatError(path, f"{where}: move is {{thing: ID, to: ID}}, got {move!r}",
                              line)
    return MoveTurn(fields["thing"], fields["to"], line)


def _texts(value: Any) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


def _check_shapes(checks: Mapping[str, Any]) -> str:
    """What is wrong with the shape of an expect turn's checks, or ""."""
    for key in ("reply", "startup"):
        want = checks.get(key)
        if key in checks and not isinstance(want, (str, Mapping)) and not _texts(want):
            return f"{key} must be text or {{kind, contains}}, got {want!r}"
        if isinstance(want, Mapping):
            if set(want) - {"kind", "contains", "options"}:
                return f"{key} has only kind, contains and options, got {sorted(want)}"
            if "options" in want and not _texts(want["options"]):
                return f"{key}.options must be a list of text, got {want['options']!r}"
            contains = want.get("contains")
            if "kind" in want and not isinstance(want["kind"], str):
                return f"{key}.kind must be a word, got {want['kind']!r}"
            if contains is not None and not isinstance(contains, str) and not _texts(contains):
                return f"{key}.contains must be text or a list of text, got {contains!r}"
    if "status" in checks and not isinstance(checks["status"], str):
        return f"status must be a word, got {checks['status']!r}"
    if "asked" in checks and not isinstance(checks["asked"], bool):
        return f"asked must be true or false, got {checks['asked']!r}"
    if "world" in checks and not isinstance(checks["world"], Mapping):
        return f"world must be a mapping, got {checks['world']!r}"
    return _check_skills_shape(checks.get("skills")) or _check_tree_shape(checks.get("tree"))


def _check_skills_shape(want: Any) -> str:
    if want is None:
        return ""
    if not isinstance(want, Mapping):
        return f"skills must be a mapping (has, lacks, problems, synonyms, ...), got {want!r}"
    for key in ("has", "lacks"):
        if key in want and not _texts(want[key]):
            return f"skills.{key} must be a list of names, got {want[key]!r}"
    problems = want.get("problems", 0)
    if isinstance(problems, bool) or not isinstance(problems, int):
        return f"skills.problems must be a whole number, got {problems!r}"
    for key, what in (("synonyms", "phrases"), ("params", "parameter names"),
                      ("leaves", "step labels")):
        value = want.get(key, {})
        if not isinstance(value, Mapping) or not all(
                v is None or _texts(v) for v in value.values()):
            return f"skills.{key} must map skill names to lists of {what}"
    unknown = set(want) - {"has", "lacks", "problems", "synonyms", "params", "leaves"}
    return f"skills has no check {sorted(unknown)[0]!r}" if unknown else ""


def _check_tree_shape(want: Any) -> str:
    if want is None:
        return ""
    if not isinstance(want, Mapping):
        return f"tree must be a mapping (has, lacks, edited, ...), got {want!r}"
    for key in _LIST_CHECKS:
        if key in want and not _texts(want[key]):
            return f"tree.{key} must be a list of node labels, got {want[key]!r}"
    count = want.get("count")
    if count is not None and not (isinstance(count, Mapping) and isinstance(
            count.get("name"), str) and isinstance(count.get("is", 0), int)
            and not isinstance(count.get("is", 0), bool)):
        return f"tree.count must be {{name: NAME, is: N}}, got {count!r}"
    unknown = set(want) - {*_LIST_CHECKS, "count"}
    return f"tree has no check {sorted(unknown)[0]!r}" if unknown else ""


def _check_gaps(turns: tuple[Turn, ...], path: str | Path) -> None:
    """An `at:` may not lie more than MAX_WAIT_SECONDS past what the turns before it
    waited (stepping the world there would take for ever)."""
    allowed = MAX_WAIT_SECONDS
    for index, turn in enumerate(turns):
        if isinstance(turn, WaitTurn):
            allowed += MAX_IDLE_SECONDS if turn.idle else float(turn.seconds or 0.0)
        elif isinstance(turn, UserTurn) and turn.at is not None:
            if turn.at > allowed:
                raise FileFormatError(path, f"turn {index + 1}: 'at' {turn.at:g} lies more "
                                      f"than {MAX_WAIT_SECONDS:g} sim seconds after the turn "
                                      "before", turn.line)
            allowed = turn.at + MAX_WAIT_SECONDS


def portable_source(skills: str) -> str:
    """What a saved transcript's `skills:` says: a plain folder name stays, a path (the
    TUI's own memory folder) becomes "shipped", since `skills_at_start` carries those."""
    return skills if SKILLS_FOLDER_RE.fullmatch(skills) else "shipped"


def start_meta(skills: Mapping[str, Mapping[str, Any]], world: str) -> dict[str, Any]:
    """What a saved transcript's header says of the session's start, so that a replay
    on another machine starts alike: the learned skills' names, each skill whole, the
    digest of each (an edited copy is refused), and the world file's digest.

    >>> start_meta({"find": find.to_dict()}, "apartment")["learned_at_start"]
    ['find']
    """
    meta: dict[str, Any] = {
        "learned_at_start": sorted(skills),
        "skills_at_start": {name: dict(skills[name]) for name in sorted(skills)},
        "skills_sha256": {name: skill_digest(skills[name]) for name in sorted(skills)},
    }
    digest = world_digest(world)
    if digest is not None:
        meta["world_sha256"] = digest
    return meta


def skill_digest(skill: Mapping[str, Any]) -> str:
    """The SHA-256 of what makes a skill behave as it does: its YAML form (read and
    written back, so spelling does not count) without its provenance and version, so
    the same skill saved on another day has the same digest. DiagbtError if `skill` is
    no skill."""
    import json

    from diagbt_tui.memory.skill import Skill

    kept = {k: v for k, v in Skill.from_dict(skill).to_dict().items()
            if k not in ("provenance", "version")}
    return hashlib.sha256(json.dumps(kept, sort_keys=True).encode("utf-8")).hexdigest()


def world_digest(world: str) -> str | None:
    """The SHA-256 of the world file `world` names, or None if it cannot be read."""
    from diagbt_tui.paths import world_file

    try:
        return hashlib.sha256(read_bytes(world_file(world))).hexdigest()
    except FileFormatError:
        return None



# --- writing ------------------------------------------------------------------------


def transcript_to_dict(transcript: Transcript) -> dict[str, Any]:
    """The YAML form of a transcript (what `dump_transcript` writes)."""
    turns: list[dict[str, Any]] = []
    for turn in transcript.turns:
        if isinstance(turn, UserTurn):
            entry: dict[str, Any] = {"user": turn.text}
            if turn.at is not None:
                entry["at"] = round(turn.at, 3)
            if turn.robot is not None:
                entry["robot"] = turn.robot
            turns.append(entry)
        elif isinstance(turn, WaitTurn):
            turns.append({"wait": "idle" if turn.idle else turn.seconds})
        elif isinstance(turn, MoveTurn):
            turns.append({"move": {"thing": turn.thing, "to": turn.to}})
        else:
            turns.append({"expect": dict(turn.checks)})
    return {
        "diagbt_transcript": FORMAT_VERSION,
        "world": transcript.world,
        "seed": transcript.seed,
        "skills": transcript.skills,
        **dict(transcript.meta),
        "turns": turns,
    }


def dump_transcript(transcript: Transcript) -> str:
    """The transcript as YAML text."""
    return yaml.safe_dump(
        transcript_to_dict(transcript), sort_keys=False, allow_unicode=True, width=100
    )


def save_transcript(transcript: Transcript, path: str | Path) -> None:
    """Write a transcript atomically."""
    from diagbt_tui.atomic import atomic_write_text

    atomic_write_text(Path(path), dump_transcript(transcript))

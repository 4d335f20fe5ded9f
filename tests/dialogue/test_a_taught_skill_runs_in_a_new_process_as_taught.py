"""A skill a transcript teaches runs as taught from a new process: `diagbt run` on a call
of it, with the arguments the transcript called it with, in a new world of the same
seed, changes the world as the transcript's own run of it did.

The transcript's run is watched on its session: from the moment the call starts until
it ends (other steps of the same plan, a put-down before it, a hand-over after it, are
not the skill's). A fact counts when the skill changed it, or when it was the same as
in a new world when the skill started; the battery never does (it depends on the
drives before).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.spec import Node, NodeType, iter_nodes
from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.replay import play, seed_memory
from diagbt_tui.dialogue.transcript import MAX_IDLE_SECONDS, load_transcript
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.world.world import World
from tests.hostile.conftest import diagbt
from tests.taught import TRANSCRIPTS, taught_skills

# a second process per case
pytestmark = pytest.mark.slow

#: (transcript, skill): each skill a transcript teaches and then calls itself.
CASES = [
    ("corrupt_memory", "dance"),
    ("fig6_part1", "find"),
    ("household_make_tea", "make_tea"),
    ("questions_holding_skill", "find"),
    ("questions_unsupported", "dance"),
    ("questions_what_can_you_do_lists_taught_skills", "dance"),
    ("teaching_again", "find"),
    ("teaching_again_after_a_repair", "find"),
    ("teaching_asides", "tidy_up_the_living_room"),
    ("teaching_beside_corrupt", "tidy_up_2"),
    ("teaching_first_then", "find"),
    ("teaching_fix_resolves_later_steps", "tidy_up"),
    ("teaching_keeps_a_shared_word_in_the_name", "set_the_table"),
    ("teaching_names_a_chore_without_its_person", "make_coffee"),
    ("teaching_near_miss_is_no_reading", "tidy_up"),
    ("teaching_nested", "serve_breakfast"),
    ("teaching_nested_it", "find"),
    ("teaching_one_message", "inspect"),
    ("teaching_one_message", "patrol_apartment"),
    ("teaching_rejected_readback_asks_which_step", "tidy_up"),
    ("teaching_skip_nested", "tidy_up"),
    ("teaching_unused_thing_is_no_parameter", "air_the_bedroom"),
    ("teaching_unused_thing_is_no_parameter", "get_ready_for_bed"),
]
#: (transcript, skill) -> the taught skill that calls it (it runs inside that one's run).
INSIDE = {
    ("teaching_nested", "make_toast"): "serve_breakfast",
    ("teaching_nested_it", "search_whole_house_for"): "find",
}
@dataclass(frozen=True)
class Run:
    """One run of a skill's call: the world when it started and ended, how it ended."""

    call: Node
    before: dict[str, Any]
    after: dict[str, Any]
    status: str


def _flat(facts: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in facts.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        elif key != "battery":
            out[prefix + key] = value
    return out


def _call_of(tree: Node | None, skill: str) -> str | None:
    """The id of the first call of `skill` in `tree`."""
    if tree is None:
        return None
    return next((i for i, n in iter_nodes(tree)
                 if n.type is NodeType.SUBTREE and n.name == skill), None)


def _status_of(session: Any, node_id: str) -> str:
    snapshot = session.snapshot()
    states = {s.id: s.status.value for s in snapshot.nodes} if snapshot is not None else {}
    return str(states.get(node_id, "INVALID"))


def _transcripts_run(stem: str, skill: str, folder: Path, encoder: MiniLMEncoder) -> Run:
    """Play transcript `stem` into memory `folder` until a turn starts a plan calling
    `skill`, then run that plan tick by tick until the call ends."""
    path = TRANSCRIPTS / f"{stem}.yaml"
    transcript = load_transcript(path)
    session = open_session(transcript.world, transcript.seed, folder, encoder,
                           transcript_name=path.name, skills_source=transcript.skills)
    call_id = None
    for _ in play(session, transcript):
        call_id = _call_of(session.tree, skill)
        if call_id is not None:
            break
    assert session.tree is not None and call_id is not None, f"{stem} never calls {skill}"
    before = session.facts()
    waited = 0.0
    while _status_of(session, call_id) in ("INVALID", "RUNNING") and waited < MAX_IDLE_SECONDS:
        if _status_of(session, call_id) == "INVALID":
            before = session.facts()  # not started yet: an earlier step of the plan runs
        session.step(0.1)
        waited += 0.1
    return Run(dict(iter_nodes(session.tree))[call_id], before, session.facts(),
               _status_of(session, call_id))


def _cases() -> list[Any]:
    return [pytest.param(stem, skill, id=f"{stem}-{skill}") for stem, skill in CASES]


@pytest.mark.parametrize(("stem", "skill"), _cases())
def test_the_taught_skill_changes_a_new_world_as_the_transcripts_run_did(
        stem: str, skill: str, tmp_path: Path, encoder: MiniLMEncoder) -> None:
    transcript = load_transcript(TRANSCRIPTS / f"{stem}.yaml")
    folder = seed_memory(transcript, str(tmp_path), TRANSCRIPTS / f"{stem}.yaml")
    ran = _transcripts_run(stem, skill, folder, encoder)
    call = tmp_path / "call.yaml"
    call.write_text(yaml.safe_dump(to_dict(ran.call)), encoding="utf-8")
    result = diagbt("run", str(call), "--skills", str(folder), "--world", transcript.world,
                    "--seed", str(transcript.seed), "--json", cwd=tmp_path, timeout=300)
    assert result.returncode in (0, 1), result.stderr
    fresh = json.loads(result.stdout)
    new = _flat(World.load(transcript.world, transcript.seed).facts())
    before, after, end = _flat(ran.before), _flat(ran.after), _flat(fresh["world"])
    counted = [k for k in after if after[k] != before.get(k) or before.get(k) == new.get(k)]
    differ = {k: {"transcript": after[k], "new process": end.get(k)}
              for k in counted if end.get(k) != after[k]}
    assert (fresh["status"], differ) == (ran.status, {}), (ran.call.describe(),
                                                           fresh["failed"])


def test_every_skill_a_transcript_teaches_is_run_from_a_new_process() -> None:
    """Each transcript that teaches skills has a case for each (or the skill runs inside
    one that has): counted by the transcript each skill's file says taught it."""
    taught: dict[str, int] = {}
    calls: set[tuple[str, str]] = set()  # (skill, a taught skill it calls)
    for skills in taught_skills().values():
        for skill in skills:
            stem = Path(skill.provenance.get("transcript", "")).stem
            taught[stem] = taught.get(stem, 0) + 1
            calls |= {(skill.name, leaf.name) for leaf in skill.tree.leaves()} if skill.tree \
                else set()
    cased: dict[str, int] = {}
    for stem, _ in [*CASES, *INSIDE]:
        cased[stem] = cased.get(stem, 0) + 1
    assert cased == taught
    for (stem, skill), caller in INSIDE.items():
        assert (stem, caller) in CASES and (caller, skill) in calls

"""Every conditional of regression.yaml with `runs:` is run in the apartment from each
start state it gives (its check holding, and not), as `diagbt say --run` runs it: a
check that does not hold is nothing to do (SUCCESS), never a failure."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.dialogue.oneturn import OneTurn
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.memory.store import SkillStore
from diagbt_tui.world.world import World

TABLE = yaml.safe_load((Path(__file__).parent / "regression.yaml").read_text(encoding="utf-8"))
RUNS = [(case["say"], run) for case in TABLE for run in case.get("runs", ())]


def _word(value: Any) -> Any:
    """A state as the world's facts say it (YAML reads a bare on / off as true / false)."""
    return {True: "on", False: "off"}.get(value, value) if isinstance(value, bool) else value


def started(world: World, start: dict[str, dict[str, Any]]) -> World:
    """`world` with the doors, containers and devices of `start` set as said."""
    for door, state in (start.get("doors") or {}).items():
        world.force_door(door, state == "open")
    for box, state in (start.get("containers") or {}).items():
        world.state.containers[box] = state == "open"
    for device, state in (start.get("devices") or {}).items():
        world.state.devices[device] = _word(state) == "on"
    return world


def _holds(facts: dict[str, Any], expected: dict[str, Any]) -> bool:
    for key, value in expected.items():
        if isinstance(value, dict):
            if any(facts[key].get(k) != _word(v) for k, v in value.items()):
                return False
        elif facts[key] != value:
            return False
    return True


def test_every_conditional_form_is_run_both_ways() -> None:
    forms = {say for say, _ in RUNS}
    assert len(forms) >= 10
    for say in forms:
        starts = [run["start"] for s, run in RUNS if s == say]
        assert len(starts) >= 2, say


@pytest.mark.parametrize(("say", "run"), RUNS, ids=[f"{s[:40]}|{r['start']}" for s, r in RUNS])
def test_the_conditional_ends_as_the_table_says(say: str, run: dict[str, Any], tmp_path: Path,
                                                encoder: MiniLMEncoder) -> None:
    world = World.load("apartment")
    turns = OneTurn(lambda: started(world.copy(), run["start"]), SkillStore(user_dir=tmp_path),
                    encoder)
    doc = turns.answer(say, run=True)
    assert doc["kind"] == "tree", doc["text"]
    assert doc["status"] == run["status"], (doc["said"], doc["failed"])
    assert _holds(doc["world"], run["world"]), doc["world"]

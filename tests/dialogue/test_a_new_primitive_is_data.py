"""A primitive added as data only: `mist(target)` for a world's `fern` category,
declared in a skills folder of its own with its `means:`, and a world whose fern stands
behind a closed door. The dialogue plans it, repairs it (drives there, opens the
door on the way) and says it, with no change to the dialogue's code; the only code is
the primitive's behaviour, as for every primitive."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.bt.registry import Registry
from diagbt_tui.dialogue.session import Session
from diagbt_tui.memory.store import SkillStore
from diagbt_tui.paths import shipped_skills_dir, worlds_dir
from diagbt_tui.world.behaviours import Timed, register_primitives
from diagbt_tui.world.world import World

MIST = """\
skills:
  - name: mist
    kind: action
    params: [{name: target, type: fern}]
    description: mist a fern with the spray bottle
    synonyms: [mist, spray]
    examples: [mist the fern, mist the ferns]
    preconditions: ["near(target)"]
    means: {needs: {near: target}, sets: {target: misted}}
"""

FERN = """\
  - id: fern
    name: fern
    aliases: [pot fern, the green fern]
    categories: [fern]
    room: bathroom
    rect: [10.0, 0.1, 10.6, 0.6]
    front: north
"""


class Mist(Timed):
    """The behaviour of the new primitive: at the fern, a second of misting."""

    def check(self) -> str | None:
        target = str(self.args.get("target", ""))
        return None if self.world.near(target) else f"I am not at {self.world.name(target)}"

    def act(self) -> str:
        return f"misted {self.world.name(str(self.args.get('target', '')))}"


@pytest.fixture
def garden(tmp_path: Path, encoder) -> Session:  # type: ignore[no-untyped-def]
    pack = tmp_path / "garden"
    pack.mkdir()
    (pack / "mist.yaml").write_text(MIST)
    world_file = tmp_path / "flat.yaml"
    apartment = (worlds_dir() / "apartment.yaml").read_text()
    world_file.write_text(apartment.replace("  # bathroom\n", "  # bathroom\n" + FERN, 1))
    world = World.load(world_file)
    registry = register_primitives(world, Registry())
    registry.action("mist", lambda name, args: Mist(name, world, **args))
    store = SkillStore([shipped_skills_dir() / "primitives.yaml", pack],
                       user_dir=tmp_path / "skills")
    return Session.create(world, store, encoder, 0, registry=registry, world_name=str(world_file))


def test_a_new_primitive_is_planned_repaired_and_said(garden: Session) -> None:
    replies = garden.say("mist the fern")
    assert [r.kind for r in replies] == ["tree"], replies
    assert garden.tree is not None
    leaves = [(leaf.name, dict(leaf.args)) for leaf in garden.tree.leaves()]
    # the bathroom door is closed: opened on the way; the fern is gone to first
    assert ("open", {"target": "bathroom_door"}) in leaves
    assert leaves[-2:] == [("go_to", {"target": "fern"}), ("mist", {"target": "fern"})]
    assert "open the bathroom door and mist the fern" in replies[0].text


def test_a_new_primitive_runs_in_the_world(garden: Session) -> None:
    garden.say("mist the pot fern")
    garden.run_until_idle()
    assert garden.status == "SUCCESS", [r.text for r in garden.pop_events()]
    assert garden.facts()["robot_near"] == "fern"


def test_a_new_primitive_takes_only_things_of_its_category(garden: Session) -> None:
    replies = garden.say("mist the bed")
    assert replies[0].kind != "tree"
    assert garden.tree is None or "mist" not in {leaf.name for leaf in garden.tree.leaves()}

"""Liquids, heat, rubbish, plants and dirt are world state the chores change and
`facts()` reports (`diagbt run --json`); each chore refuses, with why, what cannot be."""

from __future__ import annotations

from diagbt_tui.bt.spec import Node, action, sequence
from diagbt_tui.world.runner import run_tree
from diagbt_tui.world.world import World


def fetch(obj: str) -> list[Node]:
    return [action("go_to", target=obj), action("pick", object=obj)]


def test_a_kettle_filled_at_the_tap_and_boiled_pours_hot_water_into_a_mug(world: World) -> None:
    tree = sequence(*fetch("kettle"), action("go_to", target="sink"),
                    action("fill", object="kettle"), action("boil", object="kettle"),
                    action("go_to", target="red_mug"),
                    action("pour", object="kettle", target="red_mug"))
    result = run_tree(world, tree, 300)
    assert result.status.value == "SUCCESS", result.failed
    facts = world.facts()
    assert facts["contents"]["red_mug"] == "water" and facts["contents"]["kettle"] == "empty"
    assert facts["temperature"]["red_mug"] == "hot"
    assert facts["devices"]["kettle"] == "off"  # it clicked off when it had boiled


def test_an_empty_kettle_is_not_boiled_and_says_why(world: World) -> None:
    result = run_tree(world, sequence(*fetch("kettle"), action("boil", object="kettle")), 120)
    assert result.failed is not None and result.failed.feedback == "the kettle is empty"
    assert world.handling.can_switch("kettle", True) == "the kettle is empty"


def test_filling_needs_the_tap(world: World) -> None:
    run_tree(world, sequence(*fetch("cup")), 120)
    assert world.chores.can_fill("cup") == "I am not at the sink"
    assert world.chores.can_fill("sink") == "I am not holding the sink"


def test_a_stove_that_is_on_heats_what_is_on_it(world: World) -> None:
    tree = sequence(action("go_to", target="stove"), action("switch_on", target="stove"),
                    action("wait", seconds=5))
    assert run_tree(world, tree, 120).status.value == "SUCCESS"
    assert world.facts()["temperature"]["pot"] == "hot"
    assert world.facts()["temperature"]["cup"] == "cold"


def test_water_from_the_jug_waters_the_plant_and_the_jug_is_empty_after(world: World) -> None:
    tree = sequence(*fetch("jug"), action("go_to", target="sink"), action("fill", object="jug"),
                    action("go_to", target="plant"), action("water", target="plant"))
    assert run_tree(world, tree, 300).status.value == "SUCCESS"
    assert world.facts()["plants"]["plant"] == "watered"
    assert world.facts()["contents"]["jug"] == "empty"


def test_watering_with_nothing_in_hand_is_refused(world: World) -> None:
    result = run_tree(world, sequence(action("go_to", target="plant"),
                                      action("water", target="plant")), 120)
    assert result.failed is not None and result.failed.feedback == "I am not holding any water"


def test_thrown_away_a_thing_lies_in_the_bin(world: World) -> None:
    tree = sequence(*fetch("sponge"), action("go_to", target="bin"),
                    action("throw_away", object="sponge"))
    assert run_tree(world, tree, 300).status.value == "SUCCESS"
    assert world.facts()["objects"]["sponge"] == "bin" and world.holding is None


def test_wiping_and_washing_make_clean_what_was_dirty(world: World) -> None:
    assert world.facts()["clean"]["kitchen_table"] == "dirty"
    assert world.facts()["clean"]["plate"] == "dirty"
    tree = sequence(action("go_to", target="kitchen_table"),
                    action("wipe", target="kitchen_table"), *fetch("plate"),
                    action("go_to", target="sink"), action("wash", object="plate"))
    assert run_tree(world, tree, 300).status.value == "SUCCESS"
    assert world.facts()["clean"]["kitchen_table"] == "clean"
    assert world.facts()["clean"]["plate"] == "clean"


def test_pouring_into_itself_or_into_furniture_is_refused(world: World) -> None:
    run_tree(world, sequence(action("go_to", target="pantry"), action("open", target="pantry"),
                             action("pick", object="juice")), 300)
    assert world.holding == "juice"
    assert world.chores.can_pour("juice", "juice") == "I can't pour the orange juice into itself"
    assert world.chores.can_pour("juice", "couch") == "I can't pour anything into the couch"

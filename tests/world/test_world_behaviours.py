"""The primitive behaviours: lifecycle, honest failures, perception, conditions, facts."""

from __future__ import annotations

import json
import math
from pathlib import Path

import py_trees
import pytest
import yaml
from py_trees.common import Status as Pt

from diagbt_tui.bt.engine import Engine, RunningTree
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import Status
from diagbt_tui.bt.spec import Node, action, condition, sequence, timeout
from diagbt_tui.cli import main
from diagbt_tui.errors import WorldError
from diagbt_tui.memory.skill import Skill
from diagbt_tui.paths import shipped_skills_dir
from diagbt_tui.world.behaviours import ACTIONS, CONDITIONS, register_primitives
from diagbt_tui.world.runner import TICK, primitives_registry, run_tree
from diagbt_tui.world.world import World


def behaviour(world: World, name: str, **args: str) -> py_trees.behaviour.Behaviour:
    registry = register_primitives(world, Registry())
    binding = registry.get(name)
    assert binding is not None
    return binding.factory(name, args)


def tick(b: py_trees.behaviour.Behaviour, world: World, seconds: float = 0.1) -> Pt:
    b.tick_once()
    world.advance(seconds)
    return b.status


def test_every_primitive_of_the_skill_file_is_bound_with_the_same_parameters(
    world: World,
) -> None:
    doc = yaml.safe_load((shipped_skills_dir() / "primitives.yaml").read_text())
    skills = {s.name: s for s in map(Skill.from_dict, doc["skills"])}
    bound = {**ACTIONS, **CONDITIONS}
    assert set(skills) == set(bound)
    for name, skill in skills.items():
        assert skill.param_names == bound[name][1], name
        assert skill.kind == ("action" if name in ACTIONS else "condition")
        assert skill.synonyms and skill.description
    assert set(register_primitives(world, Registry()).names()) == set(skills)


def test_go_to_runs_with_feedback_and_terminate_cancels_the_motion(world: World) -> None:
    b = behaviour(world, "go_to", target="kitchen")
    assert world.motion is None  # __init__ only configures
    assert tick(b, world) is Pt.RUNNING
    assert b.feedback_message.startswith("driving to the kitchen (")
    assert b.feedback_message.endswith(" m left)")
    start = world.robot_position
    for _ in range(10):
        tick(b, world)
    assert world.robot_position != start
    b.stop(Pt.INVALID)  # pre-empted by its parent
    assert world.motion is None
    here = world.robot_position
    world.advance(2.0)
    assert abs(world.robot_position[0] - here[0]) < 0.15  # it brakes, not coasts on


def drive_a_while(world: World, spec: Node, ticks: int) -> RunningTree:
    run = Engine(primitives_registry(world), clock=world.clock).load(spec)
    for _ in range(ticks):
        assert run.tick().status is Status.RUNNING
        world.advance(TICK)
    return run


def assert_standing_still(world: World) -> None:
    here = world.robot_position
    world.advance(2.0)
    assert world.motion is None
    assert abs(world.robot_position[0] - here[0]) < 0.15
    assert abs(world.robot_position[1] - here[1]) < 0.15


def test_halting_the_engine_while_go_to_runs_stops_the_robot(world: World) -> None:
    start = world.robot_position
    run = drive_a_while(world, sequence(action("go_to", target="kitchen")), 15)
    assert world.motion is not None and world.robot_position != start
    run.halt()  # the engine alone: no world.stop() behind its back
    assert run.status is Status.INVALID
    assert_standing_still(world)


def test_a_timeout_that_cuts_go_to_short_stops_the_robot(world: World) -> None:
    run = drive_a_while(world, timeout(action("go_to", target="couch"), seconds=2), 15)
    snap = run.tick()
    while snap.status is Status.RUNNING and world.time < 3.0:
        world.advance(TICK)
        snap = run.tick()
    assert snap.status is Status.FAILURE and snap.by_id()["0.0"].status is Status.INVALID
    assert 2.0 <= world.time < 2.5
    assert_standing_still(world)
    assert not world.near("couch")


def test_pick_refuses_an_unseen_object_a_far_one_and_a_second_one(world: World) -> None:
    assert run_tree(world, action("go_to", target="fridge"), 60).status is Status.SUCCESS
    unseen = run_tree(world, action("pick", object="apple"), 5)
    assert unseen.failed is not None and unseen.failed.feedback == "I can't see the apple"
    assert world.is_visible("bowl")  # same room, in sight, but across the kitchen
    far = run_tree(world, action("pick", object="bowl"), 5)
    assert far.failed is not None and "out of reach" in far.failed.feedback
    assert run_tree(world, sequence(action("go_to", target="counter"),
                                    action("pick", object="cup")), 60).status is Status.SUCCESS
    full = run_tree(world, action("pick", object="bowl"), 5)
    assert full.failed is not None
    assert full.failed.feedback == "my gripper is full: I am holding the cup"
    assert world.holding == "cup"


def test_the_apple_is_invisible_until_the_fridge_is_opened(world: World) -> None:
    run_tree(world, action("go_to", target="fridge"), 60)
    assert not world.is_visible("apple") and world.robot_room == "kitchen"
    assert run_tree(world, condition("is_visible", object="apple"), 1).status is Status.FAILURE
    tree = sequence(action("open", target="fridge"), condition("is_visible", object="apple"),
                    action("pick", object="apple"), action("close", target="fridge"))
    result = run_tree(world, tree, 30)
    assert result.status is Status.SUCCESS and world.holding == "apple"
    assert world.facts()["containers"]["fridge"] == "closed"


def test_actions_take_simulated_time(world: World) -> None:
    run_tree(world, action("go_to", target="shoe_rack"), 60)
    t0 = world.time
    assert run_tree(world, action("pick", object="keys"), 5).status is Status.SUCCESS
    assert 0.9 <= world.time - t0 <= 1.3
    t1 = world.time
    run_tree(world, action("wait", seconds=2), 5)
    assert 1.9 <= world.time - t1 <= 2.3
    said = run_tree(world, action("say", text="hello"), 5)
    assert said.status is Status.SUCCESS and world.state.said[-1] == "hello"


def test_open_fails_on_what_does_not_open_and_far_from_it(world: World) -> None:
    far = run_tree(world, action("open", target="fridge"), 5)
    assert far.failed is not None and far.failed.feedback == "I am not at the fridge"
    run_tree(world, action("go_to", target="sink"), 60)
    sink = run_tree(world, action("open", target="sink"), 5)
    assert sink.failed is not None
    assert sink.failed.feedback == "the sink is not something I can open"


def test_switching_a_device_and_the_conditions_that_read_it(world: World) -> None:
    assert run_tree(world, condition("is_on", target="tv"), 1).status is Status.FAILURE
    tree = sequence(action("go_to", target="tv"), action("switch_on", target="tv"),
                    condition("is_on", target="tv"), condition("in_room", room="living_room"),
                    condition("near", target="tv"))
    assert run_tree(world, tree, 60).status is Status.SUCCESS
    assert world.facts()["devices"]["tv"] == "on"
    bad = run_tree(world, action("switch_on", target="couch"), 1)
    assert bad.failed is not None and "not something I can switch on" in bad.failed.feedback


def test_place_puts_things_on_furniture_in_open_containers_and_down_in_rooms(
    world: World,
) -> None:
    tree = sequence(
        action("go_to", target="counter"), action("pick", object="red_mug"),
        action("go_to", target="kitchen_table"), action("place", object="red_mug",
                                                        target="kitchen_table"),
        condition("object_on", object="red_mug", target="kitchen_table"),
        condition("object_on", object="red_mug", target="kitchen"),
        action("pick", object="plate"), action("go_to", target="microwave"),
    )
    assert run_tree(world, tree, 90).status is Status.SUCCESS
    closed = run_tree(world, action("place", object="plate", target="microwave"), 5)
    assert closed.failed is not None and closed.failed.feedback == "the microwave is closed"
    inside = sequence(action("open", target="microwave"),
                      action("place", object="plate", target="microwave"))
    assert run_tree(world, inside, 10).status is Status.SUCCESS
    assert world.container_of("plate") == "microwave"
    assert world.facts()["objects"]["plate"] == "microwave"


def test_look_for_turns_around_and_fails_honestly_when_nothing_is_there(world: World) -> None:
    assert not world.is_visible("keys")  # the shoe rack is beyond sight range from the dock
    missing = run_tree(world, action("look_for", object="phone"), 20)
    assert missing.failed is not None
    assert missing.failed.feedback == "I looked around the hallway but can't see the phone"
    run_tree(world, action("go_to", target="kitchen"), 60)
    found = run_tree(world, action("look_for", object="bowl"), 10)
    assert found.status is Status.SUCCESS
    assert found.snapshot.nodes[0].feedback == "I see the bowl on the counter"
    assert 2.0 < missing.sim_seconds < 6.0


def test_conditions_answer_at_once_without_changing_the_world(world: World) -> None:
    before = world.facts()
    checks = {
        condition("in_room", room="hallway"): Status.SUCCESS,
        condition("in_room", room="kitchen"): Status.FAILURE,
        condition("near", target="charging_dock"): Status.SUCCESS,
        condition("holding", object="cup"): Status.FAILURE,
        condition("knows_location", object="cup"): Status.SUCCESS,
        condition("is_open", target="bedroom_door"): Status.FAILURE,
        condition("is_open", target="kitchen_door"): Status.SUCCESS,
        condition("object_on", object="book", target="shelf"): Status.SUCCESS,
        condition("object_on", object="apple", target="fridge"): Status.SUCCESS,
        condition("battery_low"): Status.FAILURE,
        condition("obstacle_ahead"): Status.FAILURE,
        condition("near", target="me"): Status.FAILURE,
    }
    for node, expected in checks.items():
        result = run_tree(world, node, 1)
        assert result.status is expected, node.describe()
        assert result.ticks == 1
    assert world.facts() == before


def test_an_unknown_entity_fails_with_its_name_and_a_missing_argument_is_refused(
    world: World,
) -> None:
    result = run_tree(world, action("go_to", target="garage"), 1)
    assert result.failed is not None
    assert result.failed.feedback == "there is no 'garage' in this world"
    with pytest.raises(WorldError, match="place needs object, target"):
        behaviour(world, "place")


def test_preconditions_are_checked_against_the_world(world: World) -> None:
    assert world.check("reachable(target)", {"target": "kitchen"}) == (True, "")
    assert world.check("reachable(target)", {"target": "bedroom"}) == (
        False, "the bedroom door is closed")
    assert world.check("known(target)", {"target": "phone"}) == (
        False, "I don't know where the phone is")
    assert world.check("gripper_empty", {}) == (True, "")
    assert world.check("near(object)", {"object": "cup"})[0] is False
    assert world.check("openable(target)", {"target": "sink"}) == (
        False, "the sink does not open")
    assert world.check("at_dock", {}) == (True, "")


def test_facts_have_the_shape_of_diagbt_run_json(world: World) -> None:
    facts = world.facts()
    assert set(facts) == {"robot_room", "robot_near", "holding", "battery", "objects",
                          "doors", "devices", "containers", "known", "last_seen",
                          "contents", "temperature", "clean", "plants"}
    assert facts["robot_room"] == "hallway" and facts["robot_near"] == "charging_dock"
    assert facts["holding"] is None and facts["battery"] == 100.0
    assert facts["objects"]["phone"] == "bed" and facts["objects"]["towel"] == "bathroom"
    assert facts["devices"] == {"stove": "off", "microwave": "off", "tv": "off", "lamp": "off",
                                "console": "off", "kettle": "off"}
    assert facts["contents"]["kettle"] == "empty" and facts["contents"]["juice"] == "juice"
    assert facts["temperature"]["pot"] == "cold" and facts["clean"]["plate"] == "dirty"
    assert facts["plants"] == {"plant": "dry"}
    assert facts["known"]["phone"] is False and facts["known"]["cup"] is True
    assert "phone" not in facts["last_seen"]
    assert facts["last_seen"]["keys"] == {"place": "shoe_rack", "room": "hallway"}


def test_the_view_is_plain_data_for_drawing(world: World) -> None:
    world.start_go_to("kitchen")
    world.advance(1.0)
    view = world.view()
    assert view.bounds == (14.0, 10.0)
    assert len(view.walls) >= 4 and {d[0] for d in view.doors} == set(world.state.doors)
    assert {o[0] for o in view.obstacles} == {"box", "chair"}
    assert len(view.path) >= 2 and view.robot.radius == 0.25
    assert view.visible == world.state.visible
    assert {o[0] for o in view.objects} == set(world.state.location)
    assert all(len(poly) == 4 for _, poly in view.obstacles)


def test_diagbt_run_json_says_the_status_and_where_things_are(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = tmp_path / "fetch.yaml"
    tree.write_text(
        "type: sequence\nchildren:\n"
        "  - {type: action, name: go_to, args: {target: counter}}\n"
        "  - {type: action, name: pick, args: {object: bowl}}\n",
        encoding="utf-8",
    )
    assert main(["run", str(tree), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["status"] == "SUCCESS" and doc["failed"] is None
    assert doc["world"]["holding"] == "bowl" and doc["world"]["objects"]["bowl"] == "robot"
    assert doc["world"]["robot_room"] == "kitchen" and doc["sim_seconds"] > 5


def test_diagbt_run_reports_the_failed_node_and_exits_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = tmp_path / "lost.yaml"
    tree.write_text("{type: action, name: go_to, args: {target: phone}}\n", encoding="utf-8")
    assert main(["run", str(tree)]) == 1
    out = capsys.readouterr().out
    assert "status: FAILURE" in out and "I don't know where the phone is" in out
    assert main(["run", str(tree), "--world", str(tmp_path / "none.yaml")]) == 2
    err = capsys.readouterr().err
    assert "none.yaml: no such world file (the worlds: apartment, office)" in err
    assert main(["run", str(tree), "--world", str(tmp_path)]) == 2  # a folder
    assert "is a directory, not a file" in capsys.readouterr().err


def test_every_behaviour_can_be_stopped_before_it_ever_ran(world: World) -> None:
    args = {"target": "kitchen", "object": "cup", "room": "kitchen", "text": "hi",
            "seconds": "1"}
    registry = register_primitives(world, Registry())
    for name in registry.names():
        binding = registry.get(name)
        assert binding is not None
        b = binding.factory(name, args)
        b.stop(Pt.INVALID)
        assert b.status is Pt.INVALID
    assert world.motion is None and world.time == 0


def test_give_needs_the_user_near_and_place_in_a_room_puts_it_on_the_floor(
    world: World,
) -> None:
    got = run_tree(world, sequence(action("go_to", target="counter"),
                                   action("pick", object="bowl")), 60)
    assert got.status is Status.SUCCESS
    far = run_tree(world, action("give", object="bowl"), 5)
    assert far.failed is not None and far.failed.feedback == "I am not near you"
    floor = run_tree(world, action("place", object="bowl", target="kitchen"), 5)
    assert floor.status is Status.SUCCESS
    assert world.facts()["objects"]["bowl"] == "kitchen" and world.holding is None
    again = sequence(action("pick", object="bowl"), action("go_to", target="me"),
                     action("give", object="bowl"),
                     condition("object_on", object="bowl", target="user"))
    assert run_tree(world, again, 90).status is Status.SUCCESS
    assert world.facts()["objects"]["bowl"] == "user"


def test_wait_refuses_a_number_that_is_not_one(world: World) -> None:
    result = run_tree(world, action("wait", seconds="soon"), 5)
    assert result.failed is not None and result.failed.feedback == "I can't wait 'soon' seconds"


def test_sight_needs_a_clear_line_the_chair_hides_the_book(world: World) -> None:
    spot = (9.0, 9.45)  # in the living room, 3.2 m from the shelf, the chair in between
    world.teleport(spot)
    assert world.robot_room == "living_room" and world.overlaps_solid() == []
    assert not world.is_visible("book")
    chair = world.bodies.obstacles["chair"].body
    chair.position = (chair.position.x, 7.2)  # pushed out of the line of sight
    world.bodies.space.reindex_shapes_for_body(chair)
    world.teleport(spot)
    assert world.is_visible("book") and world.knows("book")


def test_closing_a_door_the_robot_stands_beside_works_and_one_it_stands_in_is_refused(
    world: World,
) -> None:
    run_tree(world, action("go_to", target="kitchen_door"), 60)
    assert world.facts()["doors"]["kitchen_door"] == "open"
    closed = run_tree(world, action("close", target="kitchen_door"), 10)
    assert closed.status is Status.SUCCESS
    assert world.facts()["doors"]["kitchen_door"] == "closed"
    run_tree(world, action("open", target="kitchen_door"), 10)
    world.bodies.robot.position = world.nav.door_nodes["kitchen_door"][1]  # in the doorway
    refused = run_tree(world, action("close", target="kitchen_door"), 10)
    assert refused.failed is not None
    assert refused.failed.feedback == "I am in the way of the kitchen door"


def test_report_seen_says_what_is_in_sight_aloud(world: World) -> None:
    assert run_tree(world, action("report_seen"), 5).status is Status.SUCCESS
    assert world.spoken() == ["I can't see anything I know from here."]  # at the dock
    run_tree(world, sequence(action("go_to", target="counter"), action("pick", object="bowl"),
                             action("report_seen")), 60)
    said = world.spoken()[-1]
    assert said.startswith("I can see the ") and said.endswith(".")
    assert "the cup" in said and "the bowl" not in said  # what it holds is not "seen"


def test_leave_room_goes_to_the_next_room_by_an_open_way(world: World) -> None:
    outside = run_tree(world, action("leave_room", room="kitchen"), 5)
    assert outside.status is Status.SUCCESS and world.motion is None
    assert outside.snapshot.nodes[0].feedback == "I am not in the kitchen"
    run_tree(world, action("go_to", target="kitchen"), 60)
    left = run_tree(world, action("leave_room", room="kitchen"), 60)
    assert left.status is Status.SUCCESS
    assert world.robot_room in ("hallway", "living_room")
    door = "bedroom_door"
    shut_in = sequence(action("go_to", target=door), action("open", target=door),
                       action("go_to", target="bedroom"), action("go_to", target=door),
                       action("close", target=door))
    assert run_tree(world, shut_in, 120).status is Status.SUCCESS
    assert world.robot_room == "bedroom"
    stuck = run_tree(world, action("leave_room", room="bedroom"), 10)
    assert stuck.failed is not None and stuck.failed.feedback == "the bedroom door is closed"


def test_leave_room_of_a_thing_that_is_no_room_fails(world: World) -> None:
    """A hand-written or imported tree's leave_room(room=cup) fails: a cup is no room."""
    result = run_tree(world, action("leave_room", room="cup"), 5)
    assert result.failed is not None and result.failed.feedback == "the cup is not a room"


def test_leave_room_stops_just_through_the_doorway(world: World) -> None:
    """Out of a room is just through its door: leaving the bathroom stops in the doorway's
    hallway side (about 2.5 s), not at the hallway's centre 7 m on."""
    world.force_door("bathroom_door", True)
    world.teleport(world.layout.room("bathroom").centre)
    door = next(d for d in world.layout.doors if d.id == "bathroom_door")
    left = run_tree(world, action("leave_room", room="bathroom"), 60)
    assert left.status is Status.SUCCESS and world.robot_room == "hallway"
    assert math.dist(world.robot_position, door.centre) < 0.6
    way = math.dist(world.layout.room("bathroom").centre, door.centre) + 0.5
    assert left.sim_seconds < way / world.layout.robot.speed + 1.5
    assert left.snapshot.nodes[0].feedback == "arrived at the hallway"

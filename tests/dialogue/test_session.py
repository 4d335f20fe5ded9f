"""The Session on a real world, real skills and the real encoder: the turn loop's edges
that the transcripts do not reach, and record -> replay --strict determinism."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagbt_tui.cli import main
from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.session import Session
from diagbt_tui.dialogue.transcript import save_transcript


def kinds(replies: list) -> list[str]:  # type: ignore[type-arg]
    return [r.kind for r in replies]


@pytest.mark.parametrize("text", ["", "   ", "x" * 50_000, "🤖🤖", "{a: [1, 2]}", "42", "\x00\x07"])
def test_bad_input_gets_one_error_or_unknown_answer(session: Session, text: str) -> None:
    replies = session.say(text)
    assert replies and replies[-1].kind in ("error", "question", "info")
    assert session.running is None


def test_a_recorded_session_replays_strictly_the_same(session: Session, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    session.say("go to the kitchen")
    session.step(2.0)
    session.say("then switch on the tv")
    session.run_until_idle()
    session.say("bring me the mug")
    session.say("the blue one")
    session.run_until_idle()
    assert session.facts()["objects"]["blue_mug"] == "user"
    path = tmp_path / "recorded.yaml"
    save_transcript(session.transcript_document(), path)
    code = main(["replay", str(path), "--strict", "--skills", str(tmp_path / "other")])
    assert code == 0, capsys.readouterr().out


def test_the_last_edit_marks_nodes_of_the_running_tree_and_undo_restores_it(
        session: Session) -> None:
    session.say("go to the living room")
    session.step(1.0)
    before = session.tree
    assert kinds(session.say("also switch on the tv")) == ["confirm"]
    snapshot = session.snapshot()
    assert snapshot is not None
    ids = {s.id for s in snapshot.nodes}
    assert session.last_edit_ids and set(session.last_edit_ids) <= ids
    assert any(s.node.name == "switch_on" for s in snapshot.nodes
               if s.id in session.last_edit_ids)
    assert kinds(session.undo()) == ["confirm"]
    assert session.tree == before
    assert kinds(session.undo()) == ["info"]  # nothing left to undo


def test_a_lesson_nests_only_so_deep_and_skip_is_a_way_out(session: Session) -> None:
    session.say("serve breakfast")
    session.say("yes")
    assert "make toast either" in session.say("make toast")[0].text
    assert "bake bread either" in session.say("bake bread")[0].text
    assert "too many new things" in session.say("knead the dough")[0].text
    assert "What next" in session.say("skip")[0].text
    session.say("switch on the stove")
    assert "1. switch on the stove" in session.say("done")[0].text
    assert "Now I know how to bake bread" in session.say("yes")[0].text
    assert "make toast" in session.say("done")[0].text
    assert "Now I know how to make toast" in session.say("yes")[0].text
    session.say("done")
    replies = session.say("yes")
    assert kinds(replies)[:2] == ["confirm", "tree"]
    assert {"serve_breakfast", "make_toast", "bake_bread"} <= set(session.store.names())


def test_replay_json_prints_one_object_per_turn(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("diagbt_transcript: 1\nturns:\n  - user: go to the kitchen\n"
                    "  - wait: idle\n  - expect: {status: SUCCESS}\n", encoding="utf-8")
    assert main(["replay", str(path), "--json", "--check"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [sorted(x)[0] for x in lines] and lines[0]["user"] == "go to the kitchen"
    assert lines[0]["robot"][0]["kind"] == "tree"
    assert lines[2]["ok"] is True


def test_a_failing_expectation_fails_the_check(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("diagbt_transcript: 1\nturns:\n  - user: go to the kitchen\n"
                    "  - wait: idle\n  - expect: {world: {robot_room: bathroom}}\n",
                    encoding="utf-8")
    assert main(["replay", str(path), "--check"]) == 1
    assert "world.robot_room is 'kitchen', expected 'bathroom'" in capsys.readouterr().out
    assert main(["replay", str(path)]) == 0  # without --check it only reports


def test_a_broken_transcript_is_one_line_and_exit_2(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("diagbt_transcript: 2\nturns: []\n", encoding="utf-8")
    assert main(["replay", str(path), "--check"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "diagbt_transcript: 1" in err


def test_every_node_of_the_running_tree_says_why_it_is_there(session: Session) -> None:
    session.say("go to the bedroom and avoid obstacles if you encounter them")
    assert session.tree is not None and session.explain
    reasons = {w.node_id: w for w in session.explain}
    from diagbt_tui.bt.spec import iter_nodes

    for node_id, node in iter_nodes(session.tree):
        if node.is_leaf:
            assert node_id in reasons, node_id
    by = [reasons[i].by for i, n in iter_nodes(session.tree)
          if n.name == "go_to" and n.arg("target") == "bedroom" and i in reasons]
    assert any("go to" in b for b in by)  # the user's words, through the synonym
    assert any(w.by.startswith("repair") for w in session.explain)  # the door
    assert any(w.by.startswith("habit") for w in session.explain)  # the guard


def test_a_correction_after_the_task_ended_runs_the_request_again_corrected(
        session: Session) -> None:
    session.say("go to the kitchen")
    session.run_until_idle()
    replies = session.say("I meant the living room")
    assert kinds(replies) == ["confirm", "tree"]
    session.run_until_idle()
    assert session.facts()["robot_room"] == "living_room"
    assert session.status == "SUCCESS"


def test_then_after_the_task_ended_is_a_new_task(session: Session) -> None:
    session.say("go to the kitchen")
    session.run_until_idle()
    assert kinds(session.say("then switch on the tv")) == ["tree"]
    session.run_until_idle()
    assert session.facts()["devices"]["tv"] == "on"


@pytest.mark.slow
@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=80))
def test_any_text_gets_an_answer_and_never_an_exception(session: Session, text: str) -> None:
    replies = session.say(text)
    assert replies and all(r.text for r in replies)
    session.say("never mind")


def test_an_old_each_room_skill_file_is_read_as_a_loop_over_the_rooms(
        session: Session) -> None:
    from diagbt_tui.bt.spec import NodeType
    from diagbt_tui.memory.skill import Skill

    visit = {"type": "sequence", "children": [
        {"type": "action", "name": "go_to", "args": {"target": "{each:room}"}},
        {"type": "action", "name": "look_for", "args": {"object": "{object}"}}]}
    old = Skill.from_dict({"name": "search", "kind": "skill",
                           "params": [{"name": "object", "type": "object"}],
                           "tree": {"type": "fallback", "children": [visit]}})
    assert old.tree is not None and old.tree.type is NodeType.FOR_EACH
    assert old.tree.over == "rooms" and old.tree.stop_on.value == "success"
    assert [leaf.arg_map for leaf in old.tree.leaves()] == [
        {"target": "{room}"}, {"object": "{object}"}]
    session.store.save(old)
    tree = session.parts.guards.expand("search", {"object": "keys"})
    assert tree.type is NodeType.FOR_EACH  # the engine runs the loop, room by room


def test_a_habit_said_while_idle_guards_later_tasks_until_undone(session: Session) -> None:
    assert "from now on" in session.say("avoid obstacles if you encounter them")[0].text
    session.say("go to the kitchen")
    assert session.tree is not None
    assert any(n.name == "avoid_obstacle" for n in session.tree.leaves())
    session.say("never mind")
    session.say("stop avoiding obstacles")
    session.say("avoid obstacles if you encounter them")
    assert kinds(session.undo()) == ["confirm"]  # "undo" right after it takes it back
    session.say("go to the kitchen")
    assert not any(n.name == "avoid_obstacle" for n in session.tree.leaves())
    assert "wasn't avoiding obstacles" in session.say("stop avoiding obstacles")[0].text


def test_a_new_instruction_instead_of_an_answer_drops_the_question(session: Session) -> None:
    assert kinds(session.say("bring me the mug")) == ["question"]
    assert kinds(session.say("go to the kitchen")) == ["tree"]
    assert session.pending is None
    assert kinds(session.say("pick up the bowl")) == ["tree"]
    session.run_until_idle()
    assert kinds(session.say("pick up the cup")) == ["question"]  # the gripper is full
    assert kinds(session.say("go to the living room now")) == ["tree"]


def test_without_the_habit_the_box_stops_the_robot_on_the_way_to_the_bedroom(
        session: Session) -> None:
    session.say("go to the bedroom")
    session.run_until_idle()
    assert session.status == "FAILURE"
    assert any("A box is in my way" in r.text for r in session.pop_events())


def test_a_recording_that_taught_a_skill_replays_from_the_memory_it_started_with(
        tmp_path: Path, encoder, capsys: pytest.CaptureFixture[str]) -> None:  # type: ignore[no-untyped-def]
    memory = tmp_path / "memory"
    session = open_session("apartment", 0, memory, encoder, skills_source=str(memory))
    session.say("dance")
    session.say("yes")
    session.say("say la la la")
    session.say("done")
    session.say("yes")
    assert (memory / "dance.yaml").is_file()
    path = tmp_path / "recorded.yaml"
    save_transcript(session.transcript_document(), path)
    assert main(["replay", str(path), "--strict"]) == 0, capsys.readouterr().out


def test_a_thing_of_the_wrong_kind_is_said_once_and_leaves_no_question(
        session: Session) -> None:
    replies = session.say("switch on the bed")
    assert kinds(replies) == ["error"] and "needs a device" in replies[0].text
    assert session.pending is None
    assert session.say("go to the kitchen")[-1].kind == "tree"


@pytest.mark.parametrize("text", ["go to the kitchen and then switch on the bed",
                                  "switch on the tv and the bed"])  # the verb it borrowed
def test_the_wrong_kind_of_thing_names_the_step_not_the_whole_request(
        session: Session, text: str) -> None:
    (reply,) = session.say(text)
    assert reply.text.startswith("I can't switch on the bed: that needs a device.")


@pytest.mark.parametrize("request_text", ["pick up the unicorn", "bring me the mug",
                                          "find my phone"])
def test_stop_and_undo_always_escape_a_pending_question(session: Session,
                                                        request_text: str) -> None:
    session.say(request_text)
    assert session.pending is not None
    assert kinds(session.say("stop")) == ["info"] and session.pending is None
    session.say(request_text)
    assert kinds(session.say("undo")) == ["info"] and session.pending is None


def test_a_new_task_instead_of_an_answer_drops_any_pending_question(session: Session) -> None:
    first = session.say("pick up the unicorn")[-1].text
    second = session.say("bring me the mug")[-1]
    assert second.kind == "question" and second.text != first and "mug" in second.text
    third = session.say("fly to the moon")[-1]
    assert third.kind == "question" and "fly" in third.text
    assert session.say("go to the kitchen")[-1].kind == "tree" and session.pending is None


def test_a_yes_no_question_is_answered_by_its_option_number(session: Session) -> None:
    session.say("pick up the red mug")
    session.run_until_idle()
    question = session.say("pick up the bowl")[-1]
    assert question.kind == "question" and question.options == ("yes", "no")
    assert session.say("1")[-1].kind == "tree" and session.pending is None


def test_an_unknown_name_is_offered_only_things_that_fit_the_step(session: Session) -> None:
    question = session.say("switch off the radio")[-1]
    assert question.kind == "question" and question.option_ids
    devices = {e.id for e in session.entities if "device" in e.categories}
    assert set(question.option_ids) <= devices


def test_a_name_like_nothing_gets_no_guess_and_a_name_answers_it(session: Session) -> None:
    """"fan" is no nearer than 0.5 to any name by meaning: no guess is offered ("Say
    another name"), and a name given as the answer ("the tv") answers it."""
    question = session.say("switch off the fan")[-1]
    assert question.kind == "question" and question.option_ids == ()
    assert "Say another name" in question.text
    (reply,) = session.say("the tv")
    assert (reply.kind, reply.text) == ("info", "The tv is already off.")
    session.say("switch off the fan")
    (reply,) = session.say("bring me the mug")  # a new task instead: planned as one
    assert reply.kind == "question" and "mug" in reply.text


def test_a_word_that_only_looks_like_a_plural_is_offered_no_look_alike(
        session: Session) -> None:
    """"look for my glasses": a word of its own is no misspelling, so the cup (alias
    "glass") is not offered: "I don't know anything called 'glasses'."."""
    (question,) = session.say("look for my glasses")
    assert question.text.startswith("I don't know anything called 'glasses'.")
    assert "cup" not in question.option_ids and "keys" not in question.option_ids


def test_undo_says_what_it_took_back_in_one_plain_line(session: Session) -> None:
    session.say("go to the kitchen")
    session.step(1.0)
    session.say("say hello while you drive")
    undone = session.say("undo")[-1].text
    assert undone == "Undone (it was: I'll say 'hello' at the same time)."


def test_yes_and_a_step_fix_while_teaching_are_not_steps_to_learn(session: Session) -> None:
    session.say("tidy up the kitchen")
    assert "need at least one step" in session.say("yes")[-1].text
    session.say("go to the kitchen")
    session.say("pick up the bowl")
    assert "What next" in session.say("no, step 2 is pick up the cup")[-1].text
    readback = session.say("done")[-1].text
    assert "2. pick up the cup" in readback and "bowl" not in readback
    replies = session.say("yes")
    assert kinds(replies) == ["confirm", "tree"]
    assert {s.name for s in session.store.learned()} == {"tidy_up"}


@pytest.mark.parametrize(("text", "expected"), [
    ("switch on", "Switch on what? Say it again with the device you mean."),
    ("wait", "How long should I wait? Say it again with a time, like 'wait 5 seconds'."),
    ("please pause", "How long should I wait?"),
    # a wait with no time is asked about, though the steps around it name a place
    ("go to the couch, wait there and come back", "How long should I wait?"),
    ("what can you do", "I can go to places"),
    ("thanks", "You're welcome."),
    ("tell me a joke", "I'm better at fetching things than at jokes."),  # not said aloud
    # asked for in any words, a joke is declined, never "a joke" said out loud
    ("can you tell me a joke?", "I'm better at fetching things than at jokes."),
    ("please tell me a joke", "I'm better at fetching things than at jokes."),
    ("tell me a joke please", "I'm better at fetching things than at jokes."),
    ("tell me another joke", "I'm better at fetching things than at jokes."),
    ("tell us a joke", "I'm better at fetching things than at jokes."),
])
def test_small_talk_and_a_bare_verb_get_a_short_answer_and_no_lesson(
        session: Session, text: str, expected: str) -> None:
    replies = session.say(text)
    assert len(replies) == 1 and replies[0].text.startswith(expected)
    assert session.pending is None and not session.teacher.active


@pytest.mark.parametrize("text", ["the green one", "{a: [1]}"])
def test_words_with_no_verb_are_not_offered_as_a_skill_to_learn(session: Session,
                                                                text: str) -> None:
    replies = session.say(text)
    assert kinds(replies) == ["error"] and "didn't understand" in replies[0].text
    assert session.pending is None


def test_a_short_new_task_instead_of_a_yes_or_no_is_done(session: Session) -> None:
    session.say("pick up the red mug")
    session.run_until_idle()
    assert session.say("pick up the bowl")[-1].options == ("yes", "no")
    assert session.say("charge")[-1].kind == "tree" and session.pending is None


def test_undo_right_after_stop_carries_on_from_the_halted_step(session: Session) -> None:
    session.say("go to the kitchen and then go to the bedroom")
    for _ in range(600):  # until the first step is done and the robot drives on
        session.step(0.5)
        snap = session.snapshot()
        assert snap is not None and session.busy
        if snap.by_id()["0.0"].status.value == "SUCCESS":
            break
    session.step(1.0)
    assert session.world.facts()["robot_room"] != "bedroom"
    assert kinds(session.say("stop")) == ["confirm"]
    session.step(1.0)  # it brakes (the body coasts a few millimetres)
    here = session.world.robot_position  # type: ignore[attr-defined]
    session.step(5.0)
    assert math.dist(session.world.robot_position, here) < 0.01  # type: ignore[attr-defined]
    assert session.status == "INVALID"
    replies = session.say("undo")
    assert kinds(replies) == ["confirm"] and replies[0].text.startswith("OK, carrying on: I'll")
    assert "kitchen" not in replies[0].text and "bedroom" in replies[0].text
    # the plan pane still shows the whole plan, the finished step ticked off
    tree = session.snapshot()
    assert tree is not None and tree.by_id()["0.0"].node.arg("target") == "kitchen"
    assert tree.by_id()["0.0"].status.value == "SUCCESS"
    session.step(2.0)
    assert session.snapshot().by_id()["0.0"].status.value == "SUCCESS"  # type: ignore[union-attr]
    assert math.dist(session.world.robot_position, here) > 0.2  # type: ignore[attr-defined]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "bedroom"
    assert kinds(session.say("undo")) == ["info"]


def test_undo_after_stop_in_a_repaired_plan_does_not_redo_the_repair(session: Session) -> None:
    session.say("pick up the cup")
    session.run_until_idle()
    session.say("take the bowl to the bedroom")
    session.say("yes")  # put the cup down first: the plan is one step, a sequence of its own
    for _ in range(600):
        session.step(0.5)
        if session.world.facts()["holding"] == "bowl":
            break
    assert kinds(session.say("stop")) == ["confirm"]
    replies = session.say("undo")
    assert kinds(replies) == ["confirm"] and "cup" not in replies[0].text, replies[0].text
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "counter"


@pytest.mark.parametrize(("text", "said"), [
    ("if the bedroom door is closed open it",
     "I'll open the bedroom door if the bedroom door is not open."),
    ("when the battery is low charge yourself", "I'll charge my battery if my battery is low."),
    ("while the battery is not low, look for the keys",
     "I'll look for the keys and wait 2 seconds, again and again while my battery is not low."),
    ("check whether the wardrobe is shut", "I'll check the wardrobe is not open."),
    ("keep saying hello until the battery is low",
     "I'll say 'hello' until my battery is low (up to 10 tries)."),
    ("within 20 seconds go to the couch", "I'll go to the couch within 20 seconds."),
    ("within 1 second go to the couch", "I'll go to the couch within 1 second."),
    ("within a minute go to the couch", "I'll go to the couch within 1 minute."),
    ("go to the couch within 2 minutes", "I'll go to the couch within 2 minutes."),
    ("go to the couch within 90 seconds", "I'll go to the couch within 90 seconds."),
    ("wait half a minute", "I'll wait 30 seconds."),
    ("wait 2 minutes", "I'll wait 2 minutes."),
    ("wait until the tv is on", "I'll wait until the tv is on."),
    ("take me to the kitchen", "I'll go to the kitchen."),
    ("come back", "I'll go to you."),
    ("take the red mug to me", "I'll pick up the red mug and give you the red mug."),
    ("look for the phone while saying searching",
     "I'll look for the phone and at the same time say 'searching'."),
    ("put the red mug on the coffee table",
     "I'll pick up the red mug and put the red mug on the coffee table."),
    ("put the apple in the fridge and close it",
     "I'll open the fridge, pick up the apple, put the apple in the fridge and close the fridge."),
    # a plural thing takes a plural verb
    ("if the keys are on the shoe rack pick them up",
     "I'll pick up the keys if the keys are on the shoe rack."),
    ("are the keys on the shoe rack?", "I'll check the keys are on the shoe rack."),
    # a thing in a container is in it: "the apple is in the fridge", not "on"
    ("is the apple in the fridge?", "I'll check the apple is in the fridge."),
    # checks joined by "and" are said joined, not one as the other's condition
    ("if the tv is on and the remote is on the couch, turn the tv off",
     "I'll switch off the tv if the tv is on and the remote is on the couch."),
    ("if all the doors are closed say hello",
     "I'll say 'hello' if the kitchen door is not open, the living room door is not open, "
     "the bedroom door is not open and the bathroom door is not open."),
    # the doors shut already are said so ("... are already closed."), not listed again
    ("close all the doors", "I'll close the kitchen door and close the living room door."),
    ("switch off the tv and the stove", "The tv and the stove are already off."),
    ("switch off the switched-on tv", "The tv is already off."),
    ("switch off the switched-on devices", "I'll switch off the stove if the stove is on, "
     "switch off the microwave if the microwave is on, switch off the tv if the tv is on, "
     "switch off the lamp if the lamp is on, switch off the game console if the game "
     "console is on, and switch off the kettle if the kettle is on."),
])
def test_a_plan_with_checks_is_said_as_plain_english(session: Session, text: str,
                                                     said: str) -> None:
    replies = session.say(text)
    assert replies[-1].text == said


@pytest.mark.parametrize(("text", "answer"), [
    ("is the tv on?", "No, the tv is off."),
    ("are the keys on the shoe rack?", "Yes, the keys are on the shoe rack."),
    ("is the fridge closed?", "Yes, the fridge is not open."),
    ("can you see the keys?", "No, I can't see the keys."),
    ("are all the doors closed?", "No, the kitchen door is open and the living room door is open."),
    # steps that end in a check are answered too, checked by the thing: "No, the stove
    # is off."
    ("go check on the stove", "No, the stove is off."),
    ("go to the stove and check if it is on", "No, the stove is off."),
])
def test_a_yes_no_question_is_checked_and_answered(session: Session, text: str,
                                                   answer: str) -> None:
    assert kinds(session.say(text)) == ["tree"]
    assert session.run_until_idle()
    assert [r.text for r in session.pop_events()] == [answer]


@pytest.mark.parametrize(("text", "answer"), [
    ("where are the keys?", "The keys are on the shoe rack."),
    ("where's the apple", "The apple is in the fridge."),
    ("where is my phone?", "I don't know where the phone is."),
    ("where is the mug?", "The red mug is on the counter and the blue mug is on the kitchen "
                          "table."),
    ("where are the mugs?", "The red mug is on the counter and the blue mug is on the kitchen "
                            "table."),
    ("where is the kitchen?", "The kitchen is next to the hallway (through the kitchen door) "
                              "and the living room."),
    # "you" is the robot here, not the user, and no second thing named
    ("where did you put the keys?", "The keys are on the shoe rack."),
    ("where did you see the keys?", "The keys are on the shoe rack."),  # not understood
    # "glasses" only look like the plural of the cup's alias "glass": not the cup's place
    ("where are my glasses?", "I can tell you where a thing is: name one, like 'where are "
                              "the keys?'"),
])
def test_where_a_thing_is_is_answered_not_learned(session: Session, text: str,
                                                 answer: str) -> None:
    replies = session.say(text)
    assert [(r.kind, r.text) for r in replies] == [("info", answer)]
    assert session.pending is None and not session.busy


def test_the_open_door_is_one_open_now(session: Session) -> None:
    """A state before a name picks among the things the world shows in that state."""
    (reply,) = session.say("close the open door")  # the kitchen and living room doors
    assert reply.kind == "question"
    assert reply.text == "Which door do you mean: the kitchen door or the living room door?"
    session.say("never mind")
    session.world.force_door("living_room_door", False)  # type: ignore[attr-defined]
    (reply,) = session.say("close the open door")
    assert (reply.kind, reply.text) == ("tree", "I'll close the kitchen door.")


def test_the_answer_to_which_door_keeps_the_state_word(session: Session) -> None:
    """"if you see the open door close it", "the kitchen door": the open kitchen door."""
    (reply,) = session.say("if you see the open door close it")
    assert reply.kind == "question" and reply.text.startswith("Which door do you mean")
    (reply,) = session.say("the kitchen door")
    assert (reply.kind, reply.text) == (
        "tree", "I'll close the kitchen door if the kitchen door is open.")


def _teach_find_and_free_the_gripper(session: Session) -> None:
    """find(object) taught as in Fig. 6 (it looks around every room), the phone put down."""
    for text in ("find my phone", "go to each room and look for it", "then pick it up",
                 "done", "yes"):
        session.say(text)
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say("put it on the bed")
    session.run_until_idle()


def test_a_taught_skill_that_fails_offers_to_be_taught_anew(session: Session) -> None:
    _teach_find_and_free_the_gripper(session)
    session.pop_events()
    # the apple is in the closed fridge: looking around every room cannot see it
    session.say("find the apple")
    session.run_until_idle()
    (offer,) = session.pop_events()
    assert session.status == "FAILURE" and offer.kind == "question"
    assert "That was part of 'find', which you taught me." in offer.text
    assert offer.text.endswith("Shall I learn another way to find the apple? (yes or no)")
    assert session.say("yes")[0].text.startswith("OK. How should I find the apple?")
    for text in ("go to the kitchen", "open the fridge", "look for it", "pick it up", "done"):
        session.say(text)
    replies = session.say("yes")
    assert [r.kind for r in replies] == ["confirm", "tree"]
    find = session.store.get("find")
    assert find is not None and find.version == 2 and "open" in {n.name for n in find.tree.leaves()}  # type: ignore[union-attr]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["holding"] == "apple"


def test_a_failed_taught_skill_is_kept_when_the_user_says_no(session: Session) -> None:
    _teach_find_and_free_the_gripper(session)
    session.say("find the apple")
    session.run_until_idle()
    assert session.pending is not None and session.pending.kind == "relearn"
    assert session.say("no")[0].text == "OK, I'll keep it as it is."
    assert session.pending is None and session.store.get("find").version == 1  # type: ignore[union-attr]


def test_a_skill_taught_anew_carries_on_with_the_plan_it_failed_in(session: Session) -> None:
    _teach_find_and_free_the_gripper(session)
    session.say("say hello and then find the apple and then go to the couch")
    session.run_until_idle()
    assert session.pending is not None and session.pending.kind == "relearn"
    session.say("yes")
    for text in ("go to the kitchen", "open the fridge", "look for it", "pick it up", "done"):
        session.say(text)
    replies = session.say("yes")
    assert [r.kind for r in replies] == ["confirm", "tree"]
    assert replies[1].text == "I'll find the apple and go to the couch."
    assert session.snapshot().by_id()["0.0"].status.value == "SUCCESS"  # type: ignore[union-attr]
    assert session.run_until_idle() and session.status == "SUCCESS"
    facts = session.facts()
    assert facts["holding"] == "apple" and facts["robot_room"] == "living_room"


def test_a_check_that_holds_is_not_said_as_why_a_while_loop_failed(session: Session) -> None:
    # the battery check fails under its inverter (the battery is fine): the search is what
    # failed, and only the search is said
    session.say("while the battery is not low look for the red mug")
    session.run_until_idle()
    (failed,) = session.pop_events()
    assert session.status == "FAILURE" and failed.kind == "error"
    assert "can't see the red mug" in failed.text and "battery" not in failed.text


def test_a_negated_check_that_does_not_hold_says_what_it_found(session: Session) -> None:
    # the living room door is open already: "is closed" does not hold, nothing to do
    session.say("if the living room door is closed open it")
    session.run_until_idle()
    (said,) = session.pop_events()
    assert session.status == "SUCCESS"
    assert said.text == "Nothing to do: the living room door is open."


@pytest.mark.parametrize("text", ["if the tv is on, turn it off", "turn off the tv if it's on"])
def test_a_condition_that_does_not_hold_is_nothing_to_do_not_a_failure(
        session: Session, text: str) -> None:
    """A step to do only if the tv is on, with the tv off, is "Nothing to do: the tv is
    off.", not a failure."""
    session.say(text)
    assert session.run_until_idle()
    assert [(r.kind, r.text) for r in session.pop_events()] == [
        ("info", "Nothing to do: the tv is off.")]
    assert session.say("did it work?")[0].text == "Nothing to do: the tv is off."


@pytest.mark.parametrize(("answer", "said"), [
    ("go to the kitchen", "I'll go to the kitchen."),  # the user moved on
    ("the bathroom one", "I'll open the bathroom door."),
    ("open the bathroom door", "I'll open the bathroom door."),
])
def test_a_whole_new_task_as_the_answer_to_which_is_done_instead(
        session: Session, answer: str, said: str) -> None:
    assert session.say("open the door")[0].kind == "question"
    assert session.say(answer)[-1].text == said
    assert session.pending is None


def test_pick_the_red_one_still_answers_which_mug(session: Session) -> None:
    assert session.say("pick up the mug")[0].kind == "question"
    assert session.say("pick the red one")[-1].text == "I'll pick up the red mug."


def test_an_otherwise_branch_gets_its_own_way_to_the_thing(session: Session) -> None:
    """The else step runs only when the if branch failed before it moved, so it gets its
    own go_to to its thing (the tv), never counting on the if branch's drive."""
    session.say("switch on the tv")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say("go to the fridge")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say("if the tv is off turn it on, otherwise turn it off")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["devices"]["tv"] == "off"


def test_make_sure_closes_only_what_is_open(session: Session) -> None:
    """"make sure the fridge is closed": close it if it is open, and do nothing (and
    succeed) when it is closed already."""
    session.say("open the fridge")
    assert session.run_until_idle() and session.facts()["containers"]["fridge"] == "open"
    (reply,) = session.say("make sure the fridge is closed")
    assert reply.text == "I'll close the fridge if the fridge is open."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["containers"]["fridge"] == "closed"
    session.say("make sure the fridge is closed")
    assert session.run_until_idle() and session.status == "SUCCESS"


def test_what_are_you_doing_says_the_running_plan(session: Session) -> None:
    assert session.say("what are you doing?")[-1].text.startswith("Nothing")
    session.say("go to the fridge")
    (reply,) = session.say("what are you doing")
    assert (reply.kind, reply.text) == ("info", "I'm working on this: go to the fridge.")
    assert session.busy  # a question, not an edit: the task goes on
    assert session.run_until_idle() and session.status == "SUCCESS"


def test_put_it_back_puts_it_where_it_was_picked_up(session: Session) -> None:
    session.say("pick up the keys")
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "robot"
    session.say("go to the fridge")
    session.run_until_idle()
    (reply,) = session.say("put them back")
    assert reply.text == "I'll put the keys on the shoe rack."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["keys"] == "shoe_rack"
def test_things_taken_to_one_place_all_end_up_there(session: Session) -> None:
    assert kinds(session.say("take the keys and the book to the couch")) == ["tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    facts = session.facts()
    assert facts["objects"]["keys"] == facts["objects"]["book"] == "couch"
    assert facts["holding"] is None


def test_a_step_about_what_a_guarded_step_handled_is_skipped_with_it(session: Session) -> None:
    """The remote is in the living room: from the kitchen the robot does not see it, so it
    neither picks it up nor tries to give it (that step failed, unguarded)."""
    replies = session.say("go to the kitchen, then if you see the remote pick it up, "
                          "then bring it to me")
    assert kinds(replies) == ["tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    facts = session.facts()
    assert facts["robot_room"] == "kitchen" and facts["objects"]["remote"] == "couch"


def test_drop_them_after_going_somewhere_puts_them_down_there(session: Session) -> None:
    session.say("pick up the keys")
    session.run_until_idle()
    assert kinds(session.say("go to the kitchen and drop them")) == ["tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["keys"] == "kitchen"


def test_putting_a_thing_into_a_closed_container_opens_it_first(session: Session) -> None:
    assert session.facts()["containers"]["fridge"] == "closed"
    (reply,) = session.say("get the cup and put it in the fridge")
    assert "open the fridge" in reply.text
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "fridge"


def test_tell_me_when_you_are_done_is_added_to_the_running_task(session: Session) -> None:
    session.say("go to the fridge")
    (reply,) = session.say("tell me when you're done")
    assert (reply.kind, reply.text) == ("confirm", "OK, after that I'll say 'i am done'.")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_near"] == "fridge"


def test_avoid_obstacles_then_try_again_still_gets_round_the_box_when_asked(
        session: Session) -> None:
    session.say("go to the bedroom")  # the hallway box is in the way
    assert session.run_until_idle() and session.status == "FAILURE"
    (event,) = session.pop_events()
    assert event.text == "A box is in my way. Shall I go round it? (and from now on?)"
    session.say("avoid obstacles")
    session.say("try again")
    assert session.run_until_idle() and session.status == "SUCCESS"


@pytest.mark.parametrize("habit", [None, "avoid obstacles"])
def test_a_drive_stopped_by_a_closed_door_says_the_door_and_no_obstacle_hint(
        session: Session, habit: str | None) -> None:
    """Shut in the living room (both its doors closed once the plan was made): the drive
    fails on the door, no obstacle is ahead, so no "avoid obstacles" hint. With the habit
    on too: "I couldn't finish: the living room door is closed.", not the guard's check."""
    if habit:
        session.say(habit)
    session.say("go to the living room")
    session.run_until_idle()
    session.pop_events()
    session.say("go to the hallway")
    for door in ("kitchen_door", "living_room_door"):
        session.world.force_door(door, False)  # type: ignore[attr-defined]
    assert session.run_until_idle() and session.status == "FAILURE"
    (event,) = session.pop_events()
    assert event.text == "I couldn't finish: the living room door is closed."


@pytest.mark.parametrize("text", ["i want the remote", "can i have the remote please",
                                  "get the remote for me", "could you grab me the remote"])
def test_a_thing_the_user_asks_to_have_ends_up_with_the_user(session: Session,
                                                             text: str) -> None:
    assert kinds(session.say(text)) == ["tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["remote"] == "user"


def test_a_casual_put_moves_the_thing_there(session: Session) -> None:
    (reply,) = session.say("pop the cup in the microwave")
    assert reply.text == ("I'll pick up the cup, open the microwave and put the cup in the "
                          "microwave.")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "microwave"


def test_a_thing_already_in_the_state_asked_for_is_done_not_failed(session: Session) -> None:
    """"switch off everything" with only the tv on: the stove and the microwave are off
    already, which is the step's goal; the plan goes on and switches off the tv. A plan
    with only such steps is said done already and runs nothing."""
    session.say("switch on the tv")
    assert session.run_until_idle() and session.facts()["devices"]["tv"] == "on"
    session.say("switch off everything")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert set(session.facts()["devices"].values()) == {"off"}
    (reply,) = session.say("close the fridge")  # closed from the start: nothing to run
    assert (reply.kind, reply.text) == ("info", "The fridge is already closed.")
    assert not session.busy
    session.say("close the fridge and switch on the tv")
    assert session.run_until_idle() and session.status == "SUCCESS"
    leaves = [s for s in session.snapshot().nodes if s.node.is_leaf]  # type: ignore[union-attr]
    assert leaves[0].node.name == "close"  # no drive to it
    assert leaves[0].feedback == "the fridge was already closed"


@pytest.mark.parametrize(("said", "answer"), [
    ("what are you holding?", "Nothing: my gripper is empty."),
    ("what is on the kitchen table?",
     "The blue mug, the spoon and the plate are on the kitchen table."),
    ("what's in the fridge", "The apple is in the fridge."),
])
def test_questions_about_the_gripper_and_a_place_are_answered(
        session: Session, said: str, answer: str) -> None:
    assert [(r.kind, r.text) for r in session.say(said)] == [("info", answer)]
    assert session.running is None


def test_what_are_you_holding_after_a_pick_and_a_place_emptied(session: Session) -> None:
    session.say("pick up the keys")
    assert session.run_until_idle()
    assert session.say("what are you holding")[-1].text == "I'm holding the keys."
    assert session.say("what is on the shoe rack")[-1].text == (
        "I don't know of anything on the shoe rack.")


def test_a_question_while_a_task_runs_is_answered_and_the_task_goes_on(
        session: Session) -> None:
    session.say("go to the fridge")
    assert [(r.kind, r.text) for r in session.say("is the tv on?")] == [
        ("info", "No, the tv is off.")]
    assert session.busy and session.tree is not None
    assert [leaf.name for leaf in session.tree.leaves()] == ["go_to"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_near"] == "fridge"
    (reply,) = session.say("go to the couch and then check whether the tv is on")
    assert reply.kind == "tree"  # a plan with a step in it is a task, not a question


def test_put_the_cup_away_puts_it_back_and_then_says_it_is_there(session: Session) -> None:
    session.say("pick up the cup")
    assert session.run_until_idle() and session.facts()["holding"] == "cup"
    assert session.say("put the cup away")[-1].text == "I'll put the cup on the counter."
    assert session.run_until_idle() and session.facts()["objects"]["cup"] == "counter"
    assert [(r.kind, r.text) for r in session.say("put it away")] == [
        ("info", "The cup is already on the counter.")]
    # said with "away" first it is the same put-away, not a put-down
    assert [(r.kind, r.text) for r in session.say("put away the cup")] == [
        ("info", "The cup is already on the counter.")]
    session.say("pick up the cup")
    assert session.run_until_idle()
    assert session.say("put back the cup")[-1].text == "I'll put the cup on the counter."


def test_a_plan_that_ends_in_back_is_no_put_back(session: Session) -> None:
    """"take the keys to the couch and come back" is a drive back to the user, not "put
    the keys back"; "put the keys back" then takes them back to the shoe rack, where they
    lay before."""
    (reply,) = session.say("take the keys and the remote to the couch, then come back")
    assert reply.kind == "tree" and reply.text.endswith("and go to you.")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["keys"] == session.facts()["objects"]["remote"] == "couch"
    assert [(r.kind, r.text) for r in session.say("put the keys back")] == [
        ("tree", "I'll pick up the keys and put the keys on the shoe rack.")]


def test_back_is_where_a_thing_lay_before_it_was_last_moved(session: Session) -> None:
    """After "take the keys to the kitchen", back was the kitchen ("already in the
    kitchen"); it is the shoe rack, and once there "put them away" says so."""
    session.say("take the keys to the kitchen")
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "kitchen"
    assert session.say("put the keys back")[-1].text == (
        "I'll pick up the keys and put the keys on the shoe rack.")
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "shoe_rack"
    assert [(r.kind, r.text) for r in session.say("put them away")] == [
        ("info", "The keys are already on the shoe rack.")]


def test_a_thing_handed_over_is_not_put_back(session: Session) -> None:
    """"put it back" with the cup handed over says "You have the cup: I can't take things
    from a person." and plans nothing."""
    session.say("bring me the cup")
    assert session.run_until_idle() and session.facts()["objects"]["cup"] == "user"
    assert [(r.kind, r.text) for r in session.say("put it back")] == [
        ("info", "You have the cup: I can't take things from a person.")]


def test_put_the_keys_and_the_remote_back_puts_each_back(session: Session) -> None:
    """Each thing named is put back (only the first was), or said to be there already."""
    session.say("pick up the keys")
    assert session.run_until_idle() and session.facts()["holding"] == "keys"
    assert [(r.kind, r.text) for r in session.say("put the keys and the remote back")] == [
        ("info", "The remote is already on the couch."),
        ("tree", "I'll put the keys on the shoe rack.")]
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "shoe_rack"


def test_a_search_starts_in_the_room_the_request_names(session: Session) -> None:
    """The phone's place is unknown: "from the bedroom" is where to look first."""
    assert session.say("bring me my phone from the bedroom")[-1].kind == "question"
    session.say("yes")
    assert session.tree is not None
    goals = [dict(leaf.arg_map)["target"] for leaf in session.tree.leaves()
             if leaf.name == "go_to"]
    assert goals[:2] == ["bedroom_door", "bedroom"]


def test_close_everything_leaves_every_door_and_container_closed(session: Session) -> None:
    """The doors come last: closing them first meant opening two again on the way to the
    wardrobe and the bathroom cabinet, and leaving them open."""
    session.say("avoid obstacles")  # the hallway box is in the way of the bedroom
    session.say("close everything")
    assert session.run_until_idle() and session.status == "SUCCESS"
    facts = session.facts()
    assert set(facts["doors"].values()) == {"closed"}
    assert set(facts["containers"].values()) == {"closed"}


@pytest.mark.parametrize(("room", "request_"), [
    ("living room", "close all the doors"), ("kitchen", "close every door"),
    ("living room", "close everything"), ("bedroom", "close all the doors")])
def test_closing_every_door_from_a_room_never_needs_a_closed_one_again(
        session: Session, room: str, request_: str) -> None:
    """From the living room (or the kitchen) it closed the kitchen door from the kitchen
    side, then the living room door, and was shut in: "the living room door is closed"."""
    session.say("avoid obstacles")  # the hallway box is in the way of the bedroom
    session.say(f"go to the {room}")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say(request_)
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    facts = session.facts()
    assert set(facts["doors"].values()) == {"closed"}
    if request_ == "close everything":
        assert set(facts["containers"].values()) == {"closed"}


def test_a_door_closed_before_a_drive_is_closed_from_the_side_the_drive_starts(
        session: Session) -> None:
    """From inside the bathroom it closed the bathroom door there and could not leave:
    "the bathroom door is closed"."""
    session.say("go to the bathroom")
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("close the bathroom door and go to the kitchen")
    assert reply.text == "I'll go to the hallway, close the bathroom door and go to the kitchen."
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    facts = session.facts()
    assert facts["doors"]["bathroom_door"] == "closed" and facts["robot_room"] == "kitchen"


def test_things_picked_up_and_taken_there_each_end_up_there(session: Session) -> None:
    """"pick up A and B and take them to Z": one at a time, each taken there: the keys
    and the book both end on the couch."""
    said = session.say("pick up the keys and the book and take them to the couch")
    assert kinds(said) == ["tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    facts = session.facts()
    assert facts["objects"]["keys"] == facts["objects"]["book"] == "couch"
    assert facts["holding"] is None


def test_go_check_on_a_device_goes_there_and_says_what_it_found(session: Session) -> None:
    """It only checked the stove was on, from the hallway, and failed ("go check on")."""
    (reply,) = session.say("go check on the stove")
    assert reply.text == "I'll go to the stove and check the stove is on."
    assert session.run_until_idle() and session.facts()["robot_room"] == "kitchen"
    assert [(r.kind, r.text) for r in session.pop_events()] == [("info", "No, the stove is off.")]


def test_did_you_and_a_step_of_the_last_task_asks_how_it_ended(session: Session) -> None:
    """"did you open them?" after "open all the doors" says how it ended ("No, I couldn't
    finish: ..."; the box blocks the way to the bedroom door), never opens them again."""
    session.say("open all the doors")
    assert session.run_until_idle() and session.status == "FAILURE"
    session.pop_events()
    (reply,) = session.say("did you open them?")
    assert reply.kind == "info" and reply.text.startswith("No, I couldn't finish: ")
    assert not session.busy


def test_what_did_you_do_says_the_last_task(session: Session) -> None:
    """"what did you do?" says the last task: "I did what you asked: go to the kitchen."."""
    session.say("go to the kitchen")
    assert session.run_until_idle()
    assert session.say("what did you do?")[0].text == "I did what you asked: go to the kitchen."


@pytest.mark.parametrize(("text", "answer"), [
    ("are you charging?", "Nothing: I'm waiting for you to tell me what to do."),  # it charged
    ("what are you holding now?", "Nothing: my gripper is empty."),  # not understood
])
def test_a_question_about_the_robot_now_is_answered_not_done(session: Session, text: str,
                                                             answer: str) -> None:
    assert [(r.kind, r.text) for r in session.say(text)] == [("info", answer)]
    assert not session.busy


def test_is_anything_on_names_the_devices_that_are(session: Session) -> None:
    """"is anything on?" names the devices that are on, or says "Nothing is on."."""
    assert session.say("is anything on?")[0].text == "Nothing is on."
    session.say("turn on the tv")
    assert session.run_until_idle()
    assert session.say("did I leave anything on?")[0].text == "The tv is on."


@pytest.mark.parametrize(("said", "reply"), [
    # the room the robot is in, never a question about which room
    ("leave the room", "I'll leave the hallway."),
    ("please get out of here", "I'll leave the hallway."),
    ("leave this room and go to the kitchen", "I'll leave the hallway and go to the kitchen."),
])
def test_leaving_the_room_is_the_room_the_robot_is_in(session: Session, said: str,
                                                      reply: str) -> None:
    (answer,) = session.say(said)
    assert (answer.kind, answer.text) == ("tree", reply)
    session.run_until_idle()
    assert session.facts()["robot_room"] != "hallway"



def test_did_you_about_a_step_of_no_task_is_answered_not_done(session: Session) -> None:
    """"did you pick up the cup?" after switching on the tv is answered, never done, and
    with no task yet "did you close them?" is "No: I haven't done anything yet."."""
    (reply,) = session.say("did you close them?")
    assert (reply.kind, reply.text) == ("info", "No: I haven't done anything yet.")
    session.say("switch on the tv")
    assert session.run_until_idle()
    (reply,) = session.say("did you pick up the cup?")
    assert (reply.kind, reply.text) == ("info", "No, I didn't pick up the cup in my last task.")
    assert not session.busy and session.facts()["holding"] is None
    assert session.say("did you switch it on?")[0].text.startswith("Yes, I finished")


def test_is_anything_open_names_the_open_doors_and_containers(session: Session) -> None:
    """"is anything open?" names the open doors and containers, or "Nothing is open."."""
    (reply,) = session.say("is anything open?")
    assert reply.text == "The kitchen door and the living room door are open."
    session.say("close the kitchen door and the living room door")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.say("is anything open?")[0].text == "Nothing is open."


def test_checking_two_things_answers_for_each(session: Session) -> None:
    """"check the stove and the tv" with both off said only "No, the stove is off." (the
    sequence of checks stops at the first that fails; the tv was never looked at)."""
    session.say("check the stove and the tv")
    assert session.run_until_idle()
    assert [r.text for r in session.pop_events()] == ["No, the stove is off and the tv is off."]
    session.say("turn on the tv")
    assert session.run_until_idle()
    session.pop_events()
    session.say("check the stove and the tv")
    assert session.run_until_idle()
    assert [r.text for r in session.pop_events()] == ["No, the stove is off."]


def test_a_second_thing_to_hold_is_asked_about_as_the_plan_will_be(session: Session) -> None:
    """"get the keys and the remote" with an empty gripper asks as the plan will be: "I'll
    be holding the keys by then. Shall I put them down first?"."""
    (question,) = session.say("get the keys and the remote")
    assert question.text == ("I can hold one thing at a time, and I'll be holding the keys by "
                             "then. Shall I put them down first?")
    (plan,) = session.say("yes")  # where it picked them up, not back at the dock
    assert plan.text == ("I'll pick up the keys, put the keys on the shoe rack and pick up "
                         "the remote.")
    session.run_until_idle()
    session.pop_events()
    session.say("put down the remote")
    session.run_until_idle()
    session.pop_events()
    session.say("go to the counter and pick up the bowl")
    session.run_until_idle()
    session.pop_events()
    (question,) = session.say("pick up the cup")
    assert question.text == "I'm holding the bowl. Shall I put it down first?"


@pytest.mark.parametrize(("said", "offered", "not_offered"), [
    ("go to the garage", None, "stove"),  # not the stove, though its alias is "range"
    ("bring me the keyz", "keys", None),  # slips of the keys are still offered
    ("switch on the micowave", "microwave", None),
])
def test_a_misspelling_is_offered_and_a_word_of_its_own_is_not(
        session: Session, said: str, offered: str | None, not_offered: str | None) -> None:
    question = session.say(said)[-1]
    assert question.kind == "question"
    assert offered is None or offered in question.option_ids
    assert not_offered is None or not_offered not in question.option_ids


def test_put_them_back_after_a_plan_that_moved_two_things_is_each(session: Session) -> None:
    """It named only the last thing ("The remote is already on the couch.")."""
    session.say("take the keys and the remote to the couch")
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "couch"
    session.pop_events()
    replies = session.say("put them back")
    assert [(r.kind, r.text) for r in replies] == [
        ("info", "The remote is already on the couch."),
        ("tree", "I'll pick up the keys and put the keys on the shoe rack.")]
    assert session.run_until_idle() and session.facts()["objects"]["keys"] == "shoe_rack"

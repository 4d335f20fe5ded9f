"""Teaching answered the way people answer: a list that ends in "done", "I don't know",
a step that is the skill itself, "undo" of a step, a memory file that holds another
skill. The Session on the real world, skills and encoder."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.repairs import unrepaired
from diagbt_tui.dialogue.session import Session


def learned(session: Session) -> set[str]:
    return {s.name for s in session.store.learned()}


def test_done_at_the_end_of_a_list_of_steps_ends_the_list(session: Session) -> None:
    session.say("find my phone")
    (reply,) = session.say("go to each room and look for it, then pick it up, done")
    assert reply.text == ("To find something, I'll: 1. go to each room and look for it "
                          "2. pick it up. Is that right?")
    assert [r.kind for r in session.say("yes")] == ["confirm", "tree"]
    assert learned(session) == {"find"}


def test_done_after_a_nested_lesson_reads_the_list_back_once_it_is_learned(
        session: Session) -> None:
    session.say("serve breakfast")
    session.say("yes")
    assert "make toast either" in session.say("make toast, then bring me the plate. done")[0].text
    session.say("switch on the stove")
    session.say("done")
    (reply,) = session.say("yes")
    assert reply.text.startswith("Thanks, now I know how to make toast.")
    assert "To serve breakfast, I'll: 1. make toast 2. bring you the plate" in reply.text
    assert learned(session) == {"make_toast"}


@pytest.mark.parametrize("text", ["I don't know", "no idea", "i'm not sure"])
def test_i_dont_know_as_the_first_answer_is_no_lesson_of_its_own(session: Session,
                                                                 text: str) -> None:
    session.say("find my phone")
    (reply,) = session.say(text)
    assert reply.kind == "info" and reply.text == "OK, I won't learn that now."
    assert session.pending is None and not session.teacher.active
    assert learned(session) == set()


def test_i_dont_know_after_some_steps_keeps_them(session: Session) -> None:
    session.say("find my phone")
    session.say("go to each room and look for it")
    (reply,) = session.say("I don't know")
    assert reply.kind == "question" and "done" in reply.text
    assert len(session.teacher.stack) == 1 and len(session.teacher.lesson.steps) == 1
    assert "1. go to each room and look for it" in session.say("done")[0].text


def test_i_dont_know_in_a_nested_lesson_leaves_that_step_out(session: Session) -> None:
    session.say("serve breakfast")
    session.say("yes")
    session.say("make toast")
    (reply,) = session.say("I don't know")
    assert "leave out 'make toast'" in reply.text and "Back to serve breakfast" in reply.text
    assert len(session.teacher.stack) == 1


@pytest.mark.parametrize("text", ["the red one", "maybe", "is it raining"])
def test_words_with_no_verb_are_not_a_step_to_learn(session: Session, text: str) -> None:
    session.say("find my phone")
    (reply,) = session.say(text)
    assert reply.text.startswith(f"I didn't understand the step '{text}'")
    assert len(session.teacher.stack) == 1


def test_a_question_in_a_lesson_is_answered_and_the_lesson_goes_on(session: Session) -> None:
    session.say("find my phone")
    (reply,) = session.say("where is the phone")
    assert (reply.kind, reply.text) == ("info", "I don't know where the phone is.")
    assert len(session.teacher.stack) == 1 and not session.teacher.lesson.steps
    assert session.pending is not None and session.pending.kind == "teach"


def test_what_can_you_do_while_teaching_says_the_steps_it_knows(session: Session) -> None:
    session.say("find my phone")
    (reply,) = session.say("what can you do")
    assert reply.kind == "question" and reply.text.startswith("I can go to places")
    assert len(session.teacher.stack) == 1 and not session.teacher.lesson.steps


def test_i_dont_know_with_no_question_is_not_a_task(session: Session) -> None:
    (reply,) = session.say("I don't know")
    assert reply.text == "I haven't asked anything. Tell me what to do."
    assert session.pending is None


def test_a_step_that_is_the_skill_being_taught_is_refused(session: Session) -> None:
    session.say("find my phone")
    session.say("go to each room and look for it")
    (reply,) = session.say("find it")
    assert reply.text.startswith("'find it' is what you are teaching me")
    assert len(session.teacher.stack) == 1 and len(session.teacher.lesson.steps) == 1


def test_a_nested_step_that_is_the_outer_skill_is_refused(session: Session) -> None:
    session.say("make breakfast")
    session.say("yes")
    session.say("make coffee")
    (reply,) = session.say("make breakfast")
    assert reply.text.startswith("'make breakfast' is what you are teaching me")
    assert len(session.teacher.stack) == 2
    session.say("switch on the microwave")
    session.say("done")
    assert "Back to make breakfast" in session.say("yes")[0].text
    session.say("done")
    assert [r.kind for r in session.say("yes")][:1] == ["confirm"]
    assert learned(session) == {"make_breakfast", "make_coffee"}


def test_relearning_refuses_a_step_that_calls_the_skill_itself(session: Session) -> None:
    for text in ("find my phone", "go to each room and look for it", "then pick it up",
                 "done", "yes"):
        session.say(text)
    session.run_until_idle()
    session.say("put it on the bed")
    session.run_until_idle()
    session.say("find the apple")
    session.run_until_idle()
    assert session.pending is not None and session.pending.kind == "relearn"
    session.say("yes")
    session.say("go to the kitchen")
    session.say("open the fridge")
    (reply,) = session.say("find it")
    assert reply.text.startswith("'find it' is what you are teaching me")
    session.say("look for it")
    session.say("pick it up")
    session.say("done")
    assert [r.kind for r in session.say("yes")] == ["confirm", "tree"]
    find = session.store.get("find")
    assert find is not None and find.version == 2


def test_undo_while_teaching_takes_back_only_the_last_step(session: Session) -> None:
    session.say("find my phone")
    session.say("go to each room and look for it")
    session.say("switch on the tv")
    (reply,) = session.say("undo")
    assert reply.kind == "question"
    assert reply.text.startswith("OK, I took back 'switch on the tv'.")
    assert session.pending is not None and session.pending.kind == "teach"
    session.say("pick it up")
    readback = session.say("done")[0].text
    assert "1. go to each room and look for it 2. pick it up" in readback
    assert "tv" not in readback


def test_undo_at_the_read_back_takes_back_the_last_step(session: Session) -> None:
    session.say("find my phone")
    session.say("go to each room and look for it")
    session.say("switch on the tv")
    session.say("done")
    (reply,) = session.say("undo")
    assert reply.text.startswith("OK, I took back 'switch on the tv'.")
    assert "1. go to each room and look for it." in session.say("done")[0].text


def test_undo_in_a_nested_lesson_takes_back_the_step_it_was_for(session: Session) -> None:
    session.say("serve breakfast")
    session.say("yes")
    session.say("switch on the stove")
    assert "make toast either" in session.say("make toast")[0].text
    assert session.say("undo")[0].text.startswith("OK, I took back 'make toast'.")
    assert len(session.teacher.stack) == 1
    assert "To serve breakfast, I'll: 1. switch on the stove." in session.say("done")[0].text



def test_undo_with_no_step_yet_still_drops_the_question(session: Session) -> None:
    session.say("find my phone")
    assert session.say("undo")[0].text == "OK, forget my question."
    assert session.pending is None and not session.teacher.active


def test_a_lesson_whose_file_holds_another_skill_is_kept_under_the_next_name(
        tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    memory = tmp_path / "skills"
    memory.mkdir()
    other = memory / "dance.yaml"
    other.write_text("name: wiggle\nkind: skill\n"
                     "tree: {type: action, name: say, args: {text: wiggle}}\n", encoding="utf-8")
    before = other.read_bytes()
    session = open_session("apartment", 0, memory, encoder)
    for text in ("dance", "yes", "say I am dancing", "done"):
        session.say(text)
    (reply, *_) = session.say("yes")
    assert reply.kind == "confirm" and "I kept it as 'dance_2'" in reply.text
    assert "holds skill 'wiggle'" in reply.text
    assert learned(session) == {"wiggle", "dance_2"}
    assert other.read_bytes() == before


def test_a_learned_skill_broken_by_hand_to_call_a_missing_step_names_its_file(
        tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    memory = tmp_path / "skills"
    session = open_session("apartment", 0, memory, encoder)
    for text in ("find my phone", "go to each room and look for it, then pick it up, done",
                 "yes"):
        session.say(text)
    path = memory / "find.yaml"
    path.write_text(path.read_text(encoding="utf-8").replace("look_for", "look_fr"),
                    encoding="utf-8")
    before = path.read_bytes()
    again = open_session("apartment", 0, memory, encoder)  # said at start, not when used
    (reply,) = again.startup
    assert reply.kind == "error" and "calls look_fr, which no primitive" in reply.text
    assert f"{path}:" in reply.text and "find" not in again.store
    assert path.read_bytes() == before


def test_it_in_a_step_is_the_thing_the_step_before_named(session: Session) -> None:
    for text in ("hide my phone", "go to the bedroom", "pick up the pillow",
                 "put it on the bed", "done", "yes"):
        session.say(text)
    hide = session.store.get("hide_phone")  # the steps never use the phone: no parameter
    assert hide is not None and hide.tree is not None and hide.params == ()
    places = [leaf.arg_map for leaf in hide.tree.leaves() if leaf.name == "place"]
    assert places == [{"object": "pillow", "target": "bed"}]


def test_it_in_a_step_is_the_thing_even_when_the_skill_is_about_a_place(
        session: Session) -> None:
    session.say("clear the kitchen table")
    session.say("pick up the plate")
    assert session.say("put it on the counter")[0].text.startswith("OK. What next?")
    assert "2. put it on the counter" in session.say("done")[0].text


def test_it_is_still_the_skills_thing_when_no_step_named_another(session: Session) -> None:
    for text in ("find my phone", "go to the bedroom", "open the wardrobe", "look for it",
                 "pick it up", "done", "yes"):
        session.say(text)
    find = session.store.get("find")
    assert find is not None and find.tree is not None
    assert [leaf.arg_map for leaf in find.tree.leaves() if leaf.name == "pick"] == [
        {"object": "{object}"}]


def test_two_sessions_teaching_the_same_skill_keep_both(tmp_path: Path,
                                                        encoder) -> None:  # type: ignore[no-untyped-def]
    memory = tmp_path / "skills"
    first = open_session("apartment", 0, memory, encoder)
    second = open_session("apartment", 0, memory, encoder)  # another window, same memory
    for text in ("find my phone", "go to each room and look for it, then pick it up, done",
                 "yes"):
        first.say(text)
    for text in ("find my keys", "go to the hallway, then look for it, done"):
        second.say(text)
    (reply, *_) = second.say("yes")
    assert "I kept it as 'find_2'" in reply.text
    again = open_session("apartment", 0, memory, encoder)
    assert {s.name for s in again.store.learned()} == {"find", "find_2"}
    assert again.store.get("find").version == 1  # type: ignore[union-attr]


def test_the_read_back_is_a_yes_no_question_answered_by_number_too(session: Session) -> None:
    session.say("tidy up")
    session.say("yes")
    session.say("say tidying")
    (readback,) = session.say("done")
    assert readback.options == ("yes", "no")
    assert [r.kind for r in session.say("1")] == ["confirm", "tree"]
    assert learned(session) == {"tidy_up"}
    session.say("make the place neat")
    session.say("yes")
    session.say("say tidying")
    session.say("done")
    (similar,) = session.say("yes")
    assert similar.text.startswith("That sounds like tidy up") and similar.options == ("yes", "no")
    assert session.say("2")[0].kind == "confirm"  # no: a skill of its own
    assert learned(session) == {"tidy_up", "make_place_neat"}


@pytest.mark.parametrize("step", ["search every room for it", "check each room for it",
                                  "look in all the rooms for it"])
def test_searching_every_room_for_it_is_the_each_room_search(session: Session,
                                                             step: str) -> None:
    session.say("find my phone")
    assert session.say(step)[0].text.startswith("OK. What next?")
    session.say("pick it up, done")
    session.say("yes")
    find = session.store.get("find")
    assert find is not None and find.tree is not None
    loop, *rest = find.tree.children
    assert loop.over == "rooms" and loop.var == "room"
    as_taught = loop.child.children[-1] if loop.child.type.value == "switch" else loop.child
    assert [(leaf.name, leaf.arg_map) for leaf in as_taught.leaves()] == [
        ("go_to", {"target": "{room}"}), ("look_for", {"object": "{object}"})]
    assert [(leaf.name, leaf.arg_map) for n in rest for leaf in n.leaves()][-1] == (
        "pick", {"object": "{object}"})


@pytest.mark.parametrize("text", ["switch on the stove, done", "go to the kitchen and skip"])
def test_a_word_for_the_dialogue_is_never_offered_as_a_skill_to_learn(session: Session,
                                                                      text: str) -> None:
    replies = session.say(text)
    assert not session.teacher.active
    assert session.pending is None or session.pending.kind != "offer_teach", replies
    assert not any("Shall I learn it?" in r.text for r in replies)


def test_no_to_learning_one_step_of_a_longer_request_does_the_rest(session: Session) -> None:
    session.say("say hello and then dance and then go to the kitchen")
    replies = session.say("no")
    assert [r.text for r in replies] == ["OK, I won't dance.",
                                         "I'll say 'hello' and go to the kitchen."]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "kitchen"


def test_no_to_learning_the_whole_request_leaves_nothing_to_do(session: Session) -> None:
    session.say("dance")
    assert [r.text for r in session.say("no")] == ["OK, I won't dance."]
    assert session.pending is None and session.running is None


def test_a_lesson_that_cannot_be_saved_is_kept_until_the_memory_can_be_written(
        tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    memory = tmp_path / "skills"
    session = open_session("apartment", 0, memory, encoder)
    for text in ("find my phone", "go to each room and look for it", "then pick it up",
                 "done"):
        session.say(text)
    if memory.is_dir():
        memory.rmdir()
    memory.write_text("not a folder", encoding="utf-8")  # the memory cannot be written
    (reply,) = session.say("yes")
    assert reply.text.startswith("I couldn't save that skill: ")
    assert reply.text.endswith("Fix that and say yes to try again, or 'never mind' to forget it.")
    assert session.teacher.active and learned(session) == set()
    memory.unlink()  # fixed
    assert [r.kind for r in session.say("yes")] == ["confirm", "tree"]
    assert learned(session) == {"find"} and (memory / "find.yaml").is_file()


def test_a_lesson_named_by_very_long_words_is_saved_under_a_shorter_name(
        tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    """Its name was its words joined (270 characters): saving failed with "File name too
    long" and the robot offered a retry that could never succeed."""
    memory = tmp_path / "skills"
    memory.mkdir()
    session = open_session("apartment", 0, memory, encoder)
    request = "wiggle" + "a" * 130 + " wobble" + "b" * 130
    for text in (request, "yes", "say I am dancing", "done"):
        session.say(text)
    (reply, *_) = session.say("yes")
    assert reply.kind == "confirm"
    (name,) = learned(session)
    assert name.startswith("wiggle") and len(name) <= 60
    assert [p.stem for p in memory.glob("*.yaml")] == [name]
    assert session.say(request)[0].kind == "tree"


@pytest.mark.parametrize("text", ["let me teach you how to make tea", "learn to make tea",
                                  "i want to teach you to make tea"])
def test_saying_you_will_teach_a_skill_starts_that_lesson(session: Session, text: str) -> None:
    """It learned "let you teach you how to make tea" (or did not understand the words)."""
    (reply,) = session.say(text)
    assert reply.text.startswith("I don't know how to make tea yet.")
    session.say("switch on the stove")
    session.say("done")
    session.say("yes")
    assert learned(session) == {"make_tea"}


def test_saying_you_will_teach_a_known_step_says_it_is_known(session: Session) -> None:
    (reply,) = session.say("let me teach you how to open the fridge")
    assert reply.text == "I already know how to open the fridge: just ask me."
    assert session.pending is None and learned(session) == set()


@pytest.mark.parametrize("step", ["tell me what you see", "describe what you see"])
def test_tell_me_what_you_see_in_a_lesson_is_a_step(session: Session, step: str) -> None:
    """"tell me what you see" in a lesson is a step of it ("OK. ..."), never answered as
    a question then and there."""
    session.say("patrol the kitchen")
    session.say("go to the kitchen")
    (reply,) = session.say(step)
    assert reply.kind == "question" and reply.text.startswith("OK.")
    session.say("done")
    session.say("yes")
    patrol = session.store.get("patrol")
    assert patrol is not None and patrol.tree is not None
    assert [leaf.name for leaf in unrepaired(patrol.tree).leaves()] == ["go_to", "report_seen"]


@pytest.mark.parametrize("said", ["let me teach you how to", "I want to teach you to"])
def test_a_lesson_intro_with_nothing_after_it_asks_what_to_learn(
        session: Session, said: str) -> None:
    """It began a lesson of "let you teach you how to"."""
    (reply,) = session.say(said)
    assert reply.kind == "info" and "like 'let me teach you how to make tea'" in reply.text
    assert session.pending is None and not session.teacher.active

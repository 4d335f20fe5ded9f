"""`diagbt say`: the JSON contract on stdout, a file of instructions, and --run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main


def _lines(capsys: pytest.CaptureFixture[str]) -> list[dict]:  # type: ignore[type-arg]
    out = capsys.readouterr().out
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def test_an_ambiguous_mug_is_asked_about(capsys: pytest.CaptureFixture[str],
                                         tmp_path: Path) -> None:
    code = main(["say", "bring me the mug", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 1
    assert doc["kind"] == "question" and doc["options"] == ["red_mug", "blue_mug"]
    assert doc["text"] == "Which mug do you mean: the red mug or the blue mug?"


def test_a_file_gives_one_json_object_a_line(capsys: pytest.CaptureFixture[str],
                                             tmp_path: Path) -> None:
    lines = tmp_path / "say.txt"
    lines.write_text("go to the kitchen\n\nfly to the moon\n\x00\x01\nturn on the telly\n",
                     encoding="utf-8")
    main(["say", "--file", str(lines), "--json", "--skills", str(tmp_path)])
    docs = _lines(capsys)
    assert [d["kind"] for d in docs] == ["tree", "unknown", "error", "tree"]
    assert docs[1] == {"kind": "unknown", "text": "I don't know how to fly to the moon yet.",
                       "clause": "fly to the moon"}
    # the session's checks: switching the tv on is done at the tv, so the robot goes there
    assert docs[3]["tree"] == {"type": "sequence", "children": [
        {"type": "action", "name": "go_to", "args": {"target": "tv"}},
        {"type": "action", "name": "switch_on", "args": {"target": "tv"}}]}
    assert "status" not in docs[3]


def test_without_run_the_tree_is_repaired_and_explained(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "go to the bedroom", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0 and doc["kind"] == "tree" and "status" not in doc
    assert doc["text"] == "I'll open the bedroom door and go to the bedroom."
    steps = [(c["name"], c["args"]["target"]) for c in doc["tree"]["children"]]
    assert steps == [("go_to", "bedroom_door"), ("open", "bedroom_door"), ("go_to", "bedroom")]
    why = {e["node"]: e for e in doc["explain"]}
    assert sorted(why) == ["0", "0.0", "0.1", "0.2"]
    assert why["0.1"]["by"].startswith("repair") and why["0.2"]["words"] == "go to the bedroom"
    assert isinstance(doc["parse_ms"], float) and "runner_up_margin" in doc


def test_find_is_not_look_for_but_a_skill_to_teach(capsys: pytest.CaptureFixture[str],
                                                   tmp_path: Path) -> None:
    code = main(["say", "find my phone", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 1
    assert doc == {"kind": "unknown", "text": "I don't know how to find your phone yet.",
                   "clause": "find my phone"}


def test_each_line_of_a_file_starts_from_the_same_world(capsys: pytest.CaptureFixture[str],
                                                        tmp_path: Path) -> None:
    lines = tmp_path / "say.txt"
    lines.write_text("go to the kitchen and get a bowl\npick up the bowl\n"
                     "go to the kitchen and get a bowl\n", encoding="utf-8")
    code = main(["say", "--file", str(lines), "--json", "--run", "--skills", str(tmp_path)])
    first, second, third = _lines(capsys)
    assert code == 0
    del first["parse_ms"], third["parse_ms"]
    assert first == third  # no state carried over: same world, same answer
    assert first["world"]["holding"] == "bowl" and second["world"]["holding"] == "bowl"
    # the robot was not left in the kitchen by the first line: it drives to the bowl again
    assert second["tree"]["children"][0] == {"type": "action", "name": "go_to",
                                             "args": {"target": "bowl"}}


def test_run_gets_the_bowl(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "go to the kitchen and get a bowl", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0
    assert doc["status"] == "SUCCESS" and doc["world"]["holding"] == "bowl"
    assert doc["text"] == "I'll go to the kitchen and pick up the bowl."


def test_a_check_that_fails_under_an_inverter_is_no_failure_of_the_run(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "if the tv is off turn it on", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0 and doc["status"] == "SUCCESS" and doc["failed"] is None
    assert doc["world"]["devices"]["tv"] == "on"


def test_a_missing_file_is_one_line_and_status_2(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["say", "--file", "/nonexistent/x.txt"])
    err = capsys.readouterr().err
    assert code == 2 and "/nonexistent/x.txt" in err and "Traceback" not in err


def test_bad_lines_each_get_an_error_or_unknown(capsys: pytest.CaptureFixture[str],
                                                tmp_path: Path) -> None:
    bad = ["x" * 50_000, "🤖🔥", "打开门", "- {a: [b]}", "<b>hi</b>", "42", "\u200b\u202e"]
    lines = tmp_path / "bad.txt"
    lines.write_text("\n".join(bad) + "\n", encoding="utf-8")
    code = main(["say", "--file", str(lines), "--json", "--run", "--skills", str(tmp_path)])
    docs = _lines(capsys)
    assert code == 1 and len(docs) == len(bad)
    assert {d["kind"] for d in docs} <= {"error", "unknown"}
    assert all(d["text"] and "Traceback" not in d["text"] for d in docs)
    assert "2000" in docs[0]["text"]  # the cap is said


def test_a_precondition_question_stops_it_from_running(capsys: pytest.CaptureFixture[str],
                                                       tmp_path: Path) -> None:
    code = main(["say", "pick up the bowl and pick up the cup", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 1 and "status" not in doc
    assert doc == {"kind": "question", "text": "I can hold one thing at a time, and I'll be "
                   "holding the bowl by then. Shall I put it down first?",
                   "options": ["yes", "no"], "about": "the cup"}


def test_run_takes_the_book_to_the_bedroom_and_puts_it_down(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "take the book to the bedroom", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0 and doc["status"] == "SUCCESS"
    assert doc["text"] == ("I'll pick up the book, open the bedroom door and put the book "
                           "in the bedroom.")
    assert doc["world"]["objects"]["book"] == "bedroom" and doc["world"]["holding"] is None


def test_run_waits_until_the_tv_is_on_and_gives_up_in_bounded_time(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    lines = tmp_path / "say.txt"
    lines.write_text("switch on the tv and wait until it is on\nwait until the tv is on\n",
                     encoding="utf-8")
    main(["say", "--file", str(lines), "--json", "--run", "--skills", str(tmp_path)])
    switched, waited = _lines(capsys)
    assert switched["text"] == "I'll switch on the tv and wait until the tv is on."
    assert switched["status"] == "SUCCESS" and switched["world"]["devices"]["tv"] == "on"
    # nobody switches the tv on: 10 checks 3 seconds apart, then it says why it stopped
    assert waited["text"] == "I'll wait until the tv is on."
    assert waited["status"] == "FAILURE" and waited["failed"]["feedback"] == "the tv is off"
    assert 30 <= waited["sim_seconds"] < 40


def test_run_goes_to_the_kitchen_and_comes_back_to_the_user(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "go to the kitchen and come back", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0 and doc["status"] == "SUCCESS"
    assert doc["text"] == "I'll go to the kitchen and go to you."
    assert doc["world"]["robot_room"] == "living_room"  # the user is on the couch


def _say_and_run(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                 text: str) -> dict:  # type: ignore[type-arg]
    code = main(["say", text, "--run", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0 and doc["status"] == "SUCCESS" and doc["failed"] is None, doc
    return doc


def test_two_conditional_steps_are_each_skipped_or_done(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    # the kitchen door is open at the start (its step is skipped), the bathroom door closed
    doc = _say_and_run(capsys, tmp_path, "if the kitchen door is closed open it "
                       "and if the bathroom door is closed open it")
    assert doc["text"] == ("I'll open the kitchen door if the kitchen door is not open, "
                           "and open the bathroom door if the bathroom door is not open.")
    assert doc["world"]["doors"]["bathroom_door"] == "open"


def test_a_conditional_step_that_does_not_apply_lets_the_plan_go_on(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say_and_run(capsys, tmp_path, "if the tv is on turn it off, then go to the kitchen")
    assert doc["text"] == "I'll switch off the tv if the tv is on, and go to the kitchen."
    assert doc["world"]["robot_room"] == "kitchen" and doc["world"]["devices"]["tv"] == "off"


def test_a_conditional_step_after_another_step_is_done_when_it_applies(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say_and_run(capsys, tmp_path,
                       "open the fridge and if the apple is in the fridge pick it up")
    assert doc["text"] == ("I'll open the fridge and pick up the apple "
                           "if the apple is in the fridge.")
    assert doc["world"]["holding"] == "apple"


def test_a_condition_said_as_its_own_sentence_keeps_its_meaning(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say_and_run(capsys, tmp_path, "if the bathroom door is closed. open it")
    assert doc["text"] == "I'll open the bathroom door if the bathroom door is not open."
    assert doc["world"]["doors"]["bathroom_door"] == "open"


def test_a_lone_conditional_whose_check_fails_still_says_so(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "if the kitchen door is closed open it", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 1 and doc["status"] == "FAILURE"
    assert doc["text"] == "I'll open the kitchen door if the kitchen door is not open."
    assert doc["tree"]["type"] == "sequence" and doc["tree"]["children"][0]["type"] == "inverter"


def test_run_says_what_the_robot_answered_when_it_ended(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """A question's run "fails" when the answer is no: the robot's words say which."""
    main(["say", "is the tv on?", "--run", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert doc["status"] == "FAILURE" and doc["said"] == "No, the tv is off."
    main(["say", "go to the kitchen", "--run", "--skills", str(tmp_path)])
    assert capsys.readouterr().out.splitlines()[-1] == "robot: Done."


def test_run_reports_what_the_robot_said_aloud(capsys: pytest.CaptureFixture[str],
                                               tmp_path: Path) -> None:
    code = main(["say", "go to the kitchen and tell me what you see", "--run", "--json",
                 "--skills", str(tmp_path)])  # what it sees, not the words
    (doc,) = _lines(capsys)
    assert code == 0 and doc["text"] == "I'll go to the kitchen and tell you what I see."
    (seen,) = doc["spoken"]
    assert seen.startswith("I can see ") and "the bowl" in seen
    code = main(["say", "say hello", "--run", "--skills", str(tmp_path)])
    assert code == 0 and 'robot (aloud): "hello"\n' in capsys.readouterr().out


@pytest.mark.parametrize(("said", "reply"), [
    ("leave the cup", "I'm not holding the cup."),  # not "that needs a room"
    ("tell me what is on the kitchen table",  # the things, not the words
     "The blue mug, the spoon and the plate are on the kitchen table."),
    ("tell me what you see", "I can't see anything I know from here."),
])
def test_everyday_replies(capsys: pytest.CaptureFixture[str], tmp_path: Path, said: str,
                          reply: str) -> None:
    main(["say", said, "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert doc["text"] == reply

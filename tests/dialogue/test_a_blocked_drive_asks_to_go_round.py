"""A step that a habit not on would have guarded fails, and the habit's check holds now
(the hallway box blocks the first drive to the bedroom): the robot asks "A box is in my
way. Shall I go round it? (and from now on?)" and goes on with the answer."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.bt.btcpp import tree_to_btcpp
from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.spec import get_node, iter_nodes
from diagbt_tui.cli import main
from diagbt_tui.dialogue.questions import HabitOffer, QuestionKind
from diagbt_tui.dialogue.session import Session
from diagbt_tui.dialogue.transcript import save_transcript
from diagbt_tui.language.merger import Merger
from diagbt_tui.world.world import World

ASKED = "A box is in my way. Shall I go round it? (and from now on?)"


def _blocked(session: Session) -> HabitOffer:
    """Drive to the bedroom until the box stops the robot and it asks; the question."""
    session.say("go to the bedroom")
    assert session.run_until_idle() and session.status == "FAILURE"
    (asked,) = session.pop_events()
    assert (asked.kind, asked.text) == ("question", ASKED)
    assert asked.options == ("yes", "yes, from now on", "no")
    question = session.pending
    assert isinstance(question, HabitOffer) and question.kind is QuestionKind.HABIT_OFFER
    return question


def test_yes_guards_the_blocked_drive_in_the_plan_and_goes_on_from_it(
        session: Session) -> None:
    step = _blocked(session).step
    (reply,) = session.say("yes")
    assert (reply.kind, reply.text) == ("confirm", "OK, I'll go round it.")
    assert session.pending is None and session.habits == []
    tree = session.tree
    assert tree is not None and reply.tree == tree
    habit = session.merger.habits["avoid_obstacles"]
    assert habit.is_guard(get_node(tree, step))  # the guard is a node of the plan
    guards = [i for i, node in iter_nodes(tree) if habit.is_guard(node)]
    assert guards == [step]  # that drive only: the habit stays off
    assert set(session.last_edit_ids) >= {step, f"{step}.1.1"}
    assert any(w.node_id == step and w.words == "yes" and w.by == "edit: habit"
               for w in session.explain)
    exported = tree_to_btcpp(tree)
    assert "obstacle_ahead" in exported and "avoid_obstacle" in exported
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "bedroom"
    assert [r.text for r in session.pop_events()] == ["Done."]


def test_from_now_on_switches_the_habit_on_and_the_plan_goes_on_guarded(
        session: Session) -> None:
    _blocked(session)
    (reply,) = session.say("always")
    assert reply.text == "OK, I'll avoid obstacles from now on, starting with this trip."
    assert session.habits == ["avoid_obstacles"] and session.pending is None
    habit = session.merger.habits["avoid_obstacles"]
    assert session.tree is not None
    guarded = [n.children[0] for _, n in iter_nodes(session.tree) if habit.is_guard(n)]
    assert [dict(n.args)["target"] for n in guarded] == ["bedroom_door", "bedroom"]
    assert session.run_until_idle() and session.status == "SUCCESS"


@pytest.mark.parametrize("answer", ["no", "3"])
def test_no_leaves_the_plan_failed_and_is_no_error(session: Session, answer: str) -> None:
    _blocked(session)
    (reply,) = session.say(answer)
    assert (reply.kind, reply.text) == ("info", "OK, I'll stop here.")
    assert session.pending is None and session.habits == []
    assert session.run_until_idle() and session.status == "FAILURE"
    assert session.facts()["robot_room"] == "hallway"


def test_another_instruction_moves_past_the_question(session: Session) -> None:
    _blocked(session)
    (reply,) = session.say("say hello")
    assert reply.kind == "tree" and session.pending is None


def test_a_recorded_go_round_replays_strictly_to_the_same_plan(
        session: Session, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _blocked(session)
    session.say("go round it")
    assert session.run_until_idle() and session.status == "SUCCESS"
    path = tmp_path / "recorded.yaml"
    save_transcript(session.transcript_document(), path)
    code = main(["replay", str(path), "--strict", "--json", "--skills", str(tmp_path / "other")])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "OK, I'll go round it." in out


def test_a_habit_with_no_offer_is_hinted_not_asked(tmp_path: Path, encoder: Any) -> None:
    rules = yaml.safe_load((paths.shipped_skills_dir() / "merge_rules.yaml").read_text())
    for habit in rules["habits"].values():
        habit.pop("offer", None)
        habit.pop("offer_words", None)
    session = Session.create(World.load("apartment", 0), tmp_path / "skills", encoder,
                             merger=Merger.from_dict(rules))
    session.say("go to the bedroom")
    assert session.run_until_idle() and session.status == "FAILURE"
    (event,) = session.pop_events()
    assert (event.kind, event.text) == ("error", "I couldn't finish: blocked by box. "
                                                 "You can say 'avoid obstacles', then 'try again'.")
    assert session.pending is None


def test_the_plan_as_answered_is_what_the_tree_pane_reads(session: Session) -> None:
    _blocked(session)
    session.say("yes")
    snapshot = session.snapshot()
    assert snapshot is not None and session.tree is not None
    assert to_dict(snapshot.nodes[0].node) == to_dict(session.tree)


def test_a_question_already_waiting_is_kept_and_the_failure_said(session: Session) -> None:
    """"Which mug?" asked while the robot drives into the box: that question stays, the
    failure is said with the hint."""
    session.say("go to the bedroom")
    session.step(1.0)
    (which,) = session.say("pick up the mug")
    assert which.kind == "question"
    waiting = session.pending
    session.step(30.0)  # the app's clock runs on while the user reads the question
    assert session.status == "FAILURE"
    (event,) = session.pop_events()
    assert event.kind == "error" and "You can say 'avoid obstacles'" in event.text
    assert session.pending is waiting

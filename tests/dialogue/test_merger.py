"""The merger: follow-ups classified by the rules in skills/merge_rules.yaml, and each edit
computed as ops over the spec whose inverse restores the tree exactly."""

from __future__ import annotations

import pytest

from diagbt_tui.bt.spec import action, condition, fallback, sequence
from diagbt_tui.language.merger import Merger, apply_ops


@pytest.fixture(scope="module")
def merger() -> Merger:
    return Merger.load()


@pytest.mark.parametrize(
    ("text", "kind", "rest"),
    [
        ("stop", "cancel", ""),
        ("Stop!", "cancel", ""),
        ("undo", "undo", ""),
        ("stop avoiding obstacles", "habit_off", ""),
        ("avoid obstacles if you encounter them", "habit", ""),
        ("if you can't find it, tell me", "contrast", "tell me"),
        ("if it's not there, go to the kitchen", "contrast", "go to the kitchen"),
        ("say hello while you drive", "parallel", "say hello"),
        ("no, the blue one", "correct", "the blue one"),
        ("I meant the bedroom", "correct", "the bedroom"),
        ("first open the door", "insert", "open the door"),
        ("open that door first", "insert", "open that door"),
        ("close the door first please", "insert", "close the door"),
        ("try again", "again", ""),
        ("can you try again?", "again", ""),
        ("could you please do it again", "again", ""),
        ("redo it", "again", ""),
        ("try it once more", "again", ""),
        ("retry that", "again", ""),
        ("then bring it to me", "append", "bring it to me"),
        ("also switch on the tv", "append", "switch on the tv"),
    ],
)
def test_a_follow_up_is_classified_by_the_rules(merger: Merger, text: str, kind: str,
                                                rest: str) -> None:
    match = merger.classify(text)
    assert match is not None and (match.kind, match.rest) == (kind, rest)


@pytest.mark.parametrize("text", ["go to the kitchen", "pick up the bowl", "no", "stop the tv"])
def test_a_plain_instruction_is_no_edit(merger: Merger, text: str) -> None:
    assert merger.classify(text) is None


def test_a_habit_inside_an_instruction_is_taken_out(merger: Merger) -> None:
    rest, habits = merger.split_habits(
        "go to the bedroom and avoid obstacles if you encounter them")
    assert (rest, habits) == ("go to the bedroom", ["avoid_obstacles"])


def test_the_habit_guards_every_go_to_not_yet_done_and_unguards_exactly(merger: Merger) -> None:
    habit = merger.habits["avoid_obstacles"]
    tree = sequence(action("go_to", target="kitchen"), action("pick", object="bowl"),
                    action("go_to", target="user"))
    edit = merger.guard(tree, habit, done=["0.0"])
    assert edit.tree.children[0] == tree.children[0]  # finished: left alone
    assert edit.tree.children[2] == fallback(
        action("go_to", target="user"),
        sequence(condition("obstacle_ahead"), action("avoid_obstacle"),
                 action("go_to", target="user")))
    assert merger.guard(edit.tree, habit).tree.children[2] == edit.tree.children[2]  # once
    assert apply_ops(edit.tree, edit.inverse) == tree
    assert merger.unguard(edit.tree, habit).tree == tree


def test_appending_inserts_the_steps_and_the_inverse_removes_them(merger: Merger) -> None:
    tree = sequence(action("go_to", target="kitchen"))
    new = sequence(action("go_to", target="tv"), action("switch_on", target="tv"))
    edit = merger.append(tree, new)
    assert [c.name for c in edit.tree.children] == ["go_to", "go_to", "switch_on"]
    assert edit.changed == ("0.1", "0.2")
    assert apply_ops(edit.tree, edit.inverse) == tree


def test_contrast_and_parallel_wrap_the_current_step(merger: Merger) -> None:
    tree = sequence(action("go_to", target="kitchen"), action("look_for", object="remote"))
    say = action("say", text="hello")
    contrast = merger.contrast(tree, "0.1", say)
    assert contrast.tree.children[1] == fallback(tree.children[1], say)
    parallel = merger.parallel(tree, "0.0", say)
    assert parallel.tree.children[0].children == (tree.children[0], say)
    assert apply_ops(parallel.tree, parallel.inverse) == tree


def test_a_correction_replaces_the_argument_in_every_step_still_to_run(merger: Merger) -> None:
    tree = sequence(action("go_to", target="red_mug"), action("pick", object="red_mug"),
                    action("give", object="red_mug"))
    edit = merger.correct(tree, "red_mug", "blue_mug", done=["0.0"])
    assert [c.arg_map for c in edit.tree.children] == [
        {"target": "red_mug"}, {"object": "blue_mug"}, {"object": "blue_mug"}]
    assert apply_ops(edit.tree, edit.inverse) == tree

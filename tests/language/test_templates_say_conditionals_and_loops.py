"""The back-translation and the plan pane say a conditional's meaning, else included."""

from __future__ import annotations

from diagbt_tui.bt import spec
from diagbt_tui.language.templates import load_templates
from diagbt_tui.tui.tree_pane import node_title

FRIDGE_OPEN = spec.condition("is_open", target="fridge")
CLOSE = spec.action("close", target="fridge")


def test_a_conditional_with_nothing_else_to_do_says_otherwise_nothing() -> None:
    assert node_title(spec.when(FRIDGE_OPEN, CLOSE)) == (
        "if the fridge is open: close the fridge; otherwise nothing")
    assert load_templates().back_translate(spec.when(FRIDGE_OPEN, CLOSE)) == (
        "if the fridge is open, close the fridge")


def test_a_conditional_with_an_else_and_a_guard_say_theirs() -> None:
    other = spec.if_then_else(FRIDGE_OPEN, CLOSE, spec.action("open", target="fridge"))
    assert node_title(other) == "if the fridge is open: close the fridge; otherwise open the fridge"
    assert node_title(spec.if_then_else(FRIDGE_OPEN, CLOSE)).endswith("; otherwise fail")


def test_a_search_loop_is_said_with_its_set() -> None:
    look = spec.sequence(spec.action("go_to", target="{room}"),
                         spec.action("look_for", object="phone"))
    loop = spec.for_each(look, "rooms", var="room", stop_on=spec.StopOn.SUCCESS)
    assert load_templates().back_translate(loop) == (
        "go to it and look for the phone, trying each of the rooms until one succeeds")


def test_a_while_loop_is_said_as_a_loop_and_a_wait_while_as_a_wait() -> None:
    hello = spec.sequence(spec.action("say", text="hello"), spec.action("wait", seconds=2))
    loop = spec.while_do_else(FRIDGE_OPEN, spec.keep_running_until_failure(hello),
                              spec.always_success())
    assert load_templates().back_translate(loop) == (
        'while the fridge is open, say "hello" and wait 2 seconds again and again')
    tv_off = spec.inverter(spec.condition("is_on", target="tv"))
    waiting = spec.while_do_else(tv_off, spec.keep_running_until_failure(
        spec.action("wait", seconds=2)), spec.always_success())
    assert load_templates().back_translate(waiting) == "wait while the tv is off"
    assert node_title(waiting) == "wait while the tv is off"  # the plan pane's row

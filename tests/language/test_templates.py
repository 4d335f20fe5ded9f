"""Back-translation: every node type said in plain English from skills/templates.yaml."""

from __future__ import annotations

import pytest

from diagbt_tui.bt.spec import (
    action,
    condition,
    fallback,
    force_success,
    inverter,
    parallel,
    repeat,
    retry,
    sequence,
    subtree,
    timeout,
)
from diagbt_tui.language.templates import back_translate, duration

NAMES = {"kitchen": "the kitchen", "bowl": "the bowl", "tv": "the tv", "user": "you"}
GO = action("go_to", target="kitchen")
PICK = action("pick", object="bowl")
ON = condition("is_on", target="tv")

CASES = [
    (sequence(GO, PICK), "go to the kitchen and pick up the bowl"),
    (sequence(GO, PICK, action("give", object="bowl")),
     "go to the kitchen, pick up the bowl, and then give the bowl to you"),
    (sequence(ON, action("switch_off", target="tv")), "if the tv is on, switch off the tv"),
    (sequence(inverter(ON), action("switch_on", target="tv")),
     "if the tv is off, switch on the tv"),
    (fallback(GO, action("say", text="help")), "go to the kitchen, otherwise say \"help\""),
    (fallback(ON, action("switch_on", target="tv")), "switch on the tv unless the tv is on"),
    (fallback(inverter(ON), action("switch_off", target="tv")),
     "switch off the tv if the tv is on"),
    (parallel(GO, action("say", text="hi")), "go to the kitchen and at the same time say \"hi\""),
    (repeat(PICK, 3), "pick up the bowl 3 times"),
    (retry(PICK, 2), "try to pick up the bowl up to 2 times"),
    (retry(sequence(action("look_for", object="bowl"), condition("is_visible", object="bowl")),
           10), "keep trying to look for the bowl until I can see the bowl"),
    (timeout(GO, 30), "go to the kitchen within 30 seconds"),
    (force_success(PICK), "try to pick up the bowl"),
    (subtree("find", object="bowl"), "find the bowl"),
    (action("prepare_food"), "prepare food"),
]


@pytest.mark.parametrize("tree,said", CASES, ids=[c[1][:40] for c in CASES])
def test_every_shape_is_said_plainly(tree, said) -> None:  # type: ignore[no-untyped-def]
    assert back_translate(tree, NAMES) == said


@pytest.mark.parametrize(("seconds", "said"), [
    (1, "1 second"), (20, "20 seconds"), (60, "1 minute"), (90, "90 seconds"),
    (120, "2 minutes"), (3600, "1 hour"), (1.5, "1.5 seconds"), ("7", "7 seconds"),
])
def test_a_length_of_time_is_said_in_the_largest_whole_unit(seconds: object, said: str) -> None:
    assert duration(seconds) == said

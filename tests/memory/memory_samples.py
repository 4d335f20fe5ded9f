"""Sample learned skills for the memory tests."""

from __future__ import annotations

from diagbt_tui.bt.spec import action, condition, fallback, sequence, subtree
from diagbt_tui.memory.skill import Param, Skill


def find_skill(name: str = "find") -> Skill:
    """find(object): look where you are, else go to the kitchen and look there."""
    tree = fallback(
        condition("is_visible", object="{object}"),
        sequence(action("go_to", target="kitchen"), action("look_for", object="{object}")),
    )
    return Skill(
        name=name, kind="skill", params=(Param("object", "object"),),
        description="find something", synonyms=("find", "locate"), tree=tree,
    )


def fetch_skill() -> Skill:
    """fetch(object): find it, then pick it up (uses the learned skill find)."""
    tree = sequence(subtree("find", object="{object}"), action("pick", object="{object}"))
    return Skill(name="fetch", kind="skill", params=(Param("object", "object"),), tree=tree,
                 synonyms=("fetch", "bring me"))

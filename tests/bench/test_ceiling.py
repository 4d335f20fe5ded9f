"""The data-only ceilings, on a hand-made scenario where every figure is worked out."""

from __future__ import annotations

from diagbt_tui.bench.ceiling import scenario_ceiling
from diagbt_tui.bench.mdibt_data import Pair
from diagbt_tui.bt.spec import action, fallback, sequence


def _pair(i: int, level: int, text: str, tree) -> Pair:
    return Pair("test", i, level, text, tree, "")


PAIRS = [
    # level 1: spells both names, truth keeps them -> parsed only after teaching new_node
    _pair(0, 1, "Create a sequence node with child nodes grab_it and new_node.",
          sequence(action("grab_it"), action("new_node"))),
    # level 1: the truth renames new_node to newer_node, which nobody spelled
    _pair(1, 1, "Create a sequence node with child nodes grab_it and new_node.",
          sequence(action("grab_it"), action("newer_node"))),
    # level 2: the same words twice, two different trees
    _pair(2, 2, "Grab it and go.", sequence(action("grab_it"), action("go"))),
    _pair(3, 2, "Grab it and go.", fallback(action("grab_it"), action("go"))),
    # level 2: the same words a third time, agreeing with the first
    _pair(4, 2, "Grab it, and go!", sequence(action("grab_it"), action("go"))),
]


def test_each_measure_by_hand():
    c = scenario_ceiling(PAIRS, ["grab_it", "go"])
    one, two = c["1"], c["2"]
    # pair 0: new_node is not yet a capability, but the instruction spells it
    # pair 1: newer_node is neither known nor spelled
    assert one["n"] == 2 and one["truth_parsed"] == 0.0 and one["reachable"] == 0.5
    assert one["renamed"] == 1
    assert one["repeat_pairs"] == 1 and one["repeat_agreement"] == 0.0
    # level 2: three instructions with the same words: 3 pairs, 1 of them agrees
    assert two["n"] == 3 and two["truth_parsed"] == 1.0 and two["reachable"] == 1.0
    assert two["repeat_pairs"] == 3 and abs(two["repeat_agreement"] - 1 / 3) < 1e-4
    assert c["3"]["n"] == 0 and c["3"]["repeat_agreement"] is None
    assert c["all"]["n"] == 5 and c["all"]["repeat_pairs"] == 4


def test_the_targets_table_says_met_or_not_and_what_the_labels_allow():
    from diagbt_tui.bench.report import targets_table

    level = {"n": 10, "parsed": 1.0, "plausible": 0.9, "exact": 0.5, "tree_similarity": 0.7}
    res = {"wall_seconds": 90.0, "overall": {**level, "exact": 0.85},
           "scenarios": {"cooking": {"overall": {**level, "parsed": 0.995, "plausible": 0.96},
                                     "levels": {"1": {**level, "exact": 0.99}, "2": level,
                                                "3": level},
                                     "rules_end": 40}}}
    ceilings = {"cooking": scenario_ceiling(PAIRS, ["grab_it", "go"])}
    rows = "\n".join(targets_table("sep", res, ceilings))
    assert "| parsed >= 99 % (cooking) | 99.5 | yes | the truth itself would score 60.0 % |" in rows
    assert "| plausible >= 95 % (cooking) | 96.0 | yes |  |" in rows
    assert "| exact >= 80 % overall | 85.0 | yes |" in rows
    assert "| exact >= 98 % on level 1 | 99.0 | yes | truth reachable (every node known or " \
           "spelled): 50.0 %; identical instructions, same tree: 0.0 % of 1 pairs |" in rows
    assert "| exact >= 60 % on level 2 | 50.0 | no |" in rows
    inc = "\n".join(targets_table("inc", res, ceilings))
    assert "| fewer than 512 rules at the end | 40 | yes |" in inc and "exact" not in inc

"""The data-only ceilings, on a hand-made scenario where every figure is worked out."""

from __future__ import annotations

import pytest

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
           "spelled): 50.0 %; identical instructions, same tree: 0.0 % of 1 pairs; with " \
           "parsed >= 99 % in every scenario, at most 0.0 % (a bound, not an estimate) |" in rows
    assert "| exact >= 60 % on level 2 | 50.0 | no |" in rows
    inc = "\n".join(targets_table("inc", res, ceilings))
    assert "| fewer than 512 rules at the end | 40 | yes |" in inc and "exact" not in inc


def test_keeping_parsed_high_bounds_exact_where_truths_use_untaught_names():
    from diagbt_tui.bench.ceiling import exact_if_parsed
    from diagbt_tui.bench.report import exact_if_parsed_everywhere

    c = scenario_ceiling(PAIRS, ["grab_it", "go"])
    # level 1: pair 0's truth is reachable (it spells new_node) but not parsed; pair 1's
    # is neither; the three level-2 truths are parsed
    assert (c["1"]["truth_parsed_n"], c["1"]["unparsed_reachable"]) == (0, 1)
    assert (c["all"]["truth_parsed_n"], c["all"]["unparsed_reachable"]) == (3, 1)
    # parsed >= 99 % of 5 leaves no answer unparsed: pair 0 cannot be right as well
    assert exact_if_parsed(c, 5, "1", 0.99) == 0 and exact_if_parsed(c, 5, "all", 0.99) == 3
    # parsed >= 80 % of 5 leaves one unparsed answer, which may be pair 0's truth
    assert exact_if_parsed(c, 5, "1", 0.8) == 1 and exact_if_parsed(c, 5, "all", 0.8) == 4
    res = {"scenarios": {"cooking": {"overall": {"n": 5}, "levels": {"1": {"n": 2}}}}}
    assert exact_if_parsed_everywhere(res, {"cooking": c}, "1", 0.8) == 0.5
    assert exact_if_parsed_everywhere(res, {"cooking": c}, "all", 0.8) == 0.8
    assert exact_if_parsed_everywhere(res, {}, "1") is None


def test_the_report_says_when_two_targets_exclude_each_other():
    from diagbt_tui.bench.report import conflicting_targets

    c = {"cooking": scenario_ceiling(PAIRS, ["grab_it", "go"])}
    res = {"scenarios": {"cooking": {"overall": {"n": 5}, "levels": {"1": {"n": 2}}}}}
    said = "\n".join(conflicting_targets("sep", res, c))
    assert "cannot both be met" in said and "at most 0.0 % of level 1" in said
    assert conflicting_targets("inc", res, c) == []
    # every level-1 truth parsed: nothing to say
    fine = {"cooking": scenario_ceiling(PAIRS[2:], ["grab_it", "go"])}
    fine["cooking"]["1"].update(truth_parsed_n=2, unparsed_reachable=0)
    assert conflicting_targets("sep", res, fine) == []


@pytest.mark.slow
def test_near_identical_instructions_bound_what_any_answer_can_score():
    from diagbt_tui.language.encoder import shared_encoder

    others = [_pair(5, 2, "Wash every dish in the sink.", sequence(action("wash"))),
              _pair(7, 2, "Grab it and go", sequence(action("grab_it"), action("go"))),
              _pair(6, 3, "Perform the task: cook dinner.", sequence(action("go")))]
    c = scenario_ceiling(PAIRS + others, ["grab_it", "go", "wash"], shared_encoder())
    two = c["2"]
    # "Grab it and go." twice and "Grab it and go" are near-identical (cosine 1 and 0.97):
    # 3 pairs, 1 agrees; "Grab it, and go!" (0.92) and the dishes are not near any of them
    assert two["near_pairs"] == 3 and abs(two["near_agreement"] - 1 / 3) < 1e-4
    # the estimated best share of any one answer: sqrt(1/3)
    assert abs(two["near_bound"] - (1 / 3) ** 0.5) < 1e-4
    assert c["3"]["near_pairs"] == 0 and c["3"]["near_bound"] is None
    assert "near_pairs" not in c["1"]


def test_the_estimated_best_takes_the_lower_bound_per_scenario_and_pools_by_size():
    from diagbt_tui.bench.report import estimated_best

    def lv(n, reachable, bound=None, encoded=True):
        return {"n": n, "reachable": reachable,
                **({"near_pairs": 1, "near_bound": bound} if encoded else {})}

    ceilings = {
        "a": {"1": lv(10, 1.0, encoded=False), "2": lv(10, 0.5, 0.8), "3": lv(10, 1.0)},
        "b": {"1": lv(30, 0.9, encoded=False), "2": lv(30, 1.0, 0.4), "3": lv(10, 0.2, 0.3)},
    }
    # level 2: a is bounded by reachable (0.5), b by its near bound (0.4)
    assert abs(estimated_best(ceilings, "2") - (10 * 0.5 + 30 * 0.4) / 40) < 1e-9
    # level 3: a has no near pairs, so reachable stands; b takes its reachable 0.2
    assert abs(estimated_best(ceilings, "3") - (10 * 1.0 + 10 * 0.2) / 20) < 1e-9
    # all: level 1 counts as reachable
    assert abs(estimated_best(ceilings, "all") - (10 + 27 + 5 + 12 + 10 + 2) / 100) < 1e-9
    assert estimated_best(ceilings, "1") is None
    bare = {"a": {k: lv(5, 1.0, encoded=False) for k in ("1", "2", "3")}}
    assert estimated_best(bare, "2") is None


def test_the_same_wording_with_names_as_slots_is_compared_by_shape():
    other = _pair(8, 1, "Create a sequence node with child nodes grab_it and other_node.",
                  sequence(action("grab_it"), action("other_node")))
    c = scenario_ceiling(PAIRS + [other], ["grab_it", "go"], kinds={"grab_it": "action"})
    one = c["1"]
    # the three share a wording once names are slots; pairs 0 and 8 give it the same shape
    # over the slots, pair 1 (newer_node: no name the text spells) another
    assert one["shape_pairs"] == 3 and abs(one["shape_agreement"] - 1 / 3) < 1e-4
    assert "shape_pairs" not in scenario_ceiling(PAIRS, ["grab_it", "go"])["1"]

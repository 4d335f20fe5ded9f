"""MDI-BT: loader normalisation, metrics by hand, import-diagbt round trip, protocols."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import pytest

from diagbt_tui.bench import metrics, report
from diagbt_tui.bench.diagbt_import import read_diagbt_folder, write_pack
from diagbt_tui.bench.mdibt_data import (
    Capabilities,
    data_dir,
    load_scenario,
    tree_from_elements,
)
from diagbt_tui.bench.protocols import run_protocol
from diagbt_tui.bt.spec import NodeType, action, condition, fallback, parallel, sequence
from diagbt_tui.cli import main
from diagbt_tui.language.encoder import shared_encoder
from diagbt_tui.learning.rules import RuleMemory
from diagbt_tui.memory.store import SkillStore

CAPS = Capabilities(actions=frozenset({"prepare_food", "assembly"}),
                    conditions=frozenset({"envs_safety"}))


@pytest.fixture(scope="session")
def encoder():
    return shared_encoder()


def _tree(xml: str, counts: Counter[str] | None = None):
    return tree_from_elements(list(ET.fromstring(f"<bt>{xml}</bt>")), CAPS, counts)


# --- loader -------------------------------------------------------------------------


def test_the_folder_not_the_type_attribute_says_action_or_condition():
    counts: Counter[str] = Counter()
    tree = _tree("<selector name='s' type='controller'>"
                 "<envs_safety name='safety' type='action'/><prepare_food type='action'/>"
                 "</selector>", counts)
    assert tree == fallback(condition("envs_safety"), action("prepare_food"))
    assert counts == Counter(wrong_type=1, name_differs=2, selector_as_fallback=1)


def test_odd_trees_are_normalised_and_counted():
    counts: Counter[str] = Counter()
    tree = _tree("<sequence type='controller'><assembly type='controller'>"
                 "<assembly_parts type='action'/></assembly><parallel type='controller'/>"
                 "</sequence><preparation type='controller'><boil type='condition'/>"
                 "</preparation>", counts)
    assert tree == sequence(sequence(action("assembly")), sequence(condition("boil")))
    assert counts["leaf_with_children"] == 1
    assert counts["empty_controller"] == 1
    assert counts["group_as_sequence"] == 1
    assert counts["multiple_roots"] == 1
    assert counts["unknown_leaf"] == 1  # boil; assembly_parts was dropped unread


def test_the_packaged_data_has_the_papers_counts():
    cooking = load_scenario("cooking")
    assert len(cooking.pairs) == 1075
    assert cooking.levels() == Counter({1: 710, 2: 275, 3: 90})
    assert "step_complete_detection" in cooking.capabilities.conditions
    assert (data_dir() / "LICENSE").exists() and (data_dir() / "PROVENANCE.md").exists()


# --- metrics, worked by hand ---------------------------------------------------------


def test_exact_unifies_selector_and_fallback_and_ignores_wrapping():
    truth = _tree("<selector><envs_safety/><sequence><prepare_food/></sequence></selector>")
    assert metrics.exact(fallback(condition("envs_safety"), action("prepare_food")), truth)
    nested = sequence(action("a"), sequence(action("b"), action("c")))
    assert metrics.exact(nested, sequence(action("a"), action("b"), action("c")))
    assert metrics.exact(parallel(action("a"), action("b")), parallel(action("b"), action("a")))
    assert not metrics.exact(sequence(action("b"), action("a")), sequence(action("a"),
                                                                          action("b")))


def test_tree_similarity_by_hand():
    truth = sequence(action("a"), action("b"), action("c"))  # 4 nodes
    # one rename (c -> d): TED 1, 1 - 1/4
    assert metrics.tree_similarity(sequence(action("a"), action("b"), action("d")), truth) == 0.75
    # root sequence -> fallback (1) and c deleted (1): TED 2, 1 - 2/4
    assert metrics.tree_similarity(fallback(action("a"), action("b")), truth) == 0.5
    assert metrics.tree_similarity(truth, truth) == 1.0
    assert metrics.tree_similarity(None, truth) == 0.0


def test_parsed_needs_a_tree_of_known_leaves():
    assert metrics.is_parsed(sequence(action("a"), action("b")), {"a", "b"})
    assert not metrics.is_parsed(sequence(action("a"), action("x_y")), {"a", "b"})
    assert not metrics.is_parsed(None, {"a"})
    assert metrics.is_parsed_named(action("x_y"), {"a"}, "add child node x_y")


def test_plausible_is_cosine_of_the_xml_texts(encoder):
    same = metrics.to_xml(sequence(action("a"), condition("b")))
    assert same.startswith("<sequence name='sequence' type=\"controller\"><a name='a'")
    cos = metrics.plausibility(encoder, [same, ""], [same, same])
    assert cos[0] == pytest.approx(1.0, abs=1e-5) and cos[1] == 0.0


# --- import-diagbt -------------------------------------------------------------------


def test_import_diagbt_round_trip(tmp_path: Path):
    source = data_dir() / "init-memory" / "cooking"
    out = tmp_path / "pack"
    assert main(["skills", "import-diagbt", str(source), "--out", str(out)]) == 0
    store = SkillStore(shipped=[out], user_dir=tmp_path / "none")
    assert not store.problems
    kinds = {s.name: s.kind for s in store.all()}
    caps = load_scenario("cooking").capabilities
    assert kinds == {**{a: "action" for a in caps.actions},
                     **{c: "condition" for c in caps.conditions}}
    # execution_steps.xml says <condition> but lives in actions/: the folder wins
    assert kinds["execution_steps"] == "action"
    utensils = store["cooking_utensils"]
    assert "verify presence of necessary tools" in utensils.synonyms
    assert utensils.patterns[0].startswith("^(verify|confirm|check|validat)")
    pack = read_diagbt_folder(source)
    write_pack(pack, tmp_path / "again")
    assert (tmp_path / "again" / "skills.yaml").read_text() == (out / "skills.yaml").read_text()
    memory = RuleMemory.from_pack_rules(pack["rules"])
    assert memory.count() == 29  # 26 unambiguous + 3 ambiguous, as in the paper


def test_import_diagbt_of_a_wrong_folder_is_one_line(tmp_path: Path, capsys):
    assert main(["skills", "import-diagbt", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "no actions/ or conditions/" in capsys.readouterr().err


# --- the rule memory ------------------------------------------------------------------


def test_a_structure_rule_generalises_to_other_names_and_survives_saving(encoder, tmp_path):
    memory = RuleMemory(encoder=encoder)
    taught = fallback(action("grab_cup"), condition("cup_seen"))
    assert memory.learn("Create a selector node and add child nodes grab_cup and cup_seen.",
                        taught) == "structure"
    assert memory.count() == 1
    got = memory.match("Create a parallel node and add child nodes wash_cup and dry_cup", [])
    assert got == parallel(action("wash_cup"), action("dry_cup"))
    memory.save(tmp_path / "rules.yaml")
    again = RuleMemory.load(tmp_path / "rules.yaml", encoder)
    assert again.count() == 1
    assert again.match("Create a sequence node and add child nodes a_b and c_d", []) == sequence(
        action("a_b"), action("c_d"))


def test_a_sentence_no_rule_abstracts_is_memorised_only(encoder):
    memory = RuleMemory(encoder=encoder, memorise=True)
    tree = sequence(action("envs_safety"), action("grab_parts"), action("assembly"))
    memory.learn("Complete the job.", tree)
    assert memory.count_by_kind() == {"sentence": 1}
    assert memory.match("complete the job", []) == tree
    assert memory.match("Complete the other job.", []) is None
    plain = RuleMemory(encoder=encoder)
    plain.learn("Complete the job.", tree)
    assert plain.count() == 0 and plain.match("complete the job", []) is None


def test_a_goal_is_reused_for_the_same_task_in_other_words(encoder):
    memory = RuleMemory(encoder=encoder)
    tree = sequence(action("boil_water"), action("pour_tea"))
    assert memory.learn("Perform the task: Make a cup of tea.", tree) == "goal"
    assert memory.match("Execution task: make a cup of tea", []) == tree


# --- protocols on a small slice --------------------------------------------------------

SLICE = """<root>
<instruction><level>1</level>
<desc>Create a sequence node, then add child nodes prepare_food and envs_safety.</desc>
<bt><sequence name='sequence' type="controller"><prepare_food type="action"/>
<envs_safety type="condition"/></sequence></bt></instruction>
<instruction><level>1</level>
<desc>Create a sequence node, then add child nodes finish_cooking and cooking_utensils.</desc>
<bt><sequence type="controller"><finish_cooking type="action"/>
<cooking_utensils type="condition"/></sequence></bt></instruction>
<instruction><level>1</level>
<desc>Create a selector node, then add child nodes prepare_food and envs_safety.</desc>
<bt><sequence type="controller"><prepare_food type="action"/>
<envs_safety type="condition"/></sequence></bt></instruction>
<instruction><level>2</level><desc>!!!</desc>
<bt><prepare_food type="action"/></bt></instruction>
</root>"""


@pytest.fixture(scope="module")
def slice_root(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("mdibt")
    for name in ("cooking", "logistics"):
        (root / f"{name}.xml").write_text(SLICE)
        shutil.copytree(data_dir() / "init-memory" / name, root / "init-memory" / name)
    return root


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["zero", "sep", "inc"])
def test_each_protocol_scores_a_slice(mode, slice_root, encoder):
    runs = run_protocol(mode, ["cooking", "logistics"], encoder=encoder, data_root=slice_root)
    cooking = runs[0].outcomes
    # a near miss: the data wants a sequence, the instruction says selector
    near = cooking[2]
    assert near.ours is not None and near.ours.type is NodeType.FALLBACK
    assert not near.exact and near.parsed
    assert near.similarity == pytest.approx(1 - 1 / 3)  # rename the root of 3 nodes
    # a parse failure: no tree at all
    assert cooking[3].ours is None and not cooking[3].parsed and cooking[3].similarity == 0.0
    if mode == "zero":
        assert all(o.rules_after == 29 for r in runs for o in r.outcomes)
    else:
        # taught or not, the second instruction of the same form comes out exactly
        assert cooking[1].exact and cooking[1].similarity == 1.0
        assert runs[0].rules_end >= runs[0].rules_start
    if mode == "inc":
        assert runs[1].rules_start == runs[0].rules_end
    res = report.results(mode, runs, 1.0)
    assert res["llm"] is False and res["overall"]["n"] == 8
    assert set(res["scenarios"]["cooking"]["levels"]) == {"1", "2", "3"}
    assert 0.0 <= res["overall"]["exact"] <= 1.0


def test_one_rule_per_shape_and_the_majority_tree_wins(encoder):
    memory = RuleMemory(encoder=encoder)
    text = "Create a sequence node and add child nodes {} and {}."
    memory.learn(text.format("a_a", "b_b"), sequence(action("b_b"), action("a_a")))
    memory.learn(text.format("c_c", "d_d"), sequence(action("c_c"), action("d_d")))
    assert memory.count() == 1  # the second taught order is a vote, not a new rule
    assert memory.match(text.format("e_e", "f_f"), []) == sequence(action("f_f"), action("e_e"))
    memory.learn(text.format("g_g", "h_h"), sequence(action("g_g"), action("h_h")))
    assert memory.count() == 1
    assert memory.match(text.format("e_e", "f_f"), []) == sequence(action("e_e"), action("f_f"))


@pytest.mark.slow
def test_the_report_folder_holds_the_results_json_and_the_plots(slice_root, encoder, tmp_path):
    import json

    runs = run_protocol("sep", ["cooking"], encoder=encoder, data_root=slice_root)
    report.write(tmp_path, "sep", runs, 2.5, "diagbt bench mdi-bt --scenario cooking")
    res = json.loads((tmp_path / "results.json").read_text())
    assert set(res) == {"mode", "llm", "scenarios", "overall", "wall_seconds"}
    cooking = res["scenarios"]["cooking"]
    assert set(cooking) == {"overall", "levels", "rules_start", "rules_end", "latency_ms"}
    assert set(cooking["overall"]) == {"n", "parsed", "plausible", "exact", "tree_similarity"}
    assert cooking["rules_start"] == 29 and set(cooking["latency_ms"]) == {"p50", "p95"}
    text = (tmp_path / "report.md").read_text()
    assert "No LLM is used" in text and "| paper parsed (LLM on) | 98.0 |" in text
    assert "## What the data allows" in text and "## The issue's targets" in text
    assert "parsed as the paper counted it (a tree came out at all): cooking " in text
    # the paper's parsed row has ours as the paper counted it beside it
    assert "| ours parsed as the paper counted (a tree came out) | " in text
    assert "| ours parsed (every leaf a capability) | " in text
    ceilings = json.loads((tmp_path / "details.json").read_text())["data_ceiling"]
    assert set(ceilings["cooking"]) == {"1", "2", "3", "all"}
    for png in ("rules_sep.png", "levels_sep.png"):
        assert (tmp_path / png).read_bytes()[:4] == b"\x89PNG"

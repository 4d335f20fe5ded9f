"""The knowledge graph: who uses whom, who takes what, which words name which skill."""

from __future__ import annotations

import networkx as nx
import pytest
from memory_samples import fetch_skill, find_skill

from diagbt_tui.bt.spec import action, sequence, subtree
from diagbt_tui.memory.graph import KnowledgeGraph
from diagbt_tui.memory.skill import Param, Skill
from diagbt_tui.memory.store import SkillStore


@pytest.fixture
def graph(store: SkillStore) -> KnowledgeGraph:
    store.save(find_skill())
    store.save(fetch_skill())
    tidy = Skill("tidy", "skill", (Param("room", "room"),), provenance={"source": "taught"},
                 tree=sequence(action("go_to", target="{room}"), subtree("fetch", object="sock"),
                               action("vacuum", target="{room}")))
    # a store neither saves nor loads a call of what nobody has (vacuum): given directly
    return KnowledgeGraph([*store.all(), tidy])


def test_uses_and_used_by_direct_and_transitive(graph: KnowledgeGraph) -> None:
    assert graph.uses("fetch") == ["find", "pick"]
    assert graph.uses("fetch", transitive=True) == ["find", "go_to", "is_visible", "look_for",
                                                    "pick"]
    assert graph.used_by("find") == ["fetch"]
    assert graph.used_by("find", transitive=True) == ["fetch", "tidy"]
    assert graph.used_by("go_to") == ["find", "tidy"]
    assert graph.uses("go_to") == [] and graph.used_by("nothing") == []


def test_parameters_and_their_types(graph: KnowledgeGraph) -> None:
    assert graph.params("go_to") == [("target", "place")]
    assert graph.skills_taking("room") == ["tidy"]
    assert graph.skills_taking("object") == ["fetch", "find", "is_visible", "look_for", "pick"]
    assert graph.skills_taking("door") == []
    node = graph.graph.nodes["param:find.object"]
    assert node["type"] == "object"
    assert graph.graph.edges["param:find.object", "type:object"]["rel"] == "is_a"


def test_lookup_by_exact_synonym_or_name(graph: KnowledgeGraph) -> None:
    assert graph.lookup("Head  To") == ["go_to"]
    assert graph.lookup("go to") == ["go_to"]
    assert graph.lookup("bring me") == ["fetch"]
    assert graph.lookup("locate") == ["find"]
    assert graph.lookup("fly") == []
    assert {"go to", "head to", "look for", "find", "fetch"} <= set(graph.known_verbs())


def test_is_known_and_missing_callees(graph: KnowledgeGraph) -> None:
    assert graph.is_known("find") and graph.is_known("go_to")
    assert not graph.is_known("vacuum")  # called by tidy, but nobody provides it
    assert graph.missing() == ["vacuum"]
    assert not graph.is_known("fly")


def test_the_graph_is_a_networkx_digraph_with_typed_edges(graph: KnowledgeGraph) -> None:
    g = graph.graph
    assert isinstance(g, nx.DiGraph)
    assert g.edges["skill:fetch", "skill:find"] == {"rel": "uses", "as": "subtree"}
    assert g.edges["skill:find", "skill:is_visible"]["as"] == "condition"
    assert g.edges["phrase:bring me", "skill:fetch"]["rel"] == "means"


def test_text_dot_and_json_views(graph: KnowledgeGraph) -> None:
    text = graph.to_text()
    assert "find(object: object)  [skill, taught]" in text
    assert "  used by: fetch\n" in text
    assert "vacuum  [missing: called by tidy]" in text
    dot = graph.to_dot()
    assert dot.startswith("digraph skills {") and '"skill:fetch" -> "skill:find"' in dot
    data = graph.to_json()
    by_name = {s["name"]: s for s in data["skills"]}  # type: ignore[union-attr, index]
    assert by_name["fetch"]["uses"] == ["find", "pick"]
    assert data["missing"] == ["vacuum"]
    assert "flowchart LR" in graph.to_mermaid()


def test_a_new_graph_sees_a_new_synonym(store: SkillStore) -> None:
    assert KnowledgeGraph.from_store(store).lookup("zoom to") == []
    store.add_synonym("go_to", "zoom to")
    assert KnowledgeGraph.from_store(store).lookup("zoom to") == ["go_to"]

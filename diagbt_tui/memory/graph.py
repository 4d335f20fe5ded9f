"""The knowledge graph over the skill memory: who uses whom, who takes what, who is called how.

Nodes (networkx DiGraph, ids prefixed by what they are):
  `skill:find`            kind, source, description, missing (called but not in memory)
  `param:find.object`     name, type
  `type:object`           one per argument type in use
  `phrase:look for`       a synonym or the skill's own name said as words
Edges (attribute `rel`):
  skill -> param "has_param", param -> type "is_a",
  skill -> skill "uses" (attribute `as`: action, condition or subtree),
  phrase -> skill "means".
Retrieval and the type-B decision ("is there a skill for this verb?") ask this graph
instead of walking trees or lists.
"""

from __future__ import annotations

from collections.abc import Iterable

import networkx as nx

from diagbt_tui.memory.skill import Skill

SKILL, PARAM, TYPE, PHRASE = "skill:", "param:", "type:", "phrase:"


def normalise_phrase(text: str) -> str:
    """Lower case, single spaces, underscores as spaces: `Go_To  ` -> `go to`."""
    return " ".join(text.replace("_", " ").lower().split())


class KnowledgeGraph:
    """A read-only view of the skills as a graph; build a new one after the store changes."""

    def __init__(self, skills: Iterable[Skill]) -> None:
        self.graph: nx.DiGraph = nx.DiGraph()
        self._skills = {s.name: s for s in skills}
        for skill in self._skills.values():
            self._add_skill(skill)
        for skill in self._skills.values():
            self._add_uses(skill)
        #: only the "uses" edges, for who-calls-whom queries
        self._calls: nx.DiGraph = nx.DiGraph()
        self._calls.add_nodes_from(n for n in self.graph if n.startswith(SKILL))
        self._calls.add_edges_from(
            (a, b) for a, b, d in self.graph.edges(data=True) if d["rel"] == "uses"
        )

    @classmethod
    def from_store(cls, store: object) -> KnowledgeGraph:
        """The graph of every skill in a SkillStore (anything with `all()`)."""
        return cls(store.all())  # type: ignore[attr-defined]

    # --- building ----------------------------------------------------------------------
    def _add_skill(self, skill: Skill) -> None:
        g = self.graph
        g.add_node(
            SKILL + skill.name, kind=skill.kind, source=skill.provenance.get("source", "shipped"),
            description=skill.description, missing=False, label=skill.name,
        )
        for param in skill.params:
            pid = f"{PARAM}{skill.name}.{param.name}"
            g.add_node(pid, name=param.name, type=param.type, label=param.name)
            g.add_edge(SKILL + skill.name, pid, rel="has_param")
            g.add_node(TYPE + param.type, label=param.type)
            g.add_edge(pid, TYPE + param.type, rel="is_a")
        for phrase in {normalise_phrase(skill.name), *map(normalise_phrase, skill.synonyms)}:
            if phrase:
                g.add_node(PHRASE + phrase, label=phrase)
                g.add_edge(PHRASE + phrase, SKILL + skill.name, rel="means")

    def _add_uses(self, skill: Skill) -> None:
        if skill.tree is None:
            return
        for leaf in skill.tree.leaves():
            target = SKILL + leaf.name
            if target not in self.graph:
                self.graph.add_node(target, kind="unknown", missing=True, label=leaf.name)
            self.graph.add_edge(SKILL + skill.name, target, rel="uses", **{"as": leaf.type.value})

    # --- queries -----------------------------------------------------------------------
    def skills(self) -> list[str]:
        """Every skill in memory (not the missing ones), by name."""
        return sorted(
            n[len(SKILL):] for n, d in self.graph.nodes(data=True)
            if n.startswith(SKILL) and not d["missing"]
        )

    def is_known(self, name: str) -> bool:
        """True if a skill (primitive or learned) of that name is in memory."""
        data = self.graph.nodes.get(SKILL + name)
        return data is not None and not data["missing"]

    def missing(self) -> list[str]:
        """Names that trees call but that no skill in memory provides."""
        return sorted(
            n[len(SKILL):] for n, d in self.graph.nodes(data=True)
            if n.startswith(SKILL) and d["missing"]
        )

    def uses(self, name: str, transitive: bool = False) -> list[str]:
        """What `name`'s tree calls (all the way down if `transitive`)."""
        return self._reached(self._calls, name, transitive)

    def used_by(self, name: str, transitive: bool = False) -> list[str]:
        """Which skills call `name` (and who calls those, if `transitive`)."""
        return self._reached(self._calls.reverse(copy=False), name, transitive)

    @staticmethod
    def _reached(calls: nx.DiGraph, name: str, transitive: bool) -> list[str]:
        """The skills `calls` leads to from `name` (one edge, or any number), sorted."""
        node = SKILL + name
        if node not in calls:
            return []
        found = nx.descendants(calls, node) if transitive else calls.successors(node)
        return sorted(n[len(SKILL):] for n in set(found) - {node})

    def params(self, name: str) -> list[tuple[str, str]]:
        """(name, type) of each parameter of skill `name`, in declaration order."""
        skill = self._skills.get(name)
        return [(p.name, p.type) for p in skill.params] if skill else []

    def skills_taking(self, arg_type: str) -> list[str]:
        """Skills with a parameter of type `arg_type`."""
        tnode = TYPE + arg_type
        if tnode not in self.graph:
            return []
        out = {
            s[len(SKILL):]
            for p in self.graph.predecessors(tnode)
            for s in self.graph.predecessors(p)
        }
        return sorted(out)

    def known_verbs(self) -> list[str]:
        """Every phrase that names a skill (synonyms and the names said as words)."""
        return sorted(n[len(PHRASE):] for n in self.graph if n.startswith(PHRASE))

    def lookup(self, phrase: str) -> list[str]:
        """Skills that `phrase` names exactly (after normalising case and spaces)."""
        node = PHRASE + normalise_phrase(phrase)
        if node not in self.graph:
            return []
        return sorted(s[len(SKILL):] for s in self.graph.successors(node))

    # --- printing ----------------------------------------------------------------------
    def to_text(self) -> str:
        """Each skill: kind, source, params, what it uses and what uses it."""
        lines: list[str] = []
        for name in self.skills():
            data = self.graph.nodes[SKILL + name]
            params = ", ".join(f"{p}: {t}" for p, t in self.params(name))
            lines.append(f"{name}({params})  [{data['kind']}, {data['source']}]")
            uses, users = self.uses(name), self.used_by(name)
            if uses:
                lines.append(f"  uses: {', '.join(uses)}")
            if users:
                lines.append(f"  used by: {', '.join(users)}")
            said = self.said_as(name)
            if said:
                lines.append(f"  said as: {', '.join(said)}")
        for name in self.missing():
            lines.append(f"{name}  [missing: called by {', '.join(self.used_by(name))}]")
        return "\n".join(lines) + "\n"

    def said_as(self, name: str) -> list[str]:
        """The phrases that name skill `name`."""
        node = SKILL + name
        if node not in self.graph:
            return []
        return sorted(
            p[len(PHRASE):] for p in self.graph.predecessors(node) if p.startswith(PHRASE)
        )

    def to_json(self) -> dict[str, object]:
        """The graph as plain data, for `diagbt skills graph --format json`."""
        skills = []
        for name in self.skills():
            data = self.graph.nodes[SKILL + name]
            skills.append({
                "name": name, "kind": data["kind"], "source": data["source"],
                "params": [{"name": p, "type": t} for p, t in self.params(name)],
                "uses": self.uses(name), "used_by": self.used_by(name),
                "said_as": self.said_as(name),
            })
        return {"skills": skills, "missing": self.missing()}

    def to_dot(self) -> str:
        """Graphviz DOT: skills as boxes (learned ones bold), parameters as ellipses."""
        out = ["digraph skills {", "  rankdir=LR;", '  node [fontname="Helvetica"];']
        for node, data in sorted(self.graph.nodes(data=True)):
            if node.startswith(SKILL):
                style = "dashed" if data["missing"] else (
                    "bold" if data.get("source") != "shipped" else "solid")
                out.append(f"  {_q(node)} [shape=box, style={style}, label={_q(data['label'])}];")
            elif node.startswith(PARAM):
                label = f"{data['name']}: {data['type']}"
                out.append(f"  {_q(node)} [shape=ellipse, label={_q(label)}];")
        for a, b, data in sorted(self.graph.edges(data=True)):
            if data["rel"] == "uses":
                out.append(f"  {_q(a)} -> {_q(b)} [label={_q(data['as'])}];")
            elif data["rel"] == "has_param":
                out.append(f"  {_q(a)} -> {_q(b)} [style=dotted, arrowhead=none];")
        out.append("}")
        return "\n".join(out) + "\n"

    def to_mermaid(self) -> str:
        """Mermaid flowchart of which skill uses which."""
        ids = {n: f"n{i}" for i, n in enumerate(sorted(self.graph)) if n.startswith(SKILL)}
        out = ["flowchart LR"]
        for node, nid in ids.items():
            label = self.graph.nodes[node]["label"].replace('"', "'")
            params = ", ".join(p for p, _ in self.params(label))
            out.append(f'  {nid}["{label}({params})"]')
        for a, b, data in sorted(self.graph.edges(data=True)):
            if data["rel"] == "uses":
                out.append(f"  {ids[a]} -->|{data['as']}| {ids[b]}")
        return "\n".join(out) + "\n"


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'

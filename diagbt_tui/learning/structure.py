"""Structure keys: an explicit description read into slots for node names and controllers.

An explicit description ("create a selector node and add child nodes a_b and c_d") is
read into a key of slot kinds (`C N N`: a controller word, two node names), the names
and the controllers it says; a structure rule's tree template is over those slots
(`$c0($n0, $n1)`), so any sentence with the same key gives the template filled with its
own names. A finer key keeps the words that say where a node goes ("under", "followed
by"). What the slots alone do not say is read here too: which controller word a
taught tree's composite stands for, the controller a sentence opens by declaring or
names anywhere, and the reading of a key no teacher gave (each controller over the
nodes named after it).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Mapping, Sequence
from typing import Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.learning.clauses import clauses_of

#: Words that name a controller, and the node type each stands for.
CONTROLLER_WORDS = {
    "sequence": "sequence",
    "selector": "fallback",
    "fallback": "fallback",
    "parallel": "parallel",
}
#: The controller words as a regex alternation ("sequence|selector|...").
_CONTROLLER_ALT = "|".join(CONTROLLER_WORDS)
#: The words of a normalised sentence (a node name keeps its underscores).
WORD_RE = re.compile(r"[a-z0-9_]+")
_NODE_WORD_RE = re.compile(r"\bnodes?\b|\bbt\b")
#: Words that never name a node in an explicit description (they name node kinds).
GENERIC_WORDS = frozenset({"node", "nodes", "controller", "condition", "action", "task", "child"})
#: Words kept in a structure rule's fine key: they say where a node goes ("under the
#: selector", "and a parallel node", "followed by"), which the slot kinds alone do not.
RELATION_WORDS = frozenset({"under", "to", "into", "followed", "then", "previous", "and",
                            "with", "containing", "contains", "as", "its", "of", "add", "in",
                            "action", "condition", "actions", "conditions"})


def structure(
    t: str, initial: frozenset[str], fine: bool = False, mid: bool = False
) -> tuple[str, list[str], list[str]]:
    """The slot key of an explicit description, its node names and controllers
    (with `fine`, the key keeps the relation words between the slots too; with `mid`,
    the two words before each later controller: "and a C" / "and then add a C").
    `initial` are the pack's own node names: a single word among them names a node."""
    if not re.search(r"\bnodes?\b|_|\bbt\b", t):
        return "", [], []
    key: list[str] = []
    names: list[str] = []
    controllers: list[str] = []
    t = re.sub(r"\b(?!(?:the|a|an|this|that)\b)([a-z]+) bt\b", r"\1_bt", t)
    t = _REPEAT_RE.sub(lambda m: _repeated(m, initial), t)
    t = _drop_under_leaves(t)
    listed = _listed_words(t)
    if len(re.findall(r"\w+_\w+", t)) > 1:  # "a selector node named cook_rice": a label
        t = re.sub(r"\b(?:named|called|with the name(?: of)?)\s+\w+", " ", t)
    previous = ""
    recent: list[str] = []  # the words since the last slot
    for word in WORD_RE.findall(t):
        if word in names and word != previous:  # "if x_y succeeds": the node named before
            continue
        previous = word
        if word in listed or (("_" in word or word in initial)
                              and word not in GENERIC_WORDS and word not in CONTROLLER_WORDS):
            key.append("N")
            names.append(word)
        elif word in CONTROLLER_WORDS:
            if mid and key:
                key.append(f"[{' '.join(recent[-2:])}]")
            key.append("C")
            controllers.append(CONTROLLER_WORDS[word])
        elif word == "it" and controllers:
            key.append("it")
        else:
            recent.append(word)
            if fine and word in RELATION_WORDS and key:
                key.append(word)
            continue
        recent = []
    return " ".join(key), names, controllers


def description(t: str, initial: frozenset[str]) -> tuple[str, list[str], list[str]]:
    """`structure` of an explicit description; nothing for an imperative that names a
    node among steps it only describes ("check part_status, grab the parts, and then
    assemble them"): its clauses are its steps (the named one grounded to its name)."""
    found = structure(t, initial)
    if found[1] and not _NODE_WORD_RE.search(t):
        names = set(found[1])
        clauses = clauses_of(declared_controller(t)[1])[0]
        if any(not names & set(WORD_RE.findall(c)) for c in clauses):
            return "", [], []
    return found


#: "three parts_detection nodes": one name said for several nodes of the same kind
_REPEAT_RE = re.compile(r"\b(two|three|four) (\w+) nodes\b")
_COUNTS = {"two": 2, "three": 3, "four": 4}

#: A node said to go under a named action or condition ("add x_y as a child node of
#: a_b", "child node x_y under a_b", "a_b(which has child node x_y)", "create an a_b node
#: with x_y as the child node"): a leaf holds no children, so the truth keeps the leaf
#: alone (the data's own reading drops a leaf's children; sep: +7 level-1 exact, none lost)
_UNDER_LEAF_RES = (
    re.compile(r"\b(?:child nodes?\s+)?(\w+_\w+)(?:\s+node)?\s+as\s+(?:a\s+|the\s+)?child"
               r"(?:\s+node)?\s+(?:of|under)\s+(?:the\s+)?(?P<leaf>\w+_\w+)\b"),
    re.compile(r"\bchild nodes?\s+(\w+_\w+)\s+under\s+(?:the\s+)?(?P<leaf>\w+_\w+)\b"),
    re.compile(r"\b(?P<leaf>\w+_\w+)\s*\(which has child nodes?\s+(\w+(?:\s+and\s+\w+)*)\)"),
    re.compile(r"^(?P<leaf>(?:create|generate|add|make)\s+an?\s+\w+_\w+\s+node)"
               r"(?:\s+with\s+(\w+_\w+)\s+as\s+(?:the|its)\s+child node"
               r"|,?\s+and\s+then\s+add\s+child\s+nodes?\s+(\w+_\w+))$"),
)


_CONTROLLER_IN_RE = re.compile(rf"\b(?:{_CONTROLLER_ALT})\b")


def _drop_under_leaves(t: str) -> str:
    """`t` without the nodes it puts under a named leaf (see `_UNDER_LEAF_RES`)."""
    for pattern in _UNDER_LEAF_RES:
        m = pattern.search(t)
        if m is not None and not _CONTROLLER_IN_RE.search(t[m.start():m.end()]):
            return t[:m.start()] + m.group("leaf") + t[m.end():]
    return t


def _repeated(m: re.Match[str], initial: frozenset[str]) -> str:
    """The name of a "two x_y nodes" written once per node (the numeral's count)."""
    word = m.group(2)
    if ("_" not in word and word not in initial) or word in GENERIC_WORDS:
        return m.group(0)  # "two child nodes", "two action nodes"
    return " ".join([word] * _COUNTS[m.group(1)]) + " nodes"


_LIST_RE = re.compile(
    r"\b(?:child nodes?|nodes)[,:]?\s+(\w+(?:(?:,\s*|,?\s+and\s+|,?\s+or\s+)\w+)+)"
    r"(?=\s+as\b|\s+to\b|\s*,|\s*$|\s+then\b|\s+and\s+(?:a|an|then)\b)"
)
_LIST_BEFORE_RE = re.compile(
    r"\b(?:add|set|with|contains?|containing|include|includes)\s+"
    r"(\w+(?:(?:,\s*|,?\s+and\s+|,?\s+or\s+)\w+)*)\s+as\s+(?:its\s+|the\s+)?(?:only\s+)?"
    r"(?:child|children)\b"
)
_NOT_NAMES = frozenset({"and", "or", "then", "the", "a", "an", "to", "for", "that", "which",
                        "of", "with", "two", "three", "as", "its", "their", "them", "it", "is",
                        "are", "node", "nodes"})


def _listed_words(t: str) -> set[str]:
    """Plain words listed as child nodes ("child nodes cutting and boiling", "condition
    and execution_steps"): in an explicit description they are node names too."""
    out: set[str] = set()
    for m in [*_LIST_RE.finditer(t), *_LIST_BEFORE_RE.finditer(t)]:
        items = re.split(r",\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+", m.group(1))
        if all(i and i not in _NOT_NAMES and i not in CONTROLLER_WORDS
               and ("_" in i or not i.endswith("ly")) for i in items):  # not "simultaneously"
            out.update(i for i in items if "_" not in i)
    return out


_DECLARED_RE = re.compile(
    r"^(?:please\s+)?(?:create|generate|build|add|use|execute|make|construct|insert)\s+"
    rf"(?:a|an|one)\s+({_CONTROLLER_ALT})(?:\s+controller)?\s+node\b"
)
#: Words between a declared controller and the steps it runs ("with child nodes for").
_FILLER = frozenset({"with", "coordinating", "multiple", "two", "three", "four", "child",
                     "nodes", "node", "for", "to", "that", "which", "includes", "include",
                     "contains", "containing", "chooses", "choose", "between", "either",
                     "the", "following", "of", "as", "its", "children"})


def declared_controller(t: str) -> tuple[str | None, str]:
    """A sentence that opens by naming its controller ("create a selector node with
    child nodes for X and Y"): that controller, and the steps part of the sentence."""
    m = _DECLARED_RE.match(t)
    if m is None:
        return None, t
    rest = t[m.end():]
    if ":" in rest:
        rest = rest.split(":", 1)[1]
    words = rest.replace(",", " , ").split()
    while words and (words[0] in _FILLER or words[0] == ","):
        words.pop(0)
    body = " ".join(words).replace(" , ", ", ")
    return (CONTROLLER_WORDS[m.group(1)], body) if body else (None, t)


_NAMED_CONTROLLER_RE = re.compile(rf"\b({_CONTROLLER_ALT}) node\b")


def named_controller(t: str) -> str | None:
    """The one kind of controller a sentence names anywhere ("..., and use the parallel
    node to grab the package and notify the exception"), else None: its steps run
    under that controller (sep: +4 exact, 1 at level 1, 3 at level 2, none lost)."""
    kinds = {CONTROLLER_WORDS[w] for w in _NAMED_CONTROLLER_RE.findall(t)}
    return kinds.pop() if len(kinds) == 1 else None


def bind_controllers(
    tree: Node, slot_of: Mapping[int, int], controllers: Sequence[str], key: str
) -> list[int | None]:
    """Per composite of `tree` (depth first), the controller word it stands for, or None.
    A composite holding names said after a controller word of its kind is that word's
    ("a selector node with a_b, then a parallel node with c_d" under an unsaid sequence);
    the others take the first unused word of their kind, in reading order."""
    said_after: dict[int, set[int]] = {}  # controller word -> the name slots after it
    c = n = 0
    for tok in key.split():
        if tok == "C":
            said_after[c] = set()
            c += 1
        elif tok == "N":
            if c:
                said_after[c - 1].add(n)
            n += 1
    composites: list[tuple[str, set[int]]] = []  # kind, the name slots of its leaf children
    leaf_no = itertools.count()

    def scan(node: Node) -> None:
        held: set[int] = set()
        composites.append((node.type.value, held))
        for child in node.children:
            if child.is_leaf:
                li = next(leaf_no)
                if li in slot_of:
                    held.add(slot_of[li])
            else:
                scan(child)

    if not tree.is_leaf:
        scan(tree)
    bound: list[int | None] = [None] * len(composites)
    used: set[int] = set()
    for greedy in (False, True):
        for i, (kind, held) in enumerate(composites):
            if bound[i] is not None:
                continue
            for j, word in enumerate(controllers):
                if word == kind and j not in used and (greedy or held & said_after.get(j, set())):
                    bound[i] = j
                    used.add(j)
                    break
    return bound


def segments_template(key: str) -> Any:
    """The fallback reading of an explicit description's slot key ("C N N C N N"): the
    first controller over the nodes named after it, each later controller a child of it
    over the nodes named after that one (a sequence when no controller comes first).
    "..., and add it to a C node with N": what was built before "it" goes last under
    the controller named after it ("it C N N" -> $c1($n2, $n3, <the part before>))."""
    m = re.search(r"\bit (?=C\b)", key)
    if m is None:
        return _segments(key.split(), 0, 0)
    before, after = key[:m.start()].split(), key[m.end():].split()
    inner = _segments(before, 0, 0)
    outer = _segments(after, before.count("N"), before.count("C"))
    if inner is None or outer is None:
        return inner or outer
    return {**outer, "children": [*outer["children"], inner]}


def _segments(tokens: list[str], n: int, c: int) -> Any:
    """`segments_template` over key tokens whose first name and controller slots are
    `$n<n>` and `$c<c>`."""
    groups: list[tuple[str, list[str]]] = []
    for tok in tokens:
        if tok == "C":
            groups.append((f"$c{c}", []))
            c += 1
        elif tok == "N":
            if not groups:
                groups.append(("sequence", []))
            groups[-1][1].append(f"$n{n}")
            n += 1
    if not groups:
        return None
    root_kind, root_kids = groups[0]
    kids: list[Any] = list(root_kids)
    kids += [{"type": kind, "children": slots} for kind, slots in groups[1:] if slots]
    return {"type": root_kind, "children": kids} if kids else None

"""The parser: connectives from skills/grammar.yaml become ops over clauses."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.errors import FileFormatError
from diagbt_tui.language.grammar import load_grammar
from diagbt_tui.language.parser import Parser, Struct


@pytest.fixture(scope="module")
def parser() -> Parser:
    return Parser()


def _shape(s: Struct) -> object:
    if s.op == "clause":
        assert s.clause is not None
        return (s.clause.role, s.clause.text)
    inner = [_shape(c) for c in s.children]
    label = s.op if s.count is None else f"{s.op}{s.count}"
    return (label if s.op != "explicit" else f"explicit:{s.node_type}", *inner)


CASES = {
    "go to the kitchen and get a bowl":
        ("sequence", ("do", "go to the kitchen"), ("do", "get a bowl")),
    "first open the door, then go in":
        ("sequence", ("do", "open the door"), ("do", "go in")),
    "pick the cup before you leave":
        ("sequence", ("do", "pick the cup"), ("do", "leave")),
    "say hi after you arrive":
        ("sequence", ("do", "arrive"), ("do", "say hi")),
    "If the TV is on, switch it off.":
        ("if", ("check", "the tv is on"), ("do", "switch it off")),
    "switch it off if the tv is on":
        ("if", ("check", "the tv is on"), ("do", "switch it off")),
    "go unless the door is closed":
        ("unless", ("check", "the door is closed"), ("do", "go")),
    "if a then b else c":
        ("if_else", ("check", "a"), ("do", "b"), ("do", "c")),
    "look, otherwise say no":
        ("fallback", ("do", "look"), ("do", "say no")),
    "look while saying yes":
        ("parallel", ("do", "look"), ("do", "saying yes")),
    "while the fridge is open say hello":
        ("while", ("do", "say hello"), ("check", "the fridge is open")),
    "say hello while the fridge is open":
        ("while", ("do", "say hello"), ("check", "the fridge is open")),
    "while the tv is off, wait": ("wait_while", ("check", "the tv is off")),
    "wait while the tv is off": ("wait_while", ("check", "the tv is off")),
    "say hello while you drive to the kitchen":
        ("parallel", ("do", "say hello"), ("do", "drive to the kitchen")),
    "repeat say hi 3 times": ("repeat3", ("do", "say hi")),
    "try to open it up to 4 times": ("retry4", ("do", "open it")),
    "keep looking until you see it":
        ("until", ("do", "looking"), ("check", "you see it")),
    "if a or b, c": ("if", ("fallback", ("check", "a"), ("check", "b")), ("do", "c")),
    "Go. Then stop!": ("sequence", ("do", "go"), ("do", "stop")),
    "add a selector with is_open door and open door":
        ("explicit:fallback", ("do", "is_open door"), ("do", "open door")),
}


@pytest.mark.parametrize("text", list(CASES))
def test_connectives_build_their_ops(parser: Parser, text: str) -> None:
    parsed = parser.parse(text)
    assert parsed.structure is not None and not parsed.problem
    assert _shape(parsed.structure) == CASES[text]


def test_clauses_are_numbered_in_written_order(parser: Parser) -> None:
    parsed = parser.parse("say hi after you arrive")
    assert [(c.index, c.text) for c in parsed.clauses] == [(0, "say hi"), (1, "arrive")]


@pytest.mark.parametrize("text,steps", [
    ("open and close the fridge", {0: ["close the fridge"]}),
    ("go, pick up and bring me the keys", {0: ["pick up", "bring me the keys"],
                                           1: ["bring me the keys"]}),
    ("repeat opening and closing the fridge 2 times", {0: ["closing the fridge"]}),
    ("close the fridge after opening", {}),  # the steps are in the other order
    ("open the fridge, otherwise close it", {}),  # no sequence
    ("if the tv is on, open", {}),  # a check is no step
    ("open, then if the tv is on close it", {}),  # a guarded step is no step of the list
])
def test_the_steps_after_a_step_follow_it_in_the_sequence_and_in_the_words(
        parser: Parser, text: str, steps: dict[int, list[str]]) -> None:
    parsed = parser.parse(text)
    assert parsed.structure is not None
    after = parsed.structure.next_steps()
    assert {i: [c.text for c in cs] for i, cs in after.items()} == steps


@pytest.mark.parametrize("text,problem", [("", "empty"), ("  \n", "empty"), ("1234", "no_words"),
                                          ("x", "no_words"), ("é☃ 你好", "no_words"),
                                          ("x" * 2001, "too_long"),
                                          ("a, " * 20, "too_many_clauses")])
def test_bad_input_is_a_problem_not_an_exception(parser: Parser, text: str,
                                                 problem: str) -> None:
    assert parser.parse(text).problem == problem


def test_a_broken_grammar_file_names_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "grammar.yaml"
    bad.write_text("rules:\n  - {match: '(', op: sequence}\n", encoding="utf-8")
    with pytest.raises(FileFormatError, match="grammar.yaml"):
        load_grammar(str(bad))


def test_a_new_rule_in_data_is_a_new_connective(tmp_path: Path) -> None:
    shipped = Path(__file__).resolve().parents[2] / "skills" / "grammar.yaml"
    text = shipped.read_text(encoding="utf-8").replace(
        "rules:\n", "rules:\n  - {name: meanwhile, match: '^(?P<a>.+?) meanwhile (?P<b>.+)$',"
                    " op: parallel}\n", 1)
    extended = tmp_path / "grammar.yaml"
    extended.write_text(text, encoding="utf-8")
    parsed = Parser(load_grammar(str(extended))).parse("look meanwhile say hi")
    assert parsed.structure is not None and parsed.structure.op == "parallel"


def test_a_rule_names_a_word_list_of_the_same_file(tmp_path: Path) -> None:
    grammar = tmp_path / "grammar.yaml"
    grammar.write_text("words:\n  verbs: [wave, hop]\nrules:\n"
                       "  - {match: '^(?P<a>.+?) (?P<b>{words:verbs} .+)$', op: sequence}\n",
                       encoding="utf-8")
    parsed = Parser(load_grammar(str(grammar))).parse("sing loud hop twice")
    assert parsed.structure is not None and parsed.structure.op == "sequence"
    assert [c.text for c in parsed.clauses] == ["sing loud", "hop twice"]
    broken = tmp_path / "broken.yaml"
    broken.write_text("rules:\n  - {match: '^(?P<a>{words:nothing})$', op: same}\n",
                      encoding="utf-8")
    with pytest.raises(FileFormatError, match="broken.yaml: rule 1: no word list 'nothing'"):
        load_grammar(str(broken))


def test_a_time_after_a_step_is_a_wait_only_for_skills_that_can_wait() -> None:
    """"go to the couch for 5 minutes" goes there and waits; with no wait skill (an MDI-BT
    kitchen) "cook for 8 minutes" stays one step with its words."""
    waits = Parser().parse("go to the couch for 5 minutes")
    assert [c.text for c in waits.clauses] == ["go to the couch", "wait 5 minutes"]
    cannot = Parser(waits=False).parse("cook for 8 minutes")
    assert [c.text for c in cannot.clauses] == ["cook for 8 minutes"]

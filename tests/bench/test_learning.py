"""MDI-BT learning mechanisms: dialogue context, taught spellings, finer shapes, fallback."""

from __future__ import annotations

import pytest

from diagbt_tui.bench.context import DialogueContext
from diagbt_tui.bt.spec import action, fallback, parallel, sequence
from diagbt_tui.language.encoder import shared_encoder
from diagbt_tui.learning.rules import RuleMemory
from diagbt_tui.learning.structure import description
from diagbt_tui.memory.skill import Skill


@pytest.fixture(scope="session")
def encoder():
    return shared_encoder()


def _skills(*names: str) -> list[Skill]:
    return [Skill(name=n, kind="action", description=n.replace("_", " ")) for n in names]


# --- dialogue context ------------------------------------------------------------------


def test_adding_to_the_existing_sequence_extends_the_last_sequence_built():
    context = DialogueContext()
    context.push(sequence(action("a_a"), action("b_b")))
    context.push(fallback(action("c_c"), action("d_d")))
    text = "Add child node e_e to the existing sequence node."
    got = context.apply(text, sequence(action("e_e")))
    assert got == sequence(action("a_a"), action("b_b"), action("e_e"))


def test_reusing_the_previous_parallel_node_drops_the_word_reuse():
    context = DialogueContext()
    context.push(parallel(action("a_a"), action("b_b")))
    answer = sequence(action("reuse"), action("c_c"))
    got = context.apply("Reuse the previous parallel node and add child node c_c.", answer)
    assert got == parallel(action("a_a"), action("b_b"), action("c_c"))


def test_a_controller_listed_as_a_child_is_the_subtree_built_before():
    context = DialogueContext()
    context.push(sequence(action("x_x"), sequence(action("a_a"), action("b_b"))))
    got = context.apply("Create a parallel node and add child nodes p_p and sequence",
                        parallel(action("p_p")))
    assert got == parallel(action("p_p"), sequence(action("a_a"), action("b_b")))


def test_a_subtree_the_answer_already_holds_is_not_added_twice():
    context = DialogueContext()
    built = sequence(action("a_a"), action("b_b"))
    context.push(built)
    answer = fallback(action("p_p"), built)
    text = "Create a selector node and add child nodes p_p and sequence, which holds a_a, b_b."
    assert context.apply(text, answer) == fallback(action("p_p"), built)


def test_without_a_reference_or_a_history_the_answer_stands():
    context = DialogueContext()
    answer = sequence(action("e_e"))
    assert context.apply("Add child node e_e to the existing sequence node.", answer) is answer
    context.push(fallback(action("a_a"), action("b_b")))
    assert context.apply("Add child node e_e to the existing sequence node.", answer) is answer
    assert context.apply("Create a sequence node with e_e.", answer) is answer
    assert context.applied == 0


# --- the rule memory ---------------------------------------------------------------------


def test_a_misspelling_teachers_corrected_is_corrected_next_time(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "positioning_parts")
    text = "Create a sequence node with child nodes grab_parts and {}."
    memory.learn(text.format("posit_parts"), sequence(action("grab_parts"),
                                                      action("positioning_parts")), skills)
    got = memory.match("Create a parallel node with child nodes posit_parts and grab_parts.",
                       memory.extend_skills(skills))
    assert got is None or "positioning_parts" in [lf.name for lf in got.leaves()]
    assert memory.spellings["posit_parts"] == {"positioning_parts": 1}


def test_a_packs_own_name_is_never_respelled(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("clean_area", "clean_area_detection", "mop_floor")
    memory.spellings["clean_area"] = {"clean_area_detection": 5}
    got = memory.fallback("Create a sequence node with clean_area and mop_floor as child nodes",
                          skills)
    assert got == sequence(action("clean_area"), action("mop_floor"))


def test_a_finer_shape_is_learned_only_where_the_coarse_rule_is_wrong(encoder):
    memory = RuleMemory(encoder=encoder)
    two = ("Create a {} node with child nodes a_a and b_b, and a {} node with child nodes "
           "c_c and d_d.")
    under = ("Create a {} node with child nodes a_a and b_b, and add a {} node with child "
             "nodes c_c and d_d under it.")
    nested = parallel(action("a_a"), action("b_b"), fallback(action("c_c"), action("d_d")))
    flat = sequence(parallel(action("a_a"), action("b_b")), fallback(action("c_c"),
                                                                      action("d_d")))
    memory.learn(under.format("parallel", "selector"), nested)
    memory.learn(two.format("parallel", "selector"), flat)
    assert memory.count() == 2  # the coarse rule and one finer shape
    assert memory.match(under.format("sequence", "parallel"), []) == sequence(
        action("a_a"), action("b_b"), parallel(action("c_c"), action("d_d")))
    assert memory.match(two.format("parallel", "sequence"), []) == sequence(
        parallel(action("a_a"), action("b_b")), sequence(action("c_c"), action("d_d")))


def test_a_tie_between_teachings_of_a_finer_shape_leaves_the_coarse_rule_in_charge(encoder):
    memory = RuleMemory(encoder=encoder)
    coarse = "Generate a sequence node with child nodes {} and {}."
    fine = "Generate a sequence node, add action {} and {} as its child nodes."
    for a, b in (("a_a", "b_b"), ("c_c", "d_d")):  # the coarse shape, in reading order
        memory.learn(coarse.format(a, b), sequence(action(a), action(b)))
    memory.learn(fine.format("e_e", "f_f"), sequence(action("f_f"), action("e_e")))  # reversed
    memory.learn(fine.format("g_g", "h_h"), sequence(action("g_g"), action("h_h")))  # in order
    # one teaching each way: no evidence for the finer shape, the coarse rule answers
    assert memory.match(fine.format("x_x", "y_y"), []) == sequence(action("x_x"), action("y_y"))


def test_and_after_a_list_of_child_nodes_is_never_a_node(encoder):
    memory = RuleMemory(encoder=encoder)
    three = "Create a parallel node with child nodes a_a, b_b and c_c."
    memory.learn(three, parallel(action("a_a"), action("b_b"), action("c_c")))
    text = "Execute a parallel node with child nodes x_x and b_b, and then add a child node c_c."
    got = memory.match(text, [])
    assert got is not None and "and" not in {leaf.name for leaf in got.leaves()}
    assert got == parallel(action("x_x"), action("b_b"), action("c_c"))


def test_the_fallback_puts_each_controller_over_the_nodes_named_after_it(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("a_a", "b_b", "c_c")
    got = memory.fallback("Create a parallel node with a_a and b_b, then add a selector node "
                          "with c_c and d_d.", skills)
    assert got == parallel(action("a_a"), action("b_b"), fallback(action("c_c"),
                                                                  action("d_d")))


def test_a_sentence_that_declares_its_controller_keeps_it_over_the_learned_one(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("prepare_food", "use_cooking_tools")
    memory.learn("Create a sequence node with child nodes for preparing the food and using "
                 "cooking tools.", sequence(action("prepare_food"), action("use_cooking_tools")),
                 skills)
    got = memory.match("Create a parallel controller node, with child nodes for preparing the "
                       "food and using cooking tools.", memory.extend_skills(skills))
    assert got == parallel(action("prepare_food"), action("use_cooking_tools"))


def test_a_one_step_tree_taught_for_several_clauses_keeps_the_clause_that_names_it(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("interrupt_operation", "envs_safety", "grab_package")
    memory.learn("Interrupt the operation when encountering obstacles or dangerous situations.",
                 action("interrupt_operation"), skills)
    got = memory.match("Interrupt the task if there are obstacles or unsafe conditions.",
                       memory.extend_skills(skills))
    assert got == action("interrupt_operation")
    assert "interrupt the operation" not in memory.aliases  # one leaf: no clause synonym


def test_a_clause_keeps_the_leaf_teachers_gave_it_most_often(encoder, tmp_path):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "positioning_parts", "correct_positioning", "assembly")
    text = "Grab the parts, position them correctly, and then assemble them."
    right = sequence(action("grab_parts"), action("positioning_parts"), action("assembly"))
    odd = sequence(action("grab_parts"), action("correct_positioning"), action("assembly"))
    for tree in (right, right, odd):
        memory.learn(text, tree, skills)
    assert memory.aliases["position them correctly"] == "positioning_parts"
    assert memory.match(text, memory.extend_skills(skills)) == right
    memory.save(tmp_path / "rules.yaml")
    again = RuleMemory.load(tmp_path / "rules.yaml", encoder)
    assert again.clause_votes["position them correctly"] == {"positioning_parts": 2,
                                                             "correct_positioning": 1}


def test_a_confirmed_answer_votes_for_the_leaves_its_clauses_got(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "positioning_parts", "correct_positioning", "assembly")
    text = "Grab the parts, position them correctly, and then assemble them."
    right = sequence(action("grab_parts"), action("positioning_parts"), action("assembly"))
    memory.learn(text, right, skills)
    found = memory.explain(text, memory.extend_skills(skills))
    assert found is not None and found.tree == right
    memory.confirm(found)  # nobody corrected it
    memory.learn(text, sequence(action("grab_parts"), action("correct_positioning"),
                                action("assembly")), skills)
    assert memory.aliases["position them correctly"] == "positioning_parts"


def test_a_confirmed_answer_under_a_declared_controller_votes_for_its_clauses_too(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "positioning_parts", "correct_positioning", "assembly")
    text = "Create a sequence node to grab the parts and position them correctly."
    right = sequence(action("grab_parts"), action("positioning_parts"))
    memory.learn(text, right, skills)
    found = memory.explain(text, memory.extend_skills(skills))
    assert found is not None and found.tree == right
    memory.confirm(found)  # nobody corrected it
    memory.learn(text, sequence(action("grab_parts"), action("correct_positioning")), skills)
    assert memory.aliases["position them correctly"] == "positioning_parts"


def test_when_necessary_is_the_same_modifier_as_if_necessary(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "request_help", "assembly")
    memory.learn("Grab the parts and request help if necessary.",
                 fallback(action("grab_parts"), action("request_help")), skills)
    got = memory.match("Grab the parts and request help when needed.",
                       memory.extend_skills(skills))
    assert got == fallback(action("grab_parts"), action("request_help"))


def test_an_imperative_whose_parsed_tree_stood_is_learned_as_a_clause_rule(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "request_help", "assembly")
    assert memory.match("Grab the parts, then ask for help.", skills) is None
    memory.learn("Grab the parts, then ask for help.",
                 fallback(action("grab_parts"), action("request_help")), skills)
    got = memory.match("Assemble the parts, then ask for help.", memory.extend_skills(skills))
    assert got == fallback(action("assembly"), action("request_help"))


def test_an_explicit_description_whose_parsed_tree_stood_is_learned_as_its_shape(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "request_help")
    text = "Create a selector node with child nodes {} and {}."
    assert memory.match(text.format("a_a", "b_b"), skills) is None
    memory.learn(text.format("grab_parts", "request_help"),
                 fallback(action("grab_parts"), action("request_help")), skills)
    assert memory.count() == 1
    assert memory.match(text.format("a_a", "b_b"), skills) == fallback(action("a_a"),
                                                                       action("b_b"))


def test_a_goal_no_taught_goal_matches_is_grounded_without_its_task_prefix(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("perform_task", "prepare_food", "serve_food")
    memory.learn("Wash the dishes.", action("wash_dishes"), skills)  # a one-clause rule
    assert memory.match("Perform task: cook", memory.extend_skills(skills)) == action(
        "prepare_food")


def test_between_two_near_steps_a_clause_gets_the_one_teachers_use_more(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("wipe_table", "clean_surface", "mop_floor")
    memory.learn("Mop the floor.", action("mop_floor"), skills)
    known = memory.extend_skills(skills)
    assert memory.match("Clean the table surface.", known) == action("wipe_table")
    for _ in range(5):
        memory.learn("Create a sequence node with child nodes clean_surface and mop_floor.",
                     sequence(action("clean_surface"), action("mop_floor")), skills)
    assert memory.leaf_counts == {"mop_floor": 6, "clean_surface": 5}
    got = memory.match("Clean the table surface.", memory.extend_skills(skills))
    assert got == action("clean_surface")
    assert memory.match("Wipe down the table top.", memory.extend_skills(skills)) == action(
        "wipe_table")  # a clearly nearer step still wins


def test_a_clause_worded_with_other_articles_gets_the_leaf_taught_for_its_gist(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("fetch_bolts", "collect_items", "assembly")
    memory.learn("Fetch the required bolts, then assemble them.",
                 sequence(action("collect_items"), action("assembly")), skills)
    got = memory.match("Fetch all bolts, then assemble them.",
                       memory.extend_skills(skills))
    assert got == sequence(action("collect_items"), action("assembly"))


def test_a_clause_taught_once_follows_the_majority_of_clauses_with_its_gist(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("fetch_bolts", "collect_items", "assembly")
    for text in ("Fetch the required bolts, then assemble them.",
                 "Fetch all the bolts, then assemble them."):
        memory.learn(text, sequence(action("collect_items"), action("assembly")), skills)
    memory.learn("Fetch bolts, then assemble them.",
                 sequence(action("fetch_bolts"), action("assembly")), skills)
    assert memory.aliases["fetch bolts"] == "fetch_bolts"
    got = memory.match("Fetch bolts, then assemble them.", memory.extend_skills(skills))
    assert got == sequence(action("collect_items"), action("assembly"))


def test_an_untaught_clause_follows_many_teachings_not_the_one_nearest_text(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("prepare_food", "execution_steps", "request_help")
    for text in ("Cook the rice in the pot.", "Fry the vegetables in the pan.", "Boil the pasta.",
                 "Bake the bread in the oven.", "Grill the fish."):
        memory.learn(text, action("execution_steps"), skills)
    memory.learn("Stir the soup.", action("prepare_food"), skills)  # one stray teaching
    known = memory.extend_skills(skills)
    vocab = memory._vocabulary(known)
    nearest = int((memory._encode(["simmer the stew"]) @ vocab.vectors.T).argmax())
    assert vocab.texts[nearest] == "stir the soup"  # by the nearest text alone: prepare_food
    assert memory.match("Simmer the stew.", known) == action("execution_steps")
    assert memory.match("Ask a person for help.", known) == action("request_help")


def test_a_goal_taught_two_ways_gives_the_tree_taught_most_often(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("check_safety", "assemble_parts", "request_help")
    usual = fallback(action("check_safety"), action("assemble_parts"))
    memory.learn("Perform the task: assemble the parts safely.", usual, skills)
    memory.learn("Task execution: assemble the parts safely", usual, skills)
    memory.learn("Execution task: assemble the parts safely.", action("request_help"), skills)
    assert len([r for r in memory.rules if r.kind == "goal"]) == 1  # one goal, three votes
    known = memory.extend_skills(skills)
    assert memory.match("Perform task: assemble the parts safely.", known) == usual


# --- names in explicit descriptions ------------------------------------------------------


def test_a_plain_word_listed_beside_a_name_ending_in_ly_is_a_node(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a selector node with child nodes a_a, b_b and c_c.",
                 fallback(action("a_a"), action("b_b"), action("c_c")))
    got = memory.match("Create a selector node with child nodes condition, grab_parts, and "
                       "interrupt_assembly.", [])
    assert got == fallback(action("condition"), action("grab_parts"),
                           action("interrupt_assembly"))


def test_a_plain_word_in_a_child_list_after_a_comma_is_a_node(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a sequence node with two child nodes, a_a and b_b.",
                 sequence(action("a_a"), action("b_b")))
    got = memory.match("Create a selector node with two child nodes, prepare_food and reuse", [])
    assert got == fallback(action("prepare_food"), action("reuse"))


def test_a_numeral_before_a_name_repeats_the_node(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a selector node with child nodes a_a, b_b and c_c.",
                 fallback(action("a_a"), action("b_b"), action("c_c")))
    got = memory.match("Insert a fallback node, add three parts_detection nodes as child nodes",
                       [])
    assert got == fallback(action("parts_detection"), action("parts_detection"),
                           action("parts_detection"))
    got = memory.match("Create a selector node with two grab_parts nodes and a "
                       "positioning_parts node as child nodes", [])
    assert got == fallback(action("grab_parts"), action("grab_parts"),
                           action("positioning_parts"))


def test_the_bt_is_no_node_name_but_reuse_bt_is(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Add the a_a node.", action("a_a"))
    assert memory.match("Reuse the bt node notification_exception.", []) == action(
        "notification_exception")
    memory.learn("Add child nodes a_a and b_b.", sequence(action("a_a"), action("b_b")))
    assert memory.match("Add child nodes reuse bt and c_c.", []) == sequence(
        action("reuse_bt"), action("c_c"))


def test_a_near_name_is_respelled_towards_the_packs_names_only(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("positioning_parts", "use_tools")
    text = "Create a parallel node with {} and use_tools as child nodes."
    memory.learn(text.format("grab_ingredients"),
                 parallel(action("grab_ingredients"), action("use_tools")), skills)
    known = memory.extend_skills(skills)
    assert memory.match(text.format("grab_ingredient"), known) == parallel(
        action("grab_ingredient"), action("use_tools"))  # taught, not the pack's: kept
    assert memory.match(text.format("position_parts"), known) == parallel(
        action("positioning_parts"), action("use_tools"))


def test_the_fallback_puts_what_was_built_before_it_under_the_controller_after_it(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("correct_positioning", "assembly", "request_help")
    got = memory.fallback("Create a sequence node with correct_positioning and assembly as "
                          "child nodes, and place it in a selector node with request_help",
                          skills)
    assert got == fallback(action("request_help"),
                           sequence(action("correct_positioning"), action("assembly")))


def test_a_controller_word_is_the_composite_that_holds_the_names_said_after_it(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a sequence node, add child nodes a_a and b_b, and then add a parallel "
                 "node, add child nodes c_c and d_d.",
                 sequence(sequence(action("a_a"), action("b_b")),
                          parallel(action("c_c"), action("d_d"))))
    got = memory.match("Generate a selector node, add child nodes e_e and f_f, and then add a "
                       "parallel node, add child nodes g_g and h_h.", [])
    assert got == sequence(fallback(action("e_e"), action("f_f")),
                           parallel(action("g_g"), action("h_h")))


def test_the_words_before_a_later_controller_say_nested_or_siblings(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a parallel node with child nodes a_a and b_b, and a selector node with "
                 "child nodes c_c and d_d.",
                 parallel(action("a_a"), action("b_b"), fallback(action("c_c"), action("d_d"))))
    memory.learn("Create a selector node with child nodes e_e and f_f, and add a parallel node "
                 "with child nodes g_g and h_h.",
                 sequence(fallback(action("e_e"), action("f_f")),
                          parallel(action("g_g"), action("h_h"))))
    got = memory.match("Generate a selector node, add child nodes p_p and q_q, and add a "
                       "sequence node with child nodes r_r and s_s.", [])
    assert got == sequence(fallback(action("p_p"), action("q_q")),
                           sequence(action("r_r"), action("s_s")))
    got = memory.match("Generate a sequence node, add child nodes p_p and q_q, and a parallel "
                       "node with child nodes r_r and s_s.", [])
    assert got == sequence(action("p_p"), action("q_q"),
                           parallel(action("r_r"), action("s_s")))


def test_a_parse_that_leaves_out_a_spelled_node_gives_way_to_the_fallback(encoder):
    from diagbt_tui.bench.protocols import Pipeline

    skills = _skills("grab_parts", "request_help")
    pipeline = Pipeline(skills, RuleMemory(encoder=encoder), encoder)
    text = "Create a selector node with child nodes condition, grab_parts, and request_help."
    parsed = pipeline._understand(text, pipeline.skills())
    assert parsed is None or "condition" not in {leaf.name for leaf in parsed.leaves()}
    tree, source = pipeline.answer(text)
    assert (tree, source) == (fallback(action("condition"), action("grab_parts"),
                                       action("request_help")), "fallback")


def test_an_imperative_naming_one_node_among_its_steps_is_read_clause_by_clause(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "prepare_food", "execution_steps")
    memory.learn("Prepare the food, and then grab the parts.",
                 sequence(action("prepare_food"), action("grab_parts")), skills)
    got = memory.match("Grab the parts, and then execute the execution_steps.",
                       memory.extend_skills(skills))
    assert got == sequence(action("grab_parts"), action("execution_steps"))
    # every clause naming its node, or the word "node": still an explicit description
    assert description("execute a sequence of actions: grab_parts and prepare_food",
                       memory._vocabulary(skills).initial)[1] == ["grab_parts", "prepare_food"]


def test_the_fallback_runs_steps_said_to_happen_at_the_same_time_in_parallel(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "request_help")
    got = memory.fallback("Request help and grab the parts at the same time.", skills)
    assert got == parallel(action("request_help"), action("grab_parts"))


def test_check_if_asks_a_question_it_sets_no_condition(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("check_cleanliness", "grab_tools", "door_open")
    memory.learn("Check whether the area is clean, then grab the tools.",
                 sequence(action("check_cleanliness"), action("grab_tools")), skills)
    got = memory.match("Check if the door is open, then grab the tools.",
                       memory.extend_skills(skills))
    assert got == sequence(action("door_open"), action("grab_tools"))


def test_a_clause_shape_whose_teachings_all_disagree_reads_its_clauses_in_order(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("grab_parts", "request_help", "assembly", "check_quality")
    memory.learn("Grab the parts and request help.",
                 fallback(action("grab_parts"), action("request_help")), skills)
    known = memory.extend_skills(skills)
    assert memory.match("Assemble the parts and check the quality.", known) == fallback(
        action("assembly"), action("check_quality"))  # one teaching: its shape stands
    memory.learn("Assemble the parts and check the quality.",
                 parallel(action("assembly"), action("check_quality")), skills)
    found = memory.explain("Grab the parts and check the quality.", memory.extend_skills(skills))
    assert found is not None
    assert found.tree == sequence(action("grab_parts"), action("check_quality"))
    for _ in range(2):  # the plain reading stood twice: now it is the shape's majority
        memory.confirm(found)
    rule = memory._best(memory.rules, "clauses", "P & P")
    assert rule is not None and rule.tree == {"type": "sequence", "children": ["$p0", "$p1"]}


def test_an_imperative_no_rule_matches_is_read_clause_by_clause_before_the_parser(encoder):
    from diagbt_tui.bench.protocols import Pipeline

    skills = _skills("grab_parts", "request_help", "assembly")
    pipeline = Pipeline(skills, RuleMemory(encoder=encoder), encoder)
    tree, source = pipeline.answer("Grab the parts, assemble them, then ask for help.")
    assert source == "fallback"
    assert tree == sequence(action("grab_parts"), action("assembly"), action("request_help"))
    # an explicit description or a task goal still goes to the parser first
    assert not pipeline.memory.is_imperative(
        "Create a sequence node with child nodes grab_parts and assembly.", skills)
    assert not pipeline.memory.is_imperative("Perform the task: assemble a chair.", skills)


def test_a_node_said_to_go_under_a_named_leaf_is_left_out(encoder):
    memory = RuleMemory(encoder=encoder)
    memory.learn("Create a selector node with child nodes a_a and b_b.",
                 fallback(action("a_a"), action("b_b")))
    under = ("Create a selector node with child nodes c_c and d_d, then add e_e as a child "
             "node of d_d.")
    assert memory.match(under, []) == fallback(action("c_c"), action("d_d"))
    which = "Generate a selector node, with child nodes c_c and d_d(which has child node e_e)."
    assert memory.fallback(which, []) == fallback(action("c_c"), action("d_d"))
    alone = memory.fallback("Create an a_a node with b_b as the child node.", [])
    assert alone is not None and [leaf.name for leaf in alone.leaves()] == ["a_a"]


def test_the_one_controller_a_sentence_names_anywhere_runs_its_steps(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("check_parts", "grab_parts", "move_parts")
    got = memory.fallback("Check the parts, and use the parallel node to grab the parts and "
                          "move the parts.", skills)
    assert got is not None and got.type is parallel(action("a_a"), action("b_b")).type
    assert len(got.children) == 3


# --- clauses taught without a step --------------------------------------------------------


def test_a_clause_like_ones_taught_without_a_step_is_left_out(encoder, tmp_path):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("interrupt_assembly", "envs_safety", "request_help", "grab_parts")
    memory.learn("Interrupt the assembly if there is any danger.",
                 action("interrupt_assembly"), skills)
    text = "Request help and grab the parts if there is danger."
    got = memory.fallback(text, memory.extend_skills(skills))
    assert got == sequence(action("request_help"), action("grab_parts"))
    memory.save(tmp_path / "rules.yaml")  # what was learned survives a restart
    again = RuleMemory.load(tmp_path / "rules.yaml", encoder)
    assert again.fallback(text, again.extend_skills(skills)) == got


def test_a_clause_like_ones_taught_with_a_step_is_kept(encoder):
    memory = RuleMemory(encoder=encoder)
    skills = _skills("interrupt_assembly", "envs_safety", "request_help", "grab_parts")
    memory.learn("Interrupt the assembly if there is any danger.",
                 action("interrupt_assembly"), skills)
    for _ in range(2):  # two teachings that kept a step for the danger outvote one
        memory.learn("Interrupt the assembly if there is danger.",
                     fallback(action("envs_safety"), action("interrupt_assembly")), skills)
    got = memory.fallback("Request help and grab the parts if there is danger.",
                          memory.extend_skills(skills))
    assert got is not None and "envs_safety" in {leaf.name for leaf in got.leaves()}

"""The user's answer to the question the robot asked (the session's half for it).

`_answer` hands the words to the reader of the pending question's kind: which one, an
unknown word's meaning, put down or search, a misspelled verb, an offer to learn, a
lesson's next step, a failed taught skill to teach anew. Any of them may instead be a
new instruction ("go to the kitchen"): the question is dropped and that is done.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node, NodeType, action, sequence
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.asking import NOT_A_VERB
from diagbt_tui.dialogue.disambiguator import Disambiguator
from diagbt_tui.dialogue.editing import left_to_do, prune
from diagbt_tui.dialogue.pending import Pending, option_word, yes_no
from diagbt_tui.dialogue.phrases import Phrases, join_words, normalise
from diagbt_tui.dialogue.reply import Reply
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import Teacher, mentions, you_form
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.merger import EditOp


class PendingAnswers:
    """Answers to the robot's questions; `Session` provides the state and the helpers
    declared here (declared for the type checker only, so no stand-in shadows the real one)."""

    disambiguator: Disambiguator
    entities: list[Entity]
    pending: Pending | None
    phrases: Phrases
    speaker: PlanSpeaker
    teacher: Teacher

    if TYPE_CHECKING:
        def facts(self) -> dict[str, Any]:
            raise NotImplementedError

        def _say(self, text: str) -> list[Reply]:
            raise NotImplementedError

        def _dispatch(self, said: str) -> list[Reply]:
            raise NotImplementedError

        def _new_task(self, text: str,
                      answered: set[tuple[str, str]] | None = None) -> list[Reply]:
            raise NotImplementedError

        def _plan(self, tree: Node, request: str,
                  answered: set[tuple[str, str]]) -> list[Reply]:
            raise NotImplementedError

        def _start(self, tree: Node, done: Sequence[str] = ()) -> Reply | None:
            raise NotImplementedError

        def _name_of(self, entity_id: str) -> str:
            raise NotImplementedError

        def _understand(self, text: str, resolved: Mapping[str, str] | None = None) -> Any:
            raise NotImplementedError

        def _build_understander(self) -> None:
            raise NotImplementedError

        def _forget_answer(self, pending: Pending, text: str) -> list[Reply]:
            raise NotImplementedError

        def _verbs(self) -> set[str]:
            raise NotImplementedError

        def _offer_to_learn(self, request: str, clause: str) -> list[Reply]:
            raise NotImplementedError

        def _ask_unknown_entity(self, request: str, about: str, options: Sequence[str],
                                arg_type: str = "") -> list[Reply]:
            raise NotImplementedError

        def _rooms_in_order(self, said_in: str = "") -> list[str]:
            raise NotImplementedError

    def _is_instruction(self, text: str) -> bool:
        """Whether an answer is rather a new instruction (it reads as a whole tree)."""
        words = normalise(text).split()
        if not words or words[0] in NOT_A_VERB:
            return False
        if len(words) < 3:  # "charge", "say hello": only if it starts with a skill's verb
            return words[0] in self._verbs() and self._understand(text).kind == "tree"
        return bool(self._understand(text).kind in ("tree", "question", "unknown"))

    def _is_whole_task(self, text: str) -> bool:
        """An answer that starts with a verb and is understood on its own as a task: the
        user moved on ("pick the red one" still answers: alone it asks which one)."""
        words = normalise(text).split()
        return (len(words) >= 3 and words[0] in self._verbs()
                and self._understand(text).kind == "tree")

    def _respell_answer(self, pending: Pending, text: str) -> list[Reply]:
        """"Did you mean 'switch on the tv'?": yes does that, no offers to learn the words
        as said, a new instruction is done instead."""
        if self.phrases.starts_with_word("yes", text):
            return self._take_as_new_task(pending.about)
        if self.phrases.starts_with_word("no", text):
            return self._offer_to_learn(pending.request, pending.options[0])
        if self._is_instruction(text):
            return self._take_as_new_task(text)
        return [yes_no(self.phrases.say("yes_no"))]

    def _take_as_new_task(self, text: str) -> list[Reply]:
        """Not an answer but a new instruction: drop the question and do that instead."""
        self.pending = None
        return self._dispatch(text)

    def _answer(self, text: str) -> list[Reply]:
        pending = self.pending
        assert pending is not None
        if pending.kind in ("conflict", "offer_teach", "relearn", "respell",
                            "forget"):  # 1. yes 2. no
            text = option_word(text)
        if pending.kind == "forget":
            return self._forget_answer(pending, text)
        if pending.kind == "respell":
            return self._respell_answer(pending, text)
        if pending.kind == "relearn":
            return self._relearn_answer(pending, text)
        if pending.kind == "teach":
            return self._teach_answer(text)
        if pending.kind == "which":
            return self._which_answer(pending, text)
        if pending.kind == "unknown_entity":
            return self._unknown_entity_answer(pending, text)
        if pending.kind == "offer_teach":
            return self._offer_answer(pending, text)
        return self._conflict_answer(pending, text)

    def _which_answer(self, pending: Pending, text: str) -> list[Reply]:
        if self._is_whole_task(text):  # "go to the kitchen", not "the kitchen one"
            return self._take_as_new_task(text)
        choice = resolve.choose(text, pending.options, self.entities, self.facts(),
                                self.phrases)
        if choice is None and self._is_instruction(text):
            return self._take_as_new_task(text)
        if choice is None:
            labels = [self.speaker.the(o) for o in pending.options]
            return [Reply("question", self.phrases.say("which_again", choices=join_words(
                labels, "or")), tuple(labels), pending.options)]
        self.pending = None
        return self._dispatch(resolve.substitute(pending.request, pending.about,
                                                 self._name_of(choice)))

    def _unknown_entity_answer(self, pending: Pending, text: str) -> list[Reply]:
        if self.phrases.starts_with_word("no", text) and not resolve.choose(
                text, pending.options, self.entities, self.facts(), self.phrases, strict=True):
            self.pending = None
            rest = resolve.drop_clause(pending.request, pending.about)
            if not rest:
                return [Reply("info", self.phrases.say("nothing_left"))]
            return [Reply("info", self.phrases.say("dropped_step"))] + self._new_task(rest)
        if self.phrases.is_word("yes", text) and pending.options:
            choice: str | None = pending.options[0]
        else:
            choice = resolve.choose(text, pending.options, self.entities, self.facts(),
                                    self.phrases)
            if choice is None and self._is_instruction(text):
                return self._take_as_new_task(text)
            if choice is None:
                found = mentions(text, self.entities)
                choice = found[0][2].id if found else None
        if choice is None:
            return self._ask_unknown_entity(pending.request, pending.about, pending.options)
        self.pending = None
        return self._dispatch(resolve.substitute(pending.request, pending.about,
                                                 self._name_of(choice)))

    def _offer_answer(self, pending: Pending, text: str) -> list[Reply]:
        """"Shall I learn it?": yes teaches, no leaves that step out (the rest of the request
        is done), a new instruction is done instead;
        anything else ("maybe") asks again rather than being a thing to learn."""
        if self.phrases.starts_with_word("yes", text):
            self.pending = Pending("teach", pending.request)
            reply = self.teacher.start(pending.request, pending.about)
            return [Reply("question", reply.text)]
        if self.phrases.starts_with_word("no", text):  # the rest of the request is done
            self.pending = None
            said = [Reply("info", self.phrases.say("wont_then", what=you_form(pending.about)))]
            rest = resolve.drop_clause(pending.request, pending.about)
            return said + self._new_task(rest) if rest else said
        if self._is_instruction(text):
            return self._take_as_new_task(text)
        return [yes_no(self.phrases.say("yes_no"))]

    def _relearn_answer(self, pending: Pending, text: str) -> list[Reply]:
        """After a taught skill failed: "yes" teaches it anew (a new version of the same
        skill), "no" leaves it, anything else is the next instruction."""
        if self.phrases.starts_with_word("yes", text):
            self.pending = Pending("teach", pending.request, tree=pending.tree,
                                   done=pending.done)
            reply = self.teacher.start(pending.request, pending.request, replace=pending.about)
            return [Reply("question", reply.text)]
        self.pending = None
        if self.phrases.starts_with_word("no", text):
            return [Reply("info", self.phrases.say("relearn_declined"))]
        return self._say(text)

    def _conflict_answer(self, pending: Pending, text: str) -> list[Reply]:
        conflict, tree = pending.conflict, pending.tree
        assert conflict is not None and tree is not None
        yes = self.phrases.starts_with_word("yes", text)
        no = self.phrases.starts_with_word("no", text)
        if not (yes or no) and self._is_instruction(text):
            return self._take_as_new_task(text)
        if not (yes or no):
            return [yes_no(self.phrases.say("yes_no"))]
        self.pending = None
        answered = pending.answered | {(conflict.kind, conflict.subject)}
        node = _get(tree, conflict.node_id)
        if no:
            what = self.speaker.step(node)
            new = prune(tree, conflict.node_id)
            said = [Reply("info", self.phrases.say("wont_then", what=what))]
            if new is None:
                return said
            return said + self._plan(new, pending.request, answered)
        fill = (self.disambiguator.fill_step(conflict.subject)
                if conflict.kind == "empty_vessel" else None)
        if conflict.kind == "holding_other":
            spot = self._spot_at(tree, conflict.node_id)
            before = [action("place", object=conflict.held, target=spot)]
        elif fill is not None:
            before = [fill]
        else:
            before = [self.disambiguator.search_plan(
                conflict.subject, self._rooms_in_order(said_in=pending.request))]
        new_tree = _replace(tree, conflict.node_id, sequence(*before, node))
        return self._plan(new_tree, pending.request, answered)

    def _spot_at(self, tree: Node, node_id: str) -> str:
        """Where the robot is when the plan reaches `node_id`: after the top steps before
        it ("get the keys and the remote" puts the keys down where it picked them up; it
        drove back to where it stood when asked)."""
        top = node_id.split(".")[1:2]
        if tree.type is NodeType.SEQUENCE and top and top[0].isdigit():
            return self.disambiguator.after(tree.children[:int(top[0])])[1]
        return self.disambiguator.put_down_spot()

    def _teach_answer(self, text: str) -> list[Reply]:
        pending = self.pending
        if self._teach_asks_yes_no():  # "Is that right?" 1. yes 2. no
            text = option_word(text)
        reply = self.teacher.answer(text)
        if reply.kind == "question":
            return [yes_no(reply.text) if self._teach_asks_yes_no()
                    else Reply("question", reply.text)]
        self.pending = None
        if reply.kind == "cancelled" or reply.run is None:
            return [Reply("info", reply.text)]
        self._build_understander()
        if pending is not None and pending.tree is not None:  # taught anew after it failed
            return [Reply("confirm", reply.text)] + self._carry_on(
                pending.tree, pending.done, reply.run)
        return [Reply("confirm", reply.text)] + self._new_task(reply.run)

    def _teach_asks_yes_no(self) -> bool:
        """Whether the lesson waits for a yes or no (the read-back, "sounds like ...")."""
        return self.teacher.active and self.teacher.lesson.state in ("confirm", "similar")

    def _carry_on(self, tree: Node, done: tuple[str, ...], request: str) -> list[Reply]:
        """Run the plan a relearned skill failed in again, from that skill's step (the
        steps before it stay done; the skill is expanded anew, so its new version runs);
        if that plan no longer loads, the relearned `request` alone."""
        if self._start(tree, done) is not None:
            return self._new_task(request)
        rest = left_to_do(tree, done)
        return [Reply("tree", self.phrases.say("will_do", plan=self.speaker.plan(rest)),
                      tree=tree)]


def _get(tree: Node, node_id: str) -> Node:
    from diagbt_tui.bt.spec import get_node

    return get_node(tree, node_id)


def _replace(tree: Node, node_id: str, new: Node) -> Node:
    from diagbt_tui.language.merger import apply_op

    return apply_op(tree, EditOp("replace", node_id, new))

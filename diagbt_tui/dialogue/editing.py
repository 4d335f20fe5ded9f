"""Edits of the running plan from what the user says next: `LiveEdits`.

`language.merger` classifies a follow-up and computes the edit as ops over the spec;
`LiveEdits.edit` decides where it goes (the current step, the step that searches, the
end), brings in the new piece (understood, repaired, guarded) and applies it through
`PlanChanges`, so everything else keeps its state:

    edits.edit(merger.classify("then say hello"))   # "OK, then I'll say hello."
"""

from __future__ import annotations

from collections.abc import Sequence

from diagbt_tui.bt.spec import ArgValue, Node, NodeType, get_node, iter_nodes, sequence
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.again import Again
from diagbt_tui.dialogue.answered import ALL_ANSWERED
from diagbt_tui.dialogue.asking_the_user import Asker
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import ConflictKind, Disambiguator
from diagbt_tui.dialogue.dropping import removal, steps_about
from diagbt_tui.dialogue.habits import Guards, HabitTalk
from diagbt_tui.dialogue.phrases import Phrases, name_of, normalise
from diagbt_tui.dialogue.plan_changes import PlanChanges
from diagbt_tui.dialogue.plan_steps import leaves_before, steps_of
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.turns import Turns
from diagbt_tui.dialogue.undoing import Stops
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.dialogue.world_access import DialogueWorld, doors_on_way
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.merger import Edit, EditOp, MergeMatch, Merger, _changed_ids, apply_ops
from diagbt_tui.language.understand import Understanding
from diagbt_tui.memory.semantics import Meanings

EDIT_KINDS = frozenset({"append", "insert", "contrast", "parallel", "correct", "instead"})


class LiveEdits:
    """A follow-up applied to the plan of `conversation` while (or after) it runs."""

    def __init__(self, conversation: Conversation, world: DialogueWorld,
                 entities: Sequence[Entity], *, runner: PlanRunner, changes: PlanChanges,
                 stops: Stops, again: Again, habit_talk: HabitTalk, guards: Guards,
                 reader: SkillReader, asker: Asker, turns: Turns, merger: Merger,
                 phrases: Phrases, speaker: PlanSpeaker, disambiguator: Disambiguator,
                 meanings: Meanings) -> None:
        self.conversation = conversation
        self.plan = conversation.plan
        self.world = world
        self.entities = list(entities)
        self.names = {e.id: e.name for e in self.entities}
        self.runner, self.changes, self.stops, self.again = runner, changes, stops, again
        self.habit_talk, self.guards, self.reader, self.asker = habit_talk, guards, reader, asker
        self.turns, self.merger, self.phrases, self.speaker = turns, merger, phrases, speaker
        self.disambiguator, self.meanings = disambiguator, meanings

    def _the(self, entity_id: str) -> str:
        return name_of(self.names, entity_id)

    def _doors_on_way(self, target: str) -> list[str]:
        return doors_on_way(self.world, target)

    def edit(self, match: MergeMatch) -> list[Reply] | None:
        """Apply an edit; None when the sentence should be read as a new task instead."""
        kind = match.kind
        if kind == "cancel":
            return self.stops.cancel()
        if kind == "pause":  # "wait!" while it drives; idle, a wait asked for
            return self.stops.cancel("paused") if self.runner.busy else None
        if kind == "stay":  # "stay there": stopped where it is, or already staying
            return self.stops.cancel("staying") if self.runner.busy else [
                Reply(ReplyKind.INFO, self.phrases.say("staying"))]
        if kind == "undo":
            return self.stops.undo()
        if kind == "resume":
            return self.stops.carry_on_after_stop()
        if kind == "again":
            return self.again.again()
        if kind == "drop":
            return self._drop(match.rest)
        if kind == "habit" and match.rule.habit:
            return self.habit_talk.switch_on(match.rule.habit, say=True)
        if kind == "habit_off" and match.rule.habit:
            return self.habit_talk.switch_off(match.rule.habit)
        if kind == "contrast" and not self.runner.busy and self.reader.understand(
                match.text).kind in ("unknown", "error"):
            # "if you can't find it, tell me" with no search running: nothing to change
            # (as a task of its own it would teach "you can not find it")
            return [Reply(ReplyKind.INFO, self.phrases.say("edit_nothing_running"))]
        if kind not in EDIT_KINDS or self.runner.running is None or self.plan.tree is None:
            return None
        if kind == "instead":
            return self._instead(match.rest)
        if kind == "correct":
            return self._correct(match.rest) if self.runner.busy else self._correct_idle(match.rest)
        if not self.runner.busy:  # nothing runs to go after, before or alongside: just do it
            if kind == "parallel" and self.reader.understand(match.text).kind != "tree":
                return self.turns.new_task(match.rest)  # "say hello while you drive", done driving
            return self._idle_edit(match.rest) if kind in ("append", "insert") else None
        new = self._edit_piece(match)
        if isinstance(new, list):
            return new
        current = self.changes.current_step()
        if kind == "append":
            edit = self.merger.append(self.plan.tree, new)
            key = "edit_append"
        elif kind == "insert":
            edit = self._insert_edit(current, new)
            key = "edit_insert"
        elif kind == "contrast":
            edit = self.merger.contrast(self.plan.tree, self.changes.searching_step(current), new)
            key = "edit_contrast"
        else:
            edit = self.merger.parallel(self.plan.tree, current, new)
            key = "edit_parallel"
        text = self.phrases.say(key, plan=self.speaker.plan(new))
        return self.changes.apply(edit, text)

    def _edit_piece(self, match: MergeMatch) -> Node | list[Reply]:
        """The tree an edit brings ("tell me" in a contrast says that it failed)."""
        rest = match.rest
        if match.kind == "contrast" and normalise(rest) in ("tell me", "let me know", "tell me so"):
            last = self.conversation.last_object
            thing = self.speaker.the(last) if last else "it"
            return self.meanings.says(self.phrases.say("tell_not_found", thing=thing))
        again = self._the_same_for(rest) if match.kind == "append" else None
        understood = self.reader.understand(again or rest)  # "and the keys too": as asked before
        clue = self._plan_clue(understood, match.kind)
        if clue is not None:  # "first open the door": the door of the plan
            understood = self.reader.understand(rest, {str(understood.about): clue})
        if understood.kind != "tree" or understood.tree is None:
            if understood.kind == "question":
                return self.asker.ask_which(match.text, understood)
            return [Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=rest))]
        piece: Node = understood.tree
        self.plan.said += [n for _, n in iter_nodes(piece) if n.is_leaf]
        after = self.plan.tree if match.kind == "append" else None
        checked = self.disambiguator.check(piece, ALL_ANSWERED, after=after)
        if checked.conflict is not None and checked.conflict.kind is ConflictKind.WITH_USER:
            # "then bring me the cup" with the cup handed over: said, not added to fail
            return [Reply(ReplyKind.INFO, self.phrases.say(
                "back_from_user", thing=self.speaker.the(checked.conflict.subject)))]
        if checked.tree is not None and checked.conflict is None:
            piece = checked.tree
        self.reader.remember_objects(piece)
        return self.guards.guard_all(piece)

    def _idle_edit(self, rest: str) -> list[Reply]:
        """"first close the door" once the plan is done: a new task, and "the door" is the
        one door the last plan's way passed or its steps named, when there is one."""
        again = self._the_same_for(rest)
        if again is not None:  # "and the keys too" once it brought the remote
            return self.turns.new_task(again)
        understood = self.reader.understand(rest)
        about = understood.about
        if (understood.kind == "question" and about
                and understood.question_type == "ambiguous"):
            options = set(understood.options)
            fits = [d for d in dict.fromkeys(self.conversation.way_doors) if d in options]
            if len(fits) == 1:
                said = resolve.substitute(rest, about, self._the(fits[0]))
                if said != rest:
                    return self.turns.new_task(said)
        return self.turns.new_task(rest)

    def _the_same_for(self, rest: str) -> str | None:
        """"and the keys too" after "bring me the remote": the last request said of the
        thing named instead of the one of its kind it named; None when `rest` is more than
        a thing, or the request does not name one of that kind in words."""
        if self.plan.tree is None or not self.plan.request:
            return None
        change = resolve.correction(rest, self.plan.tree, (), self.entities)
        if change is None:
            return None
        new = next(e for e in self.entities if e.id == change[1])
        said = self.plan.request
        for start, end, entity in mentions(self.plan.request, self.entities):
            if entity.kind == new.kind and entity.id != new.id:
                said = self.plan.request[:start] + self.names[new.id] + self.plan.request[end:]
                break
        return said if said != self.plan.request else None

    def _plan_clue(self, understood: Understanding, kind: str) -> str | None:
        """Which of the things an edit's words fit the running plan means ("first open
        the door" on the way to the bedroom): the first a step still to run names, else
        the first door on the way to one, else the last any step named; None when
        the words are not ambiguous or the plan gives no clue (then the user is asked).
        An object the plan handles is no clue for a step added after it ("also bring me
        the mug" after the red mug may mean the other one)."""
        if (self.plan.tree is None or understood.kind != "question"
                or understood.question_type != "ambiguous"):
            return None
        options = set(understood.options)
        if kind == "append":
            options -= {e.id for e in self.entities if e.kind == "object"}
        done = set(self.changes.done_ids())
        leaves = [(i, n) for i, n in iter_nodes(self.plan.tree) if n.is_leaf]
        upcoming = [str(v) for i, n in leaves if i not in done for v in n.arg_map.values()]
        on_way = [d for v in upcoming if v in self.names for d in self._doors_on_way(v)]
        named = [str(v) for _, n in reversed(leaves) for v in n.arg_map.values()]
        return next((v for v in upcoming + on_way + named if v in options), None)

    def _insert_edit(self, current: str, new: Node) -> Edit:
        assert self.plan.tree is not None
        parent, _, index = current.rpartition(".")
        if parent and get_node(self.plan.tree, parent).type is NodeType.SEQUENCE:
            ops = [EditOp("insert", parent, step, int(index) + i)
                   for i, step in enumerate(steps_of(new))]
            inverse = [EditOp("remove", f"{parent}.{int(index) + i}")
                       for i in reversed(range(len(ops)))]
            return Edit(apply_ops(self.plan.tree, ops), tuple(ops), tuple(inverse),
                        tuple(_changed_ids(ops)), "insert")
        return self.merger.insert_before(self.plan.tree, current, new)

    def _instead(self, rest: str) -> list[Reply]:
        """"the stove instead", "turn on the stove instead": the plan's thing of that kind
        (or of that step, switch_on(tv)) corrected; else the new instruction instead of
        the plan ("switch on the tv instead" of driving)."""
        assert self.plan.tree is not None
        done = self.changes.done_ids() if self.runner.busy else []
        change = (resolve.correction(rest, self.plan.tree, done, self.entities)
                  or self._same_step_change(rest, done))
        if change is None:
            return self.turns.new_task(rest)
        if self.runner.busy:
            return self._correct(rest, change)
        return self._correct_idle(rest, change) or self.turns.new_task(rest)

    def _same_step_change(self, rest: str, done: Sequence[str]) -> tuple[ArgValue, str] | None:
        """(old, new) when `rest` is one step the plan has with one other argument of the
        same kind: "turn on the stove" against switch_on(tv) gives (tv, stove); the last
        such step. "go to the bedroom" is not a change of go_to(fridge): a room is no
        fridge."""
        assert self.plan.tree is not None
        understood = self.reader.understand(rest)
        if understood.kind != "tree" or understood.tree is None:
            return None
        said = [leaf for leaf in understood.tree.leaves() if leaf.args]
        if len(said) != 1:
            return None
        new = said[0]
        kinds = {e.id: e.kind for e in self.entities}
        for node_id, node in reversed(list(iter_nodes(self.plan.tree))):
            if node_id in done or node.name != new.name or not node.is_leaf:
                continue
            old_args, new_args = node.arg_map, new.arg_map
            changed = [k for k in new_args if old_args.get(k) != new_args[k]]
            if set(old_args) == set(new_args) and len(changed) == 1:
                old, value = old_args[changed[0]], new_args[changed[0]]
                if isinstance(value, str) and kinds.get(value) == kinds.get(str(old)):
                    return old, value
        return None

    def _correct(self, rest: str, change: tuple[ArgValue, str] | None = None) -> list[Reply]:
        assert self.plan.tree is not None
        done = self.changes.done_ids()
        change = change or resolve.correction(rest, self.plan.tree, done, self.entities)
        if change is None:
            return [Reply(ReplyKind.ERROR, self.phrases.say("edit_correct_none", new=rest))]
        old, new = change
        edit = self._repaired(self.merger.correct(self.plan.tree, old, new, done), done)
        if edit.empty:
            return [Reply(ReplyKind.ERROR, self.phrases.say("edit_correct_none", new=rest))]
        text = self.phrases.say("edit_correct", new=self.speaker.the(new),
                                old=self.speaker.the(old))
        return self.changes.apply(edit, text)

    def _correct_idle(self, rest: str, change: tuple[ArgValue, str] | None = None,
                      ) -> list[Reply] | None:
        """"I meant the bedroom" after the task ended: the same request (as edited while it
        ran), corrected, again."""
        assert self.plan.tree is not None
        change = change or resolve.correction(rest, self.plan.tree, (), self.entities)
        if change is None or not self.plan.request:
            return None
        old, new = change
        name = self.names.get(str(old), str(old))
        text = resolve.substitute(self.plan.request, name, self._the(new))
        edited = self.again.edited_plan()
        fixed = None if edited is None else self.merger.correct(edited, old, new).tree
        if text == self.plan.request and fixed == edited:
            return None
        said = self.phrases.say("edit_correct", new=self.speaker.the(new),
                                old=self.speaker.the(old))
        if fixed is not None:  # the plan as edited while it ran, corrected
            return [Reply(ReplyKind.CONFIRM, said)] + self.again.plan_again(fixed, text)
        return [Reply(ReplyKind.CONFIRM, said)] + self.turns.new_task(text)

    def _repaired(self, edit: Edit, done: Sequence[str] = ()) -> Edit:
        """The edit with standard repairs on each node it puts in (a closed door on the way).

        Each node is checked against the state the steps still to run before it leave:
        alone, "pick the blue mug" would get a trip to the mug the step before already
        drives to, and "give the blue mug" a whole second fetch of what is held by then.
        """
        assert self.plan.tree is not None
        ops = []
        for op in edit.ops:
            if op.op == "replace" and op.node is not None and op.node.is_leaf:
                self.plan.said.append(op.node)
                before = leaves_before(edit.tree, op.node_id, set(done))
                checked = self.disambiguator.check(op.node, ALL_ANSWERED, after=before)
                if checked.tree is not None and checked.tree != op.node:
                    op = EditOp("replace", op.node_id, checked.tree)
            ops.append(op)
        return Edit(apply_ops(self.plan.tree, ops), tuple(ops), edit.inverse,
                    tuple(_changed_ids(ops)), edit.kind)

    def _drop(self, rest: str) -> list[Reply]:
        """"never mind the cup": the steps still to run about the cup go (undo brings
        them back); with nothing else left to do, the task stops."""
        if not self.runner.busy or self.plan.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("drop_idle"))]
        things = {e.id for _, _, e in mentions(rest, self.entities)}
        ids = steps_about(self.plan.tree, things, set(self.changes.done_ids()),
                          self.meanings.drives(), self.guards.is_guard)
        if not ids:
            return [Reply(ReplyKind.INFO, self.phrases.say("drop_none", thing=rest))]
        plan = self.speaker.plan(sequence(*[get_node(self.plan.tree, i) for i in ids]))
        edit = removal(self.plan.tree, ids)
        if edit is None:  # the whole plan was about it: stop ("undo" carries on)
            self.stops.cancel()
            return [Reply(ReplyKind.CONFIRM, self.phrases.say("drop_all", plan=plan))]
        return self.changes.apply(edit, self.phrases.say("edit_drop", plan=plan))

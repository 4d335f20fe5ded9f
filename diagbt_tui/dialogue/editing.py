"""Edits of the running tree from what the user says next (the session's half for them).

`language.merger` classifies a follow-up and computes the edit as ops over the spec;
this mixin decides where an edit goes (the current step, the step that searches, the
end), brings in the new piece (understood, repaired, guarded), applies the ops to the
running tree so everything else keeps its state, records the inverse for undo, and
answers with one line. Habits (standing conditions) and "stop" live here too.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.edit import prune
from diagbt_tui.bt.engine import Engine, RunningTree
from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, id_order, iter_nodes, sequence
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.answered import ALL_ANSWERED
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import ConflictKind
from diagbt_tui.dialogue.explain import Why
from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.merger import Edit, EditOp, MergeMatch, Merger
from diagbt_tui.memory.semantics import Meanings

if TYPE_CHECKING:
    from diagbt_tui.dialogue.disambiguator import Disambiguator

EDIT_KINDS = frozenset({"append", "insert", "contrast", "parallel", "correct", "instead"})


@dataclass
class Undo:
    """How to take back one edit: its inverse ops, the habit it switched, or the stop.

    A stop cannot be taken back by ops (halting resets the whole tree), so it keeps the
    tree it halted and the ids of the steps that had finished: undo runs the rest.
    """

    what: str
    inverse: tuple[EditOp, ...] = ()
    habit: str | None = None
    habit_was_on: bool = False
    halted: RunningTree | None = None
    done: tuple[str, ...] = ()


class LiveEdits:
    """The session's edits; `Session` provides the state and the helpers declared here."""

    conversation: Conversation
    merger: Merger
    engine: Engine
    phrases: Phrases
    speaker: PlanSpeaker
    disambiguator: Disambiguator
    meanings: Meanings
    entities: list[Entity]
    names: dict[str, str]
    tree: Node | None
    running: RunningTree | None
    habits: list[str]
    explain: list[Why]
    last_edit_ids: tuple[str, ...]
    _undo: list[Undo]
    _snapshot: Snapshot | None
    _reported: bool
    _heard: str
    _request: str
    _planned: Node | None
    _again_from: Node | None
    _said: list[Node]
    _understood: tuple[Node | None, list[Any]]

    @property
    def busy(self) -> bool:
        raise NotImplementedError

    def snapshot(self) -> Snapshot | None:
        raise NotImplementedError

    def _understand(self, text: str, resolved: Mapping[str, str] | None = None,
                    context: Any = None) -> Any:
        raise NotImplementedError

    def _ask_which(self, request: str, understood: Any) -> list[Reply]:
        raise NotImplementedError

    def _new_task(self, text: str, answered: set[tuple[str, str]] | None = None) -> list[Reply]:
        raise NotImplementedError

    def _plan(self, tree: Node, request: str, answered: set[tuple[str, str]]) -> list[Reply]:
        raise NotImplementedError

    def _remember_objects(self, tree: Node) -> None:
        raise NotImplementedError

    def _guard_all(self, tree: Node, done: Sequence[str] = ()) -> Node:
        raise NotImplementedError

    def _is_guard(self, node: Node) -> bool:
        raise NotImplementedError

    def _name_of(self, entity_id: str) -> str:
        raise NotImplementedError

    def _doors_on_way(self, target: str) -> list[str]:
        raise NotImplementedError

    def _edit(self, match: MergeMatch) -> list[Reply] | None:
        """Apply an edit; None when the sentence should be read as a new task instead."""
        kind = match.kind
        if kind == "cancel":
            return self._cancel()
        if kind == "pause":  # "wait!" while it drives; idle, a wait asked for
            return self._cancel("paused") if self.busy else None
        if kind == "stay":  # "stay there": stopped where it is, or already staying
            return self._cancel("staying") if self.busy else [
                Reply(ReplyKind.INFO, self.phrases.say("staying"))]
        if kind == "undo":
            return self._do_undo()
        if kind == "resume":
            return self._carry_on_after_stop()
        if kind == "again":
            return self._again()
        if kind == "drop":
            return self._drop(match.rest)
        if kind == "habit" and match.rule.habit:
            return self._habit_on(match.rule.habit, say=True)
        if kind == "habit_off" and match.rule.habit:
            return self._habit_off(match.rule.habit)
        if kind == "contrast" and not self.busy and self._understand(match.text).kind in (
                "unknown", "error"):
            # "if you can't find it, tell me" with no search running: nothing to change
            # (as a task of its own it would teach "you can not find it")
            return [Reply(ReplyKind.INFO, self.phrases.say("edit_nothing_running"))]
        if kind not in EDIT_KINDS or self.running is None or self.tree is None:
            return None
        if kind == "instead":
            return self._instead(match.rest)
        if kind == "correct":
            return self._correct(match.rest) if self.busy else self._correct_idle(match.rest)
        if not self.busy:  # nothing runs to go after, before or alongside: just do it
            if kind == "parallel" and self._understand(match.text).kind != "tree":
                return self._new_task(match.rest)  # "say hello while you drive", done driving
            return self._idle_edit(match.rest) if kind in ("append", "insert") else None
        new = self._edit_piece(match)
        if isinstance(new, list):
            return new
        current = self._current_step()
        if kind == "append":
            edit = self.merger.append(self.tree, new)
            key = "edit_append"
        elif kind == "insert":
            edit = self._insert_edit(current, new)
            key = "edit_insert"
        elif kind == "contrast":
            edit = self.merger.contrast(self.tree, self._searching_step(current), new)
            key = "edit_contrast"
        else:
            edit = self.merger.parallel(self.tree, current, new)
            key = "edit_parallel"
        text = self.phrases.say(key, plan=self.speaker.plan(new))
        return self._apply(edit, text)

    def _edit_piece(self, match: MergeMatch) -> Node | list[Reply]:
        """The tree an edit brings ("tell me" in a contrast says that it failed)."""
        rest = match.rest
        if match.kind == "contrast" and normalise(rest) in ("tell me", "let me know", "tell me so"):
            last = self.conversation.last_object
            thing = self.speaker.the(last) if last else "it"
            return self.meanings.says(self.phrases.say("tell_not_found", thing=thing))
        again = self._the_same_for(rest) if match.kind == "append" else None
        understood = self._understand(again or rest)  # "and the keys too": as asked before
        clue = self._plan_clue(understood, match.kind)
        if clue is not None:  # "first open the door": the door of the plan
            understood = self._understand(rest, {str(understood.about): clue})
        if understood.kind != "tree" or understood.tree is None:
            if understood.kind == "question":
                return self._ask_which(match.text, understood)
            return [Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=rest))]
        piece: Node = understood.tree
        self._said += [n for _, n in iter_nodes(piece) if n.is_leaf]
        after = self.tree if match.kind == "append" else None
        checked = self.disambiguator.check(piece, ALL_ANSWERED, after=after)
        if checked.conflict is not None and checked.conflict.kind is ConflictKind.WITH_USER:
            # "then bring me the cup" with the cup handed over: said, not added to fail
            return [Reply(ReplyKind.INFO, self.phrases.say(
                "back_from_user", thing=self.speaker.the(checked.conflict.subject)))]
        if checked.tree is not None and checked.conflict is None:
            piece = checked.tree
        self._remember_objects(piece)
        return self._guard_all(piece)

    def _idle_edit(self, rest: str) -> list[Reply]:
        """"first close the door" once the plan is done: a new task, and "the door" is the
        one door the last plan's way passed or its steps named (it asked which of four)."""
        again = self._the_same_for(rest)
        if again is not None:  # "and the keys too" once it brought the remote
            return self._new_task(again)
        understood = self._understand(rest)
        about = str(getattr(understood, "about", "") or "")
        if (understood.kind == "question" and about
                and getattr(understood, "question_type", "") == "ambiguous"):
            options = set(getattr(understood, "options", ()) or ())
            fits = [d for d in dict.fromkeys(self.conversation.way_doors) if d in options]
            if len(fits) == 1:
                said = resolve.substitute(rest, about, self._name_of(fits[0]))
                if said != rest:
                    return self._new_task(said)
        return self._new_task(rest)

    def _the_same_for(self, rest: str) -> str | None:
        """"and the keys too" after "bring me the remote": the last request said of the
        thing named instead of the one of its kind it named; None when `rest` is more than
        a thing, or the request does not name one of that kind in words."""
        from diagbt_tui.dialogue.teacher import mentions

        if self.tree is None or not self._request:
            return None
        change = resolve.correction(rest, self.tree, (), self.entities)
        if change is None:
            return None
        new = next(e for e in self.entities if e.id == change[1])
        said = self._request
        for start, end, entity in mentions(self._request, self.entities):
            if entity.kind == new.kind and entity.id != new.id:
                said = self._request[:start] + self.names[new.id] + self._request[end:]
                break
        return said if said != self._request else None

    def _plan_clue(self, understood: Any, kind: str) -> str | None:
        """Which of the things an edit's words fit the running plan means ("first open
        the door" on the way to the bedroom): the first a step still to run names, else
        the first door on the way to one, else the last any step named; None when
        the words are not ambiguous or the plan gives no clue (then the user is asked).
        An object the plan handles is no clue for a step added after it ("also bring me
        the mug" after the red mug may mean the other one)."""
        if (self.tree is None or understood.kind != "question"
                or getattr(understood, "question_type", "") != "ambiguous"):
            return None
        options = set(getattr(understood, "options", ()) or ())
        if kind == "append":
            options -= {e.id for e in self.entities if e.kind == "object"}
        done = set(self._done_ids())
        leaves = [(i, n) for i, n in iter_nodes(self.tree) if n.is_leaf]
        upcoming = [str(v) for i, n in leaves if i not in done for v in n.arg_map.values()]
        on_way = [d for v in upcoming if v in self.names for d in self._doors_on_way(v)]
        named = [str(v) for _, n in reversed(leaves) for v in n.arg_map.values()]
        return next((v for v in upcoming + on_way + named if v in options), None)

    def _insert_edit(self, current: str, new: Node) -> Edit:
        assert self.tree is not None
        parent, _, index = current.rpartition(".")
        if parent and _get(self.tree, parent).type is NodeType.SEQUENCE:
            ops = [EditOp("insert", parent, step, int(index) + i)
                   for i, step in enumerate(_steps(new))]
            inverse = [EditOp("remove", f"{parent}.{int(index) + i}")
                       for i in reversed(range(len(ops)))]
            from diagbt_tui.language.merger import _changed_ids, apply_ops

            return Edit(apply_ops(self.tree, ops), tuple(ops), tuple(inverse),
                        tuple(_changed_ids(ops)), "insert")
        return self.merger.insert_before(self.tree, current, new)

    def _instead(self, rest: str) -> list[Reply]:
        """"the stove instead", "turn on the stove instead": the plan's thing of that kind
        (or of that step, switch_on(tv)) corrected; else the new instruction instead of
        the plan ("switch on the tv instead" of driving)."""
        assert self.tree is not None
        done = self._done_ids() if self.busy else []
        change = (resolve.correction(rest, self.tree, done, self.entities)
                  or self._same_step_change(rest, done))
        if change is None:
            return self._new_task(rest)
        if self.busy:
            return self._correct(rest, change)
        return self._correct_idle(rest, change) or self._new_task(rest)

    def _same_step_change(self, rest: str, done: Sequence[str]) -> tuple[ArgValue, str] | None:
        """(old, new) when `rest` is one step the plan has with one other argument of the
        same kind: "turn on the stove" against switch_on(tv) gives (tv, stove); the last
        such step. "go to the bedroom" is not a change of go_to(fridge): a room is no
        fridge."""
        assert self.tree is not None
        understood = self._understand(rest)
        if understood.kind != "tree" or understood.tree is None:
            return None
        said = [leaf for leaf in understood.tree.leaves() if leaf.args]
        if len(said) != 1:
            return None
        new = said[0]
        kinds = {e.id: e.kind for e in self.entities}
        for node_id, node in reversed(list(iter_nodes(self.tree))):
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
        assert self.tree is not None
        done = self._done_ids()
        change = change or resolve.correction(rest, self.tree, done, self.entities)
        if change is None:
            return [Reply(ReplyKind.ERROR, self.phrases.say("edit_correct_none", new=rest))]
        old, new = change
        edit = self._repaired(self.merger.correct(self.tree, old, new, done), done)
        if edit.empty:
            return [Reply(ReplyKind.ERROR, self.phrases.say("edit_correct_none", new=rest))]
        text = self.phrases.say("edit_correct", new=self.speaker.the(new),
                                old=self.speaker.the(old))
        return self._apply(edit, text)

    def _correct_idle(self, rest: str, change: tuple[ArgValue, str] | None = None,
                      ) -> list[Reply] | None:
        """"I meant the bedroom" after the task ended: the same request (as edited while it
        ran), corrected, again."""
        assert self.tree is not None
        change = change or resolve.correction(rest, self.tree, (), self.entities)
        if change is None or not self._request:
            return None
        old, new = change
        name = self.names.get(str(old), str(old))
        text = resolve.substitute(self._request, name, self._name_of(new))
        edited = self._edited_plan()
        fixed = None if edited is None else self.merger.correct(edited, old, new).tree
        if text == self._request and fixed == edited:
            return None
        said = self.phrases.say("edit_correct", new=self.speaker.the(new),
                                old=self.speaker.the(old))
        if fixed is not None:  # the plan as edited while it ran, corrected
            return [Reply(ReplyKind.CONFIRM, said)] + self._plan_again(fixed, text)
        return [Reply(ReplyKind.CONFIRM, said)] + self._new_task(text)

    def _repaired(self, edit: Edit, done: Sequence[str] = ()) -> Edit:
        """The edit with standard repairs on each node it puts in (a closed door on the way).

        Each node is checked against the state the steps still to run before it leave:
        alone, "pick the blue mug" would get a trip to the mug the step before already
        drives to, and "give the blue mug" a whole second fetch of what is held by then.
        """
        from diagbt_tui.language.merger import _changed_ids, apply_ops

        assert self.tree is not None
        ops = []
        for op in edit.ops:
            if op.op == "replace" and op.node is not None and op.node.is_leaf:
                self._said.append(op.node)
                before = _leaves_before(edit.tree, op.node_id, set(done))
                checked = self.disambiguator.check(op.node, ALL_ANSWERED, after=before)
                if checked.tree is not None and checked.tree != op.node:
                    op = EditOp("replace", op.node_id, checked.tree)
            ops.append(op)
        return Edit(apply_ops(self.tree, ops), tuple(ops), edit.inverse,
                    tuple(_changed_ids(ops)), edit.kind)

    def _apply(self, edit: Edit, text: str, record: bool = True) -> list[Reply]:
        """Apply an edit to the running tree (or the idle spec) and remember its inverse."""
        try:
            self._apply_ops(edit.ops)
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_edit", reason=err))]
        self.last_edit_ids = edit.changed
        if self.tree is not None:
            self.explain = self._explain_after_edit(edit, self._heard.strip() or text)
        if record:
            self._undo.append(Undo(text, edit.inverse))
        return [Reply(ReplyKind.CONFIRM, text, tree=self.tree)]

    def _apply_ops(self, ops: Sequence[EditOp]) -> None:
        from diagbt_tui.language.merger import apply_ops

        if self.running is None:
            if self.tree is not None:
                self.tree = apply_ops(self.tree, ops)
            return
        for op in ops:
            if op.op == "replace":
                assert op.node is not None
                self.running.replace(op.node_id, op.node)
            elif op.op == "insert":
                assert op.node is not None and op.index is not None
                self.running.insert(op.node_id, op.index, op.node)
            else:
                self.running.remove(op.node_id)
        self.tree = self.running.spec
        self._snapshot = self.running.snapshot()
        if not self.running.done and self._reported and self.running.status is not Status.INVALID:
            self._reported = False  # a finished task re-opened by the edit

    def _explain_after_edit(self, edit: Edit, said: str) -> list[Why]:
        """Reasons after an edit: the edit's own nodes say which follow-up made them."""
        assert self.tree is not None
        changed = set(edit.changed)
        kept = {w.node_id: w for w in self.explain if w.node_id not in changed}
        out = []
        for node_id, _ in iter_nodes(self.tree):
            if node_id in changed:
                out.append(Why(node_id, said, f"edit: {edit.kind or 'change'}"))
            elif node_id in kept:
                out.append(kept[node_id])
        return out

    def _cancel(self, said: str = "stopped") -> list[Reply]:
        if not self.busy or self.running is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_stop"))]
        done = self._done_steps()
        self.running.halt()
        self._reported = True
        self._snapshot = self.running.snapshot()
        text = self.phrases.say(said)
        self._undo.append(Undo(text, halted=self.running, done=done))
        return [Reply(ReplyKind.CONFIRM, text)]

    def _done_steps(self) -> tuple[str, ...]:
        """The ids of the steps of the running plan that have succeeded (`finished_ids`)."""
        states = self.snapshot()
        if states is None or self.tree is None:
            return ()
        return finished_ids(self.tree, states.by_id())

    def _resume(self, entry: Undo) -> list[Reply]:
        """Undo a stop: run what was left, from the step it halted (done steps stay done)."""
        if entry.halted is not self.running or self.busy or self.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_undo"))]
        rest = left_to_do(self.tree, entry.done)
        tree = self._guard_all(self.tree, entry.done)  # habits said since the stop guard it too
        try:
            running = self.engine.load(tree, done=entry.done)  # the whole plan, finished steps ✔
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_undo", reason=err))]
        self.running, self.tree = running, tree
        self._snapshot = running.snapshot()
        self._reported = False
        self.last_edit_ids = ()
        self._undo.clear()  # what earlier edits undo was before the world moved on
        text = self.phrases.say("resumed", plan=self.speaker.plan(rest))
        return [Reply(ReplyKind.CONFIRM, text, tree=tree)]

    def _carry_on_after_stop(self) -> list[Reply]:
        """"carry on" after "stop" (other words said since, "avoid obstacles", say): the
        halted plan runs on from its step, as "undo" right after the stop does."""
        if self.busy and self.running is not None:
            return [Reply(ReplyKind.INFO, self.phrases.say(
                "still_going", plan=self.speaker.plan(self.running.spec)))]
        stop = next((e for e in reversed(self._undo)
                     if e.halted is not None and e.halted is self.running), None)
        if stop is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_resume"))]
        self._undo.remove(stop)
        return self._resume(stop)

    def _again(self) -> list[Reply]:
        """"try again": the last request planned anew for the world as it is now (with the
        habits said since, "avoid obstacles"); a plan edited while it ran ("also bring me
        the keys") is planned as edited, not as first asked."""
        if not self._request:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_repeat"))]
        edited = self._edited_plan()
        if edited is None:
            return self._new_task(self._request)
        return self._plan_again(edited, self._request)

    def _plan_again(self, tree: Node, request: str) -> list[Reply]:
        """Plan an edited plan `tree` anew for `request`; once it starts, the next "try
        again" plans it too (its request alone would lose the edits again)."""
        running = self.running
        self._understood = (tree, [])
        replies = self._plan(tree, request, set())
        if self.running is not running:
            self._again_from = tree
        return replies

    def _edited_plan(self) -> Node | None:
        """The last plan as edited since its request was planned (habit guards off: the
        habits in force are put back when it is planned); None if it was not edited. Only
        the steps the user asked for: the repairs of its run (opening a door it opened
        since) are planned anew for the world as it is now."""
        if self.tree is None or self._planned is None:
            return self._again_from
        now = self._unguarded(self.tree)
        return only_said(now, self._said) if now != self._planned else self._again_from

    def _unguarded(self, tree: Node) -> Node:
        """`tree` with every habit's guard taken off its calls."""
        for habit in self.merger.habits.values():
            tree = self.merger.unguard(tree, habit).tree
        return tree

    def _drop(self, rest: str) -> list[Reply]:
        """"never mind the cup": the steps still to run about the cup go (undo brings
        them back); with nothing else left to do, the task stops."""
        from diagbt_tui.dialogue.dropping import removal, steps_about
        from diagbt_tui.dialogue.teacher import mentions

        if not self.busy or self.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("drop_idle"))]
        things = {e.id for _, _, e in mentions(rest, self.entities)}
        ids = steps_about(self.tree, things, set(self._done_ids()), self.meanings.drives(),
                          self._is_guard)
        if not ids:
            return [Reply(ReplyKind.INFO, self.phrases.say("drop_none", thing=rest))]
        plan = self.speaker.plan(sequence(*[_get(self.tree, i) for i in ids]))
        edit = removal(self.tree, ids)
        if edit is None:  # the whole plan was about it: stop ("undo" carries on)
            self._cancel()
            return [Reply(ReplyKind.CONFIRM, self.phrases.say("drop_all", plan=plan))]
        return self._apply(edit, self.phrases.say("edit_drop", plan=plan))

    def _do_undo(self) -> list[Reply]:
        if not self._undo:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_undo"))]
        entry = self._undo.pop()
        if entry.halted is not None:
            return self._resume(entry)
        if entry.habit is not None:
            if entry.habit_was_on:
                self.habits.append(entry.habit)
            elif entry.habit in self.habits:
                self.habits.remove(entry.habit)
        try:
            self._apply_ops(entry.inverse)
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_undo", reason=err))]
        from diagbt_tui.language.merger import _changed_ids

        self.last_edit_ids = tuple(_changed_ids(entry.inverse))  # an insert's node is its own
        what = entry.what.rstrip(".")
        what = what[4:] if what.startswith("OK, ") else what
        return [Reply(ReplyKind.CONFIRM, self.phrases.say("undo", what=what),
                      tree=self.tree)]

    def _habit_on(self, name: str, say: bool) -> list[Reply]:
        habit = self.merger.habits[name]
        if name not in self.habits:
            self.habits.append(name)
        if self.busy and self.tree is not None:
            edit = self.merger.guard(self.tree, habit, self._done_ids())
            text = self.phrases.say("habit_on_running", habit=habit.says)
            replies = self._apply(edit, text, record=False)
            self._undo.append(Undo(text, edit.inverse, habit=name, habit_was_on=False))
            return replies
        text = self.phrases.say("habit_on", habit=habit.says)
        self._undo.append(Undo(text, (), habit=name, habit_was_on=False))
        return [Reply(ReplyKind.CONFIRM, text)] if say else [Reply(ReplyKind.INFO, text)]

    def _habit_off(self, name: str) -> list[Reply]:
        habit = self.merger.habits[name]
        if name not in self.habits:
            return [Reply(ReplyKind.INFO,
                          self.phrases.say("habit_not_on", habit_ing=habit.says_ing))]
        self.habits.remove(name)
        text = self.phrases.say("habit_off", habit_ing=habit.says_ing)
        if self.tree is not None and self.busy:
            edit = self.merger.unguard(self.tree, habit, self._done_ids())
            replies = self._apply(edit, text, record=False)
            self._undo.append(Undo(text, edit.inverse, habit=name, habit_was_on=True))
            return replies
        self._undo.append(Undo(text, (), habit=name, habit_was_on=True))
        return [Reply(ReplyKind.CONFIRM, text)]

    def _current_step(self) -> str:
        """The top-level step running now (else the next to run, else the last)."""
        assert self.tree is not None
        if self.tree.type is not NodeType.SEQUENCE:
            return "0"
        states = self.snapshot()
        by_id = states.by_id() if states else {}
        ids = [f"0.{i}" for i in range(len(self.tree.children))]
        for wanted in (Status.RUNNING, Status.INVALID):
            for node_id in ids:
                state = by_id.get(node_id)
                if state is not None and state.status is wanted:
                    return node_id
        return ids[-1]

    def _searching_step(self, current: str) -> str:
        """The step "if you can't find it" is about: the next one that looks for something."""
        assert self.tree is not None
        if self.tree.type is not NodeType.SEQUENCE:
            return current
        start = int(current.rpartition(".")[2]) if "." in current else 0
        for index in range(start, len(self.tree.children)):
            step = self.tree.children[index]
            if any(self.meanings.of_step(leaf.name).sees or leaf.type is NodeType.SUBTREE
                   for leaf in step.leaves()):
                return f"0.{index}"
        return current

    def _done_ids(self) -> list[str]:
        states = self.snapshot()
        if states is None:
            return []
        return [s.id for s in states.nodes if s.status in (Status.SUCCESS, Status.FAILURE)]


def _get(tree: Node, node_id: str) -> Node:
    from diagbt_tui.bt.spec import get_node

    return get_node(tree, node_id)


def _leaves_before(tree: Node, node_id: str, done: set[str]) -> Node | None:
    """The leaves still to run before `node_id`, in execution order, as one sequence (the
    plan whose effects that node is checked after); None when there are none."""
    leaves = []
    for other_id, node in iter_nodes(tree):
        if other_id == node_id:
            break
        if node.is_leaf and other_id not in done:
            leaves.append(node)
    return sequence(*leaves) if leaves else None


def finished_ids(node: Node, states: Mapping[str, NodeState], here: str = "0",
                 ) -> tuple[str, ...]:
    """The ids of a plan's steps that have succeeded: a sequence's finished prefix, then
    the same inside the step it stopped at when that is a sequence too (a step the robot
    repaired, "put the phone down first", is a sequence of its own)."""
    if node.type is not NodeType.SEQUENCE:
        return ()
    done: list[str] = []
    for index, child in enumerate(node.children):
        step = f"{here}.{index}"
        state = states.get(step)
        if state is None or state.status is not Status.SUCCESS:
            return (*done, *finished_ids(child, states, step))
        done.append(step)
    return tuple(done)


def left_to_do(tree: Node, done: Sequence[str]) -> Node:
    """The plan without its finished steps `done` (what is left to say)."""
    rest: Node | None = tree
    for node_id in sorted(done, key=id_order, reverse=True):  # later ids first: earlier stay
        rest = prune(rest, node_id) if rest is not None else None
    return rest if rest is not None else tree


def only_said(tree: Node, said: Sequence[Node]) -> Node:
    """`tree` with only the leaves in `said` (each matched once, in order), composites
    left empty dropped (a parallel keeps its branches); `tree` itself when that leaves
    nothing."""
    left = list(said)

    def keep(node: Node) -> Node | None:
        if node.is_leaf:
            if node in left:
                left.remove(node)
                return node
            return None
        kids = [k for k in (keep(c) for c in node.children) if k is not None]
        if not kids:
            return None
        if node.type in (NodeType.SEQUENCE, NodeType.FALLBACK) or len(kids) == len(node.children):
            return node if kids == list(node.children) else node.with_children(kids)
        return node  # a parallel that would lose a branch: as it was

    return keep(tree) or tree


def _steps(node: Node) -> list[Node]:
    return list(node.children) if node.type is NodeType.SEQUENCE else [node]

"""Changing the plan as it runs: edit ops applied to the running tree, so every other
step keeps its state, with the reasons of each node kept and the inverse kept for undo.

    changes.apply(edit, "OK, I'll also say hello.")   # the running tree edited in place
    changes.current_step()                           # "0.1": the top-level step running now
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from diagbt_tui.bt.snapshot import Status
from diagbt_tui.bt.spec import NodeType, iter_nodes
from diagbt_tui.dialogue.conversation import Conversation, Undo
from diagbt_tui.dialogue.explain import Why
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.merger import Edit, EditOp, apply_ops
from diagbt_tui.memory.semantics import Meanings


@dataclass(eq=False)
class PlanChanges:
    """Edits of the plan of `conversation`, on the tree `runner` runs (or the idle plan)."""

    conversation: Conversation
    runner: PlanRunner
    phrases: Phrases
    meanings: Meanings

    def apply(self, edit: Edit, text: str, record: bool = True) -> list[Reply]:
        """Apply an edit to the running tree (or the idle spec) and remember its inverse."""
        plan = self.conversation.plan
        try:
            self.apply_ops(edit.ops)
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_edit", reason=err))]
        plan.last_edit_ids = edit.changed
        if plan.tree is not None:
            plan.explain = self._explain_after_edit(edit, self.conversation.heard.strip() or text)
        if record:
            plan.undo.append(Undo(text, edit.inverse))
        return [Reply(ReplyKind.CONFIRM, text, tree=plan.tree)]

    def apply_ops(self, ops: Sequence[EditOp]) -> None:
        plan, runner = self.conversation.plan, self.runner
        running = runner.running
        if running is None:
            if plan.tree is not None:
                plan.tree = apply_ops(plan.tree, ops)
            return
        for op in ops:
            if op.op == "replace":
                assert op.node is not None
                running.replace(op.node_id, op.node)
            elif op.op == "insert":
                assert op.node is not None and op.index is not None
                running.insert(op.node_id, op.index, op.node)
            else:
                running.remove(op.node_id)
        plan.tree = running.spec
        runner.last_snapshot = running.snapshot()
        if not running.done and runner.reported and running.status is not Status.INVALID:
            runner.reported = False  # a finished task re-opened by the edit

    def _explain_after_edit(self, edit: Edit, said: str) -> list[Why]:
        """Reasons after an edit: the edit's own nodes say which follow-up made them."""
        plan = self.conversation.plan
        assert plan.tree is not None
        changed = set(edit.changed)
        kept = {w.node_id: w for w in plan.explain if w.node_id not in changed}
        out = []
        for node_id, _ in iter_nodes(plan.tree):
            if node_id in changed:
                out.append(Why(node_id, said, f"edit: {edit.kind or 'change'}"))
            elif node_id in kept:
                out.append(kept[node_id])
        return out

    def current_step(self) -> str:
        """The top-level step running now (else the next to run, else the last)."""
        tree = self.conversation.plan.tree
        assert tree is not None
        if tree.type is not NodeType.SEQUENCE:
            return "0"
        states = self.runner.snapshot()
        by_id = states.by_id() if states else {}
        ids = [f"0.{i}" for i in range(len(tree.children))]
        for wanted in (Status.RUNNING, Status.INVALID):
            for node_id in ids:
                state = by_id.get(node_id)
                if state is not None and state.status is wanted:
                    return node_id
        return ids[-1]

    def searching_step(self, current: str) -> str:
        """The step "if you can't find it" is about: the next one that looks for something."""
        tree = self.conversation.plan.tree
        assert tree is not None
        if tree.type is not NodeType.SEQUENCE:
            return current
        start = int(current.rpartition(".")[2]) if "." in current else 0
        for index in range(start, len(tree.children)):
            step = tree.children[index]
            if any(self.meanings.of_step(leaf.name).sees or leaf.type is NodeType.SUBTREE
                   for leaf in step.leaves()):
                return f"0.{index}"
        return current

    def done_ids(self) -> list[str]:
        """The ids of the nodes of the running plan that have finished, either way."""
        states = self.runner.snapshot()
        if states is None:
            return []
        return [s.id for s in states.nodes if s.status in (Status.SUCCESS, Status.FAILURE)]

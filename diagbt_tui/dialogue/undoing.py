"""Stopping the plan, carrying on after a stop, and taking back the last edit.

    stops.cancel()        # "stop": halted, kept on the undo stack with its finished steps
    stops.undo()          # the stop undone: the rest of the plan runs from where it halted
"""

from __future__ import annotations

from dataclasses import dataclass

from diagbt_tui.dialogue.conversation import Conversation, Undo
from diagbt_tui.dialogue.habits import Guards
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.plan_changes import PlanChanges
from diagbt_tui.dialogue.plan_steps import left_to_do
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.merger import _changed_ids


@dataclass(eq=False)
class Stops:
    """"stop", "carry on" and "undo" over the plan of `conversation`."""

    conversation: Conversation
    runner: PlanRunner
    changes: PlanChanges
    guards: Guards
    phrases: Phrases
    speaker: PlanSpeaker

    def cancel(self, said: str = "stopped") -> list[Reply]:
        runner = self.runner
        if not runner.busy or runner.running is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_stop"))]
        done = runner.done_steps()
        runner.running.halt()
        runner.reported = True
        runner.last_snapshot = runner.running.snapshot()
        text = self.phrases.say(said)
        self.conversation.plan.undo.append(Undo(text, halted=runner.running, done=done))
        return [Reply(ReplyKind.CONFIRM, text)]

    def _resume(self, entry: Undo) -> list[Reply]:
        """Undo a stop: run what was left, from the step it halted (done steps stay done)."""
        runner, plan = self.runner, self.conversation.plan
        if entry.halted is not runner.running or runner.busy or plan.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_undo"))]
        rest = left_to_do(plan.tree, entry.done)
        tree = self.guards.guard_all(plan.tree, entry.done)  # habits said since the stop too
        try:
            running = runner.engine.load(tree, done=entry.done)  # the whole plan, done steps ✔
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_undo", reason=err))]
        runner.running, plan.tree = running, tree
        runner.last_snapshot = running.snapshot()
        runner.reported = False
        plan.last_edit_ids = ()
        plan.undo.clear()  # what earlier edits undo was before the world moved on
        text = self.phrases.say("resumed", plan=self.speaker.plan(rest))
        return [Reply(ReplyKind.CONFIRM, text, tree=tree)]

    def carry_on_after_stop(self) -> list[Reply]:
        """"carry on" after "stop" (other words said since, "avoid obstacles", say): the
        halted plan runs on from its step, as "undo" right after the stop does."""
        runner = self.runner
        if runner.busy and runner.running is not None:
            return [Reply(ReplyKind.INFO, self.phrases.say(
                "still_going", plan=self.speaker.plan(runner.running.spec)))]
        undo = self.conversation.plan.undo
        stop = next((e for e in reversed(undo)
                     if e.halted is not None and e.halted is runner.running), None)
        if stop is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_resume"))]
        undo.remove(stop)
        return self._resume(stop)

    def undo(self) -> list[Reply]:
        """Take back the last edit, habit switched or stop."""
        plan, habits = self.conversation.plan, self.conversation.habits
        if not plan.undo:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_undo"))]
        entry = plan.undo.pop()
        if entry.halted is not None:
            return self._resume(entry)
        if entry.habit is not None:
            if entry.habit_was_on:
                habits.append(entry.habit)
            elif entry.habit in habits:
                habits.remove(entry.habit)
        try:
            self.changes.apply_ops(entry.inverse)
        except DiagbtError as err:
            return [Reply(ReplyKind.ERROR, self.phrases.say("cant_undo", reason=err))]
        plan.last_edit_ids = tuple(_changed_ids(entry.inverse))  # an insert's node is its own
        what = entry.what.rstrip(".")
        what = what[4:] if what.startswith("OK, ") else what
        return [Reply(ReplyKind.CONFIRM, self.phrases.say("undo", what=what), tree=plan.tree)]

""""try again": the last request planned anew for the world as it is now.

A plan edited while it ran ("also bring me the keys") is planned as edited, not as first
asked; the habits said since ("avoid obstacles") guard it:

    again.again()     # "bring me the remote" planned again, with "and the keys" kept
"""

from __future__ import annotations

from dataclasses import dataclass

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.habits import Guards
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.plan_steps import only_said
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.turns import Turns


@dataclass(eq=False)
class Again:
    """The last plan of `conversation`, as edited, planned once more."""

    conversation: Conversation
    runner: PlanRunner
    guards: Guards
    phrases: Phrases
    turns: Turns

    def again(self) -> list[Reply]:
        """"try again": the last request planned anew for the world as it is now (with the
        habits said since, "avoid obstacles"); a plan edited while it ran ("also bring me
        the keys") is planned as edited, not as first asked."""
        request = self.conversation.plan.request
        if not request:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_repeat"))]
        edited = self.edited_plan()
        if edited is None:
            return self.turns.new_task(request)
        return self.plan_again(edited, request)

    def plan_again(self, tree: Node, request: str) -> list[Reply]:
        """Plan an edited plan `tree` anew for `request`; once it starts, the next "try
        again" plans it too (its request alone would lose the edits again)."""
        running = self.runner.running
        self.conversation.plan.understood = (tree, [])
        replies = self.turns.plan(tree, request, set())
        if self.runner.running is not running:
            self.conversation.plan.again_from = tree
        return replies

    def edited_plan(self) -> Node | None:
        """The last plan as edited since its request was planned (habit guards off: the
        habits in force are put back when it is planned); None if it was not edited. Only
        the steps the user asked for: the repairs of its run (opening a door it opened
        since) are planned anew for the world as it is now."""
        plan = self.conversation.plan
        if plan.tree is None or plan.planned is None:
            return plan.again_from
        now = self.guards.unguarded(plan.tree)
        return only_said(now, plan.said) if now != plan.planned else plan.again_from

"""The habits in force (standing conditions such as "always avoid obstacles") over plans.

`Guards` puts every habit in force on a plan, and on a learned skill as it is expanded
at run time; `HabitTalk` switches a habit on or off, on the running plan too, and
answers the robot's offer of a habit after a step it would have guarded failed:

    talk.switch_on("avoid_obstacles", say=True)   # every go_to now checks the way first
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from diagbt_tui.bt.spec import ArgValue, Node
from diagbt_tui.dialogue.answered import ALL_ANSWERED
from diagbt_tui.dialogue.conversation import Conversation, Undo
from diagbt_tui.dialogue.disambiguator import Disambiguator, DoorGuards
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.language.merger import Merger

if TYPE_CHECKING:
    from diagbt_tui.dialogue.plan_changes import PlanChanges
    from diagbt_tui.dialogue.running import PlanRunner


def is_guard(merger: Merger, node: Node) -> bool:
    """Whether `node` is the guard some habit puts around a call."""
    return any(h.is_guard(node) for h in merger.habits.values())


@dataclass(eq=False)
class Guards:
    """Plans with the habits of `conversation` in force."""

    merger: Merger
    conversation: Conversation
    store: SkillMemory
    disambiguator: Disambiguator

    def guard_all(self, tree: Node, done: Sequence[str] = ()) -> Node:
        for name in self.conversation.habits:
            tree = self.merger.guard(tree, self.merger.habits[name], done).tree
        return tree

    def is_guard(self, node: Node) -> bool:
        return is_guard(self.merger, node)

    def unguarded(self, tree: Node) -> Node:
        """`tree` with every habit's guard taken off its calls."""
        for habit in self.merger.habits.values():
            tree = self.merger.unguard(tree, habit).tree
        return tree

    def expand(self, name: str, args: Mapping[str, ArgValue]) -> Node:
        """Expand a learned skill now: its tree, repairs for the world as it is (each door
        on the way guarded, as the skill's file has it), habits."""
        tree = self.store.expand(name, args)
        checked = self.disambiguator.check(tree, ALL_ANSWERED, guards=DoorGuards())
        if checked.tree is not None and checked.conflict is None:
            tree = checked.tree
        return self.guard_all(tree)


@dataclass(eq=False)
class HabitTalk:
    """"always avoid obstacles" and "stop avoiding obstacles", on the running plan too."""

    merger: Merger
    phrases: Phrases
    conversation: Conversation
    runner: PlanRunner
    changes: PlanChanges

    def switch_on(self, name: str, say: bool) -> list[Reply]:
        habit = self.merger.habits[name]
        habits, plan = self.conversation.habits, self.conversation.plan
        if name not in habits:
            habits.append(name)
        if self.runner.busy and plan.tree is not None:
            return self._guard_plan(name, self.changes.done_ids())
        text = self.phrases.say("habit_on", habit=habit.says)
        plan.undo.append(Undo(text, (), habit=name, habit_was_on=False))
        return [Reply(ReplyKind.CONFIRM, text)] if say else [Reply(ReplyKind.INFO, text)]

    def take_up(self, name: str, step: str) -> list[Reply]:
        """"yes, from now on" to the offer of habit `name`: the habit on, and the plan that
        failed at `step` goes on from there with every call still to run guarded, that
        one included ("OK, I'll avoid obstacles from now on, starting with this trip.")."""
        if name not in self.conversation.habits:
            self.conversation.habits.append(name)
        return self._guard_plan(name, [i for i in self.changes.done_ids() if i != step])

    def guard_once(self, name: str, step: str) -> list[Reply]:
        """"yes" to the offer of habit `name`: the plan that failed at `step` goes on from
        there with that one call guarded as the habit guards it, the habit left off ("OK,
        I'll go round it."); "undo" takes the guard out again."""
        habit, plan = self.merger.habits[name], self.conversation.plan
        assert plan.tree is not None
        edit = self.merger.guard_step(plan.tree, habit, step)
        return self.changes.apply(edit, self.phrases.say("habit_once", offer=habit.offer))

    def _guard_plan(self, name: str, done: Sequence[str]) -> list[Reply]:
        """Habit `name`'s guard on every call of the plan not in `done`, the plan going on."""
        habit, plan = self.merger.habits[name], self.conversation.plan
        assert plan.tree is not None
        edit = self.merger.guard(plan.tree, habit, done)
        text = self.phrases.say("habit_on_running", habit=habit.says)
        replies = self.changes.apply(edit, text, record=False)
        plan.undo.append(Undo(text, edit.inverse, habit=name, habit_was_on=False))
        return replies

    def switch_off(self, name: str) -> list[Reply]:
        habit = self.merger.habits[name]
        habits, plan = self.conversation.habits, self.conversation.plan
        if name not in habits:
            return [Reply(ReplyKind.INFO,
                          self.phrases.say("habit_not_on", habit_ing=habit.says_ing))]
        habits.remove(name)
        text = self.phrases.say("habit_off", habit_ing=habit.says_ing)
        if plan.tree is not None and self.runner.busy:
            edit = self.merger.unguard(plan.tree, habit, self.changes.done_ids())
            replies = self.changes.apply(edit, text, record=False)
            plan.undo.append(Undo(text, edit.inverse, habit=name, habit_was_on=True))
            return replies
        plan.undo.append(Undo(text, (), habit=name, habit_was_on=True))
        return [Reply(ReplyKind.CONFIRM, text)]

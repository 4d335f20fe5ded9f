"""Running a plan in the world, and how it ended said by the robot on its own.

The world steps at 60 Hz and the tree ticks at 10 Hz. When the tree is done, a plan that
is done is said done; a check asked about is answered ("No, the tv is off"); a failed one
says why (its failed step, a time limit, the check that held) and which habit would have
guarded it, or asks whether to go on as that habit would ("A box is in my way. Shall I go
round it? (and from now on?)"); a failed skill the user taught is offered to be taught
anew:

    runner.start(plan)          # None, or the error reply when it cannot load
    runner.step(1.0)            # 60 world steps, 10 ticks; runner.events gets "Done."
"""

from __future__ import annotations

from collections.abc import Sequence

from diagbt_tui.bt.engine import Engine, RunningTree, SubtreeResolver
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import Node, NodeType, get_node, parent_id
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.habits import is_guard
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words
from diagbt_tui.dialogue.plan_steps import finished_ids
from diagbt_tui.dialogue.questions import HabitOffer, Relearn, once_or_from_now_on, yes_no
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.world_access import DialogueWorld
from diagbt_tui.dialogue.world_answers import Answers
from diagbt_tui.errors import DiagbtError, TreeSpecError, UnknownNodeError
from diagbt_tui.language.merger import Habit, Merger
from diagbt_tui.language.templates import duration

WORLD_HZ = 60
TICKS_PER_FRAME = 6  # the tree ticks at 10 Hz: every 6th world step


class PlanRunner:
    """The world's clock, the running tree, and the end of a task in words."""

    def __init__(self, world: DialogueWorld, registry: Registry, expand: SubtreeResolver,
                 conversation: Conversation, phrases: Phrases, speaker: PlanSpeaker,
                 answers: Answers, merger: Merger, store: SkillMemory) -> None:
        self.world = world
        self.engine = Engine(registry, expand, clock=lambda: self.sim_time, sets=world)
        self.conversation = conversation
        self.phrases = phrases
        self.speaker = speaker
        self.answers = answers
        self.merger = merger
        self.store = store
        self.frames = 0
        self.running: RunningTree | None = None
        self.last_snapshot: Snapshot | None = None  # the statuses at the last tick
        self.reported = True  # the end of the running tree was said (or it was halted)
        self.events: list[Reply] = []  # what the robot said on its own, not yet taken

    @property
    def tree(self) -> Node | None:
        return self.conversation.plan.tree

    def snapshot(self) -> Snapshot | None:
        """The running tree's statuses (None before any tree)."""
        if self.running is None:
            return None
        return self.running.snapshot()

    def done_steps(self) -> tuple[str, ...]:
        """The ids of the steps of the running plan that have succeeded (`finished_ids`)."""
        states = self.snapshot()
        if states is None or self.tree is None:
            return ()
        return finished_ids(self.tree, states.by_id())

    def start(self, tree: Node, done: Sequence[str] = ()) -> Reply | None:
        """Load and start `tree` (stopping any task in progress); an error reply if it fails.
        `done`: ids of steps that already succeeded (they show done and do not run)."""
        try:
            running = self.engine.load(tree, done=done)
        except DiagbtError as err:
            return Reply(ReplyKind.ERROR, self.phrases.say("cant_run", reason=self._callers(err)))
        if self.running is not None and self.busy:
            self.running.halt()
        plan = self.conversation.plan
        self.running, plan.tree = running, tree
        self.last_snapshot = running.snapshot()
        self.reported = False
        plan.last_edit_ids = ()
        plan.undo.clear()
        return None

    def _callers(self, err: DiagbtError) -> str:
        """`err`, and for a step nothing provides, the learned skills (and their files)
        that call it: a file edited by hand is found without a search."""
        if not isinstance(err, UnknownNodeError):
            return str(err)
        callers = sorted({user for name in err.names for user in self.store.users_of(name)
                          if not self.store.is_shipped(user)})
        if not callers:
            return str(err)
        where = join_words([f"{c} in {self.store.path_of(c)}" for c in callers])
        return f"{err} (called by {where})"

    def check_now(self, check: Node) -> Status:
        """A check ticked once in a tree of its own (it only reads the world)."""
        try:
            return self.engine.load(check).tick().status
        except DiagbtError:
            return Status.INVALID

    @property
    def sim_time(self) -> float:
        return self.frames / WORLD_HZ

    @property
    def busy(self) -> bool:
        """True while a tree runs (not finished, not halted)."""
        return self.running is not None and not self.reported

    @property
    def idle(self) -> bool:
        """Nothing to run: no task in progress, or a question waits for the user."""
        return not self.busy or self.conversation.question is not None

    def step(self, sim_seconds: float) -> None:
        """Advance the world by `sim_seconds` (60 Hz), ticking the tree at 10 Hz."""
        for _ in range(max(0, round(sim_seconds * WORLD_HZ))):
            self._frame()

    def run_until_idle(self, max_sim_seconds: float = 300.0) -> bool:
        """Step until the task ends or the robot asks; False if the limit came first."""
        limit = self.frames + round(max_sim_seconds * WORLD_HZ)
        while not self.idle and self.frames < limit:
            self._frame()
        return self.idle

    def _frame(self) -> None:
        if self.frames % TICKS_PER_FRAME == 0 and self.busy and self.running is not None:
            self.last_snapshot = self.running.tick()
            if self.running.done:
                self._finish()
        self.world.step(1.0 / WORLD_HZ)
        self.frames += 1

    def _finish(self) -> None:
        self.reported = True
        assert self.running is not None
        snap = self.last_snapshot or self.running.snapshot()
        answer = None if self.tree is None else self.answers.yes_or_no(
            self.tree, snap, self.check_now)
        if answer is not None:  # "is the tv on?": "No, the tv is off."
            self.events.append(Reply(ReplyKind.INFO, answer))
            return
        if snap.status is Status.SUCCESS:
            idle = None if self.tree is None else self.answers.nothing_to_do(self.tree, snap)
            key = "done" if idle is None else "condition_unmet"  # "Nothing to do: ..."
            self.events.append(Reply(ReplyKind.INFO, self.phrases.say(key, state=idle or "")))
            return
        unmet = None if self.tree is None else self.answers.unmet_condition(self.tree, snap)
        if unmet is not None:  # "if the tv is on, turn it off" and it is off
            self.events.append(Reply(ReplyKind.INFO,
                                     self.phrases.say("condition_unmet", state=unmet)))
            return
        failed = self.failed_step(snap)
        said = self.phrases.say("failed", reason=self.failure_reason(snap, failed))
        taught = self._taught_skill_around(snap, failed.id) if failed else None
        if taught is None:
            asked = self._habit_offer(failed)  # "Shall I go round it?", else the hints
            self.events.append(asked or Reply(ReplyKind.ERROR,
                                              " ".join([said, *self._habit_hints(failed)])))
            return
        name, what = taught  # a skill the user taught failed: offer to learn it anew
        self.conversation.question = Relearn(what, about=name, tree=self.tree,
                                             done=self.done_steps())
        offer = self.phrases.say("relearn_offer", skill=name.replace("_", " "), what=what)
        self.events.append(yes_no(f"{said} {offer}"))

    def failure_reason(self, snap: Snapshot, failed: NodeState | None) -> str:
        """Why a failed tree failed: its failed step's (`_failed_step`) feedback, else the
        step itself, else the check that held."""
        if failed is None:
            return self._timed_out(snap) or _held_check(snap)
        return failed.feedback or self.speaker.step(failed.node)

    def _timed_out(self, snap: Snapshot) -> str | None:
        """"look for the keys for 10 seconds" cut short: the step and its time limit."""
        limit = next((s.node for s in reversed(snap.nodes) if s.status is Status.FAILURE
                      and s.node.type is NodeType.TIMEOUT and s.node.children), None)
        if limit is None:
            return None
        return self.phrases.say("timed_out", step=self.speaker.step(limit.children[0]),
                                duration=duration(limit.seconds))

    def failed_step(self, snap: Snapshot) -> NodeState | None:
        """The failed leaf, or the step a habit guards when the guard failed only because
        its check did not hold: a closed door stopped the drive, not an obstacle ("nothing
        is in my way")."""
        failed = snap.failed_leaf()
        if failed is None or failed.node.type is not NodeType.CONDITION:
            return failed
        by_id = snap.by_id()
        node_id = parent_id(failed.id)
        while node_id is not None:
            state = by_id.get(node_id)
            if state is not None and is_guard(self.merger, state.node):
                first = by_id.get(f"{node_id}.0")
                return first if first is not None and first.status is Status.FAILURE else failed
            node_id = parent_id(node_id)
        return failed

    def _habit_offer(self, failed: NodeState | None) -> Reply | None:
        """"blocked by box": "A box is in my way. Shall I go round it? (and from now
        on?)", the first habit of `_would_guard` with an offer asked about (`HabitOffer`)
        when the failed step is a step of the plan; None when there is none to ask, or
        another question already waits ("which mug?" asked while it drove)."""
        tree = self.tree
        if (failed is None or tree is None or self.conversation.question is not None
                or not _is_step_of(tree, failed)):
            return None
        for name, habit, seen in self._would_guard(failed):
            if habit.offer and seen:
                self.conversation.question = HabitOffer(self.conversation.plan.request,
                                                        about=name, step=failed.id)
                return once_or_from_now_on(self.phrases.say(
                    "habit_offer", seen=capitalised(seen), offer=habit.offer))
        return None

    def _habit_hints(self, failed: NodeState | None) -> list[str]:
        """"blocked by box": the habits of `_would_guard`, as something the user can say."""
        return [self.phrases.say("habit_hint", habit=habit.says)
                for _, habit, _ in self._would_guard(failed)]

    def _would_guard(self, failed: NodeState | None) -> list[tuple[str, Habit, str]]:
        """The habits not on that would have guarded the failed step ("avoid obstacles"
        guards every go_to) and whose checks hold now, each with what its checks say
        ("a box is in my way")."""
        if failed is None:
            return []
        out = []
        for name, habit in self.merger.habits.items():
            seen = None
            if name not in self.conversation.habits and habit.guards == failed.node.name:
                seen = self._seen_now(habit.tree)
            if seen is not None:
                out.append((name, habit, seen))
        return out

    def _seen_now(self, guard: Node) -> str | None:
        """What the checks of a habit's guard say when every one holds now ("a box is in
        my way" after the box blocked a drive; None after a closed door did), each ticked
        once on its own."""
        seen = []
        for check in guard.leaves():
            if check.type is not NodeType.CONDITION:
                continue
            try:
                state = self.engine.load(check).tick().nodes[0]
            except DiagbtError:
                return None
            if state.status is not Status.SUCCESS:
                return None
            seen.append(state.feedback)
        return join_words([s for s in seen if s])

    def _taught_skill_around(self, snap: Snapshot, node_id: str) -> tuple[str, str] | None:
        """The innermost learned skill whose call holds `node_id`, and its call in words."""
        by_id = snap.by_id()
        while node_id:
            state = by_id.get(node_id)
            skill = self.store.get(state.node.name) if state is not None else None
            if (state is not None and state.node.type is NodeType.SUBTREE
                    and skill is not None and not self.store.is_shipped(skill.name)):
                return skill.name, self.speaker.step(state.node)
            node_id = parent_id(node_id) or ""
        return None


def _is_step_of(tree: Node, state: NodeState) -> bool:
    """Whether `state` is of a step of `tree` itself (not of a skill expanded as it ran)."""
    try:
        return get_node(tree, state.id) == state.node
    except TreeSpecError:
        return False


def _held_check(snap: Snapshot) -> str:
    """Why a tree failed with no failed leaf: a check under an inverter held ("if the
    door is closed open it" when it is open): what the check found, "the door is open"."""
    by_id = snap.by_id()
    for state in reversed(snap.nodes):
        child = by_id.get(f"{state.id}.0")
        if (state.status is Status.FAILURE and state.node.type is NodeType.INVERTER
                and child is not None and child.feedback):
            return child.feedback
    return "something went wrong"

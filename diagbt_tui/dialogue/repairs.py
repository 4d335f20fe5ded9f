"""The standard repairs: steps a check adds before a step, with no question asked.

A closed door on the way gets `go_to(door), open(door)` before the drive (a check with
`DoorGuards`, for a tree that runs at any time: each door on the way gets a guard,
`fallback(is_open(door), sequence(go_to(door), open(door)))`); a closed
container holding the target, or one a thing is put into, gets `open(container)`; a
thing to give or place is fetched first; water needed in hand is fetched in the
world's watering vessel and filled at the tap. Each added step says why:

    repairs.approach("bedroom", state)   # the bedroom door closed
    # [go_to(bedroom_door), open(bedroom_door)   "the bedroom door is closed on the way",
    #  go_to(bedroom)                            "to reach the bedroom"]

`unrepaired` takes them out again: the steps as they were told.
"""

from __future__ import annotations

from collections.abc import Sequence

from diagbt_tui.bt.spec import Node, NodeType, action, fallback, placeholder, sequence
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.conflicts import ConflictChecks
from diagbt_tui.dialogue.plan_state import UNKNOWN_PLACE, DoorGuards, PlanState
from diagbt_tui.errors import DiagbtError
from diagbt_tui.memory.semantics import OPEN, Check
from diagbt_tui.memory.skill import Skill


class Repairs:
    """Makes the steps that let a step run; keeps `PlanState` up to date as they would."""

    def __init__(self, world: CheckWorld, checks: ConflictChecks,
                 guards: DoorGuards | None = None) -> None:
        self.world = world
        self.checks = checks
        self.guards = guards

    def approach(self, target: str, state: PlanState) -> list[Node]:
        """`go_to(target)` (with its doors) unless the plan or the robot is there already."""
        world = self.world
        if not target or state.at == target or (state.at is None and world.near(target)):
            return []
        entity = world.entities.get(target)
        if entity is not None and entity.kind == "room" and world.room_now(state.at) == target:
            return []  # in it already ("put the cup on the floor"): not on to its centre
        steps = self.open_doors(target, state)
        state.at = target
        return [*steps, world.means.drive_to(target).with_repair(f"to reach {world.the(target)}")]

    def open_doors(self, target: str, state: PlanState) -> list[Node]:
        """Each closed door on the way to `target` the plan has not opened: driven to, opened
        (with `DoorGuards`: each door on the way, guarded)."""
        if self.guards is not None:
            return self.guard_doors(target, state)
        return self._closed_doors(target, state)

    def _closed_doors(self, target: str, state: PlanState) -> list[Node]:
        steps: list[Node] = []
        for door in self.world.doors_on_way(target):
            if door in state.opened:
                continue
            state.opened.add(door)
            steps += self._open_door(door, f"{self.world.the(door)} is closed on the way")
            state.at = door
        return steps

    def guard_doors(self, target: str, state: PlanState) -> list[Node]:
        """A guard for each door on the way to `target` from where the plan has the robot
        (from where it is now when the plan cannot say), open or closed now, that the plan
        has not opened or guarded yet: the drive passes whatever state the doors are in."""
        start = None if state.at in (None, UNKNOWN_PLACE) else state.at
        if start is None and self.guards is not None and self.guards.starts_anywhere:
            doors = self._on_every_way(target)
        else:
            doors = self.world.doors_between(start, target)
        steps: list[Node] = []
        for door in doors:
            if door in state.opened or door == target:
                continue
            guard = self.guard(door, f"{self.world.the(door)} is on the way")
            if guard is None:  # no condition tests a door open: the doors closed now
                return steps + self._closed_doors(target, state)
            state.opened.add(door)
            steps.append(guard)
        return steps

    def _on_every_way(self, target: str) -> list[str]:
        """The doors on the way to `target` from every other room, in the way's order:
        where a skill's caller has the robot is not known, and a door some way there
        does not pass has a way around it (the bathroom door for the bathroom sink; none
        for the kitchen, reached through the hallway or the living room)."""
        room = self.world.room_of(target)
        rooms = [e.id for e in self.world.entities.values() if e.kind == "room" and e.id != room]
        ways = [self.world.doors_between(r, target) for r in rooms]
        if not ways:
            return []
        return [d for d in ways[0] if all(d in way for way in ways[1:])]

    def guard(self, door: str, why: str) -> Node | None:
        """`fallback(is_open(door), sequence(go_to(door), open(door)))`, each node marked
        as a repair; None when no condition declares that it tests a thing open."""
        try:
            check = self.world.means.condition(Check.STATE, door, state=OPEN)
        except DiagbtError:
            return None
        return fallback(check.with_repair(why),
                        sequence(*self._open_door(door, why)).with_repair(why)).with_repair(why)

    def _open_door(self, door: str, why: str) -> list[Node]:
        means = self.world.means
        return [means.drive_to(door).with_repair(why), means.setting(OPEN, door).with_repair(why)]

    def way_out(self, room: str, state: PlanState) -> list[Node]:
        """Leaving `room` the plan has the robot in: every way out shut opens its first
        door (as a drive opens a closed door on its way), and afterwards the robot is
        somewhere next to it: in the one room next to it, or where the run picks among
        several. Out of it already, the step does nothing and the robot stays."""
        world = self.world
        inside = None if state.at == UNKNOWN_PLACE else world.room_of(state.at)
        if inside is not None and inside != room:
            return []
        steps: list[Node] = []
        opened = world.opened(state)
        links = [(a, b, door) for a, b, door in world.links() if room in (a, b)]
        doors = [door for _, _, door in links]
        if inside == room and doors and all(d is not None and not opened.get(d) for d in doors):
            door = str(doors[0])
            state.opened.add(door)
            steps = self._open_door(door, f"{world.the(door)} is closed and is the way out")
        nexts = {b if a == room else a for a, b, _ in links}
        state.at = nexts.pop() if len(nexts) == 1 else UNKNOWN_PLACE
        return steps

    def open_container_of(self, thing: str, state: PlanState) -> list[Node]:
        """`open(container)` (driven to) before taking a thing from a closed container."""
        world = self.world
        container = world.facts.get("objects", {}).get(thing)
        if container and world.closed(container) and container not in state.opened:
            state.opened.add(container)
            why = f"{world.the(thing)} is in {world.the(str(container))}, which is closed"
            steps = [*self.approach(str(container), state),
                     world.means.setting(OPEN, str(container)).with_repair(why)]
            state.at = thing  # at the container is at what is in it
            return steps
        return []

    def open_to_put_in(self, container: str, state: PlanState) -> list[Node]:
        """`open(container)` before putting a thing into it or looking in it, while closed."""
        if not self.world.closed(container) or container in state.opened:
            return []
        state.opened.add(container)
        return [self.world.means.setting(OPEN, container).with_repair(
            f"{self.world.the(container)} is closed")]

    def fetch(self, obj: str, node_id: str, state: PlanState) -> list[Node]:
        """Go and pick up `obj` first (giving or placing needs it in the gripper)."""
        pick = self.world.means.take(obj).with_repair(f"to have {self.world.the(obj)} in hand")
        return [*self.take(obj, node_id, state), pick]

    def take(self, obj: str, node_id: str, state: PlanState) -> list[Node]:
        """The steps before picking up `obj` (it must be free to take, reachable and
        placed); afterwards the plan holds it."""
        self.checks.free_hand(obj, node_id, state.holding)
        self.checks.reach(obj, node_id)
        self.checks.place(obj, node_id, state)
        steps = self.open_container_of(obj, state)
        steps += self.approach(obj, state)
        state.holding = obj
        return steps

    def fetch_water(self, node_id: str, state: PlanState) -> list[Node]:
        """Water in hand: the held vessel of water, else the world's watering vessel
        (`categories: [watering]`) fetched and filled at the tap."""
        vessel, tap = self.world.role("watering"), self.world.role("tap")
        if not vessel or not tap:
            return []
        steps = [] if state.holding == vessel else self.fetch(vessel, node_id, state)
        if self.world.liquid(vessel, state):
            return steps
        steps += self.approach(tap, state)
        state.liquid[vessel] = True
        fill = fill_step(self.world.skills(), vessel)
        return [*steps, fill] if fill is not None else steps


def fill_step(skills: Sequence[Skill], vessel: str) -> Node | None:
    """The step that fills `vessel` with water (the primitive that sets what it holds
    to water), None when no primitive declares one."""
    fill = next((s for s in skills if s.kind != "skill"
                 and s.means.holding and s.means.sets.get(s.means.holding) == "water"), None)
    return None if fill is None else action(fill.name, **{fill.means.holding: vessel})


def unrepaired(tree: Node) -> Node:
    """`tree` as it was before `check` repaired it: the steps marked as repairs left out,
    a loop's switch on its item (or a drive's on a parameter) back to its default (the
    steps as taught), a habit's guard back to the step it guards, a sequence the repairs
    made around one step back to that step.
    Two lessons are the same skill when their trees are the same unrepaired."""
    if tree.type is NodeType.FOR_EACH and tree.child.type is NodeType.SWITCH \
            and tree.child.variable == placeholder(tree.var):
        return tree.with_children([unrepaired(tree.child.children[-1])])
    if tree.type is NodeType.SWITCH and tree.repair:  # a switch on a parameter's value
        return unrepaired(tree.children[-1])
    if tree.repair and tree.children and not tree.children[0].repair:
        return unrepaired(tree.children[0])  # a habit's guard around a step told
    if not tree.children:
        return tree
    kids = [unrepaired(c) for c in tree.children
            if not c.repair or c.type is NodeType.SWITCH
            or (c.children and not c.children[0].repair)]
    if tree.type is NodeType.SEQUENCE and len(kids) == 1 and len(tree.children) > 1:
        return kids[0]
    return tree.with_children(kids) if kids != list(tree.children) else tree

"""What a step needs before it runs, read from its primitive's `means:` declaration.

The declarations (skills/primitives.yaml, memory/semantics.py) say it, never the step's
name: a step with `at:` drives (a closed door on the way is a repair), `holds:` picks
(the object within reach and seen), `puts:` puts the held thing down, `needs: {near:
...}` is done at its target or at the world's thing of a role (the robot goes there
first), `sets:` leaves a thing in a state (one in it already is done at once: "the tv
was already off"), `leaves:` takes the robot out of a room to one it picks when it
runs, `looks:` says what is in sight (at a closed container it opens it first), `sees:`
finds a thing. A household step that needs more than nearness (a thing held at a
place, a liquid) gets the repairs its declaration asks for:

    needs.leaf(action("water", target="plant"), "0", state)   # the jug on the sink
    # [go_to(jug), pick(jug), go_to(sink), fill(jug), go_to(plant), water(plant)]
"""

from __future__ import annotations

from collections.abc import Mapping

from diagbt_tui.bt.spec import ArgValue, Node
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.conflicts import ConflictChecks
from diagbt_tui.dialogue.plan_state import DoorGuards, PlanState, WalkRecord
from diagbt_tui.dialogue.repairs import Repairs
from diagbt_tui.memory.semantics import OPEN, Semantics


class StepNeeds:
    """A leaf of the plan with the repairs it needs before it, the state after it."""

    def __init__(self, world: CheckWorld, checks: ConflictChecks, record: WalkRecord,
                 guards: DoorGuards | None = None) -> None:
        self.world = world
        self.checks = checks
        self.record = record
        self.repairs = Repairs(world, checks, guards)

    def leaf(self, node: Node, node_id: str, state: PlanState) -> list[Node]:
        """The steps to run for `node`: its repairs, then it (none: it is done already)."""
        args = node.arg_map
        means = self.world.means.of_step(node.name)
        before = self._before(node, node_id, state, means)
        if before is None:
            return []
        for param, value in means.sets.items():  # a heater switched on heats what it holds
            if value == "on":
                self.checks.liquid(str(args.get(param, "")), node_id, state, heats=True)
        if before:
            self.record.repairs += 1
        return [*before, node]

    def _before(self, node: Node, node_id: str, state: PlanState,
                means: Semantics) -> list[Node] | None:
        """The repairs before `node` by the first thing its declaration says it does;
        None when the step is not needed (what it takes is in hand already)."""
        args = node.arg_map
        if means.at is not None:
            return self._drive(means.at.resolve(args, self.world.roles), node_id, state)
        if means.holds:
            return self._pick(str(args.get(means.holds, "")), node_id, state)
        if means.puts is not None:
            return self._put(means, args, node_id, state)
        if self._beyond_nearness(node.name):
            return self._by_meaning(node, node_id, state)
        if means.near is not None:
            return self._near(means, args, node_id, state)
        if means.sees:
            state.seen.add(str(args.get(means.sees, "")))
            return []
        if means.leaves:
            return self.repairs.way_out(str(args.get(means.leaves, "")), state)
        if means.looks and state.at:
            return self.repairs.open_to_put_in(state.at, state)
        return self._by_meaning(node, node_id, state)

    def _drive(self, target: str, node_id: str, state: PlanState) -> list[Node] | None:
        if target and target == state.holding:
            self.record.note("already_holding", target)
            return None
        self.checks.place(target, node_id, state)
        before = self.repairs.open_doors(target, state)
        before += self.repairs.open_container_of(target, state)
        state.at = target
        return before

    def _pick(self, obj: str, node_id: str, state: PlanState) -> list[Node] | None:
        if obj and obj == state.holding:
            self.record.note("already_holding", obj)
            return None
        return self.repairs.take(obj, node_id, state)

    def _put(self, means: Semantics, args: Mapping[str, ArgValue], node_id: str,
             state: PlanState) -> list[Node]:
        assert means.puts is not None
        obj = str(args.get(means.puts[0], ""))
        before = self.repairs.fetch(obj, node_id, state) if obj and state.holding != obj else []
        target = means.puts[1].resolve(args, self.world.roles)
        before += self.repairs.approach(target, state)
        if means.puts[1].param:  # into a container (a role, the user, is no container)
            before += self.repairs.open_to_put_in(target, state)
        state.holding = None
        return before

    def _near(self, means: Semantics, args: Mapping[str, ArgValue], node_id: str,
              state: PlanState) -> list[Node]:
        assert means.near is not None
        target = means.near.resolve(args, self.world.roles)
        before: list[Node] = []
        if target and self.world.already(means, args, state):
            if node_id.count(".") == 1:  # a step of the plan, under no condition
                param, value = next(iter(means.sets.items()))  # "The fridge is already closed."
                self.record.note("already_state", f"{args.get(param, '')}:{value}")
        elif target:
            before = self.repairs.approach(target, state)
        for param, value in means.sets.items():
            state.changed.add(str(args.get(param, "")))
            if value == OPEN:
                state.opened.add(str(args.get(param, "")))
        return before

    def _beyond_nearness(self, name: str) -> bool:
        """Whether a primitive needs more than being near a thing: a thing held where it
        needs a place (wash the plate at the tap), or a liquid (`has_liquid`,
        `water_in_hand`); its repairs are `_by_meaning`'s."""
        skill = self.world.skill(name)
        if skill is None or skill.kind == "skill" or skill.means.puts is not None:
            return False
        liquid = any(p.startswith("has_liquid(") or p == "water_in_hand"
                     for p in skill.preconditions)
        return liquid or (bool(skill.means.holding) and skill.means.near is not None)

    def _by_meaning(self, node: Node, node_id: str, state: PlanState) -> list[Node]:
        """The repairs a primitive's declaration asks for: what it needs held is fetched,
        the place it needs (a parameter, or the world's thing of a role: the tap) is
        driven to; a vessel it pours or boils must hold a liquid by then (else asked:
        "the kettle is empty: shall I fill it first?"), and water it needs in hand is
        fetched and filled at the tap (`water_in_hand`)."""
        skill = self.world.skill(node.name)
        if skill is None or skill.kind == "skill":
            return []
        means, args = skill.means, node.arg_map
        steps: list[Node] = []
        if "water_in_hand" in skill.preconditions and not self.world.liquid(state.holding,
                                                                             state):
            steps += self.repairs.fetch_water(node_id, state)
        if means.holding:
            obj = str(args.get(means.holding, ""))
            if obj and state.holding != obj:
                steps += self.repairs.fetch(obj, node_id, state)
        for pre in skill.preconditions:
            if pre.startswith("has_liquid("):
                self.checks.liquid(str(args.get(pre[11:-1], "")), node_id, state)
        if means.near is not None:
            target = (str(args.get(means.near.param, "")) if means.near.param
                      else self.world.role(means.near.role))
            if target != state.holding:
                steps += self.repairs.approach(target, state)
        self._liquids_after(skill.preconditions, means, args, state)
        return steps

    def _liquids_after(self, preconditions: tuple[str, ...], means: Semantics,
                       args: Mapping[str, ArgValue], state: PlanState) -> None:
        """What the step leaves full or empty: what it sets to water or empty, the place
        a held vessel is poured into (and the vessel), the water in hand used."""
        for param, value in means.sets.items():
            thing = str(args.get(param, ""))
            state.changed.add(thing)
            if value in ("water", "empty"):
                state.liquid[thing] = value == "water"
        if means.puts is not None:
            state.holding = None
        elif means.holding and any(p.startswith("has_liquid(") for p in preconditions):
            # pouring: the liquid goes from the held vessel into the place it needs
            state.liquid[str(args.get(means.near.param, "")) if means.near else ""] = True
            state.liquid[str(state.holding)] = False
        if "water_in_hand" in preconditions and state.holding:
            state.liquid[state.holding] = False

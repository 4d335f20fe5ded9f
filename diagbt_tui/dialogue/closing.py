"""The order in which to close several doors, so that none must be passed once closed.

"close all the doors" from the living room must not close the kitchen door from the
kitchen and the living room door from the living room, leaving no way to the bedroom door.
The rooms are a graph (doors and doorless openings join them) and a small search picks, for
each door, when to close it and from which of its two rooms: every door still to close
stays reachable, the robot ends where the next step can go if it can, the order given
("close the kitchen door and the living room door") is kept when it can be, and the robot
changes rooms as seldom as it can. A door that can only be closed by shutting the robot away from
the others comes last. Pure: the world hands over `room_links`, nothing here drives.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

#: (room, room, door id), the door None for a doorless opening.
Link = tuple[str, str, str | None]
#: More doors than this are kept in the order given (the search is exponential).
MAX_DOORS = 12


@dataclass(frozen=True)
class Closing:
    """Close `door` from the room `side`; `drive`: go to `side` first, since from where
    the robot is its nearest side of the doorway may be the other one."""

    door: str
    side: str
    drive: bool = False


@dataclass(frozen=True)
class _Best:
    stuck: int  # doors left with no way to them
    missed: int  # 1 when the robot ends with no way to `goal`
    skips: int  # doors closed before one given earlier
    hops: int  # rooms changed on the way
    order: tuple[tuple[str, str | None], ...]  # (door, side) in closing order

    def key(self) -> tuple[int, int, int, int]:
        return self.stuck, self.missed, self.skips, self.hops


class _Rooms:
    """The room graph with, at each step of the search, the doors the plan has closed."""

    def __init__(self, links: Sequence[Link], doors: Sequence[str],
                 open_now: Mapping[str, bool]) -> None:
        self.sides = {d: (a, b) for a, b, d in links if d is not None}
        self.links = links
        self.to_close = set(doors)
        self.open_now = open_now

    def reach(self, start: str, remaining: frozenset[str],
              without: str | None = None) -> dict[str, int]:
        """Rooms the robot can get to from `start` and how many rooms it passes."""
        hops = {start: 0}
        todo = deque([start])
        while todo:
            room = todo.popleft()
            for a, b, door in self.links:
                if room not in (a, b) or not self._passable(door, remaining, without):
                    continue
                other = b if room == a else a
                if other not in hops:
                    hops[other] = hops[room] + 1
                    todo.append(other)
        return hops

    def _passable(self, door: str | None, remaining: frozenset[str],
                  without: str | None) -> bool:
        if door is None:
            return True
        if door == without:
            return False
        if door in self.to_close:
            return door in remaining  # open (or opened on the way) until its turn
        return bool(self.open_now.get(door, True))


def close_order(doors: Sequence[str], links: Sequence[Link], start: str | None,
                open_now: Mapping[str, bool], goal: str | None = None) -> list[Closing] | None:
    """The closings of `doors` in the order and from the sides that keep the rest within
    reach (`start`: the robot's room, None if unknown; `goal`: the room the next step
    needs). None when the world cannot say (a door it has no rooms for, too many)."""
    rooms = _Rooms(links, doors, open_now)
    if (not doors or len(set(doors)) != len(doors) or len(doors) > MAX_DOORS
            or any(d not in rooms.sides for d in doors)):
        return None
    memo: dict[tuple[str | None, frozenset[str]], _Best] = {}

    def best(room: str | None, remaining: frozenset[str]) -> _Best:
        if (room, remaining) in memo:
            return memo[(room, remaining)]
        reach = rooms.reach(room, remaining) if room is not None else None
        if not remaining:
            missed = int(goal is not None and reach is not None and goal not in reach)
            found = _Best(0, missed, 0, 0, ())
        else:
            found = _Best(len(remaining) + 1, 0, 0, 0, ())
            for skip, door in enumerate(d for d in doors if d in remaining):
                for side in rooms.sides[door]:
                    if reach is not None and side not in reach:
                        continue
                    rest = best(side, remaining - {door})
                    here = 0 if reach is None else reach[side]
                    option = _Best(rest.stuck, rest.missed, rest.skips + (skip > 0),
                                   rest.hops + here, ((door, side), *rest.order))
                    if option.key() < found.key():
                        found = option
            if not found.order:  # no way to any of them: as the user gave them
                found = _Best(len(remaining), 0, 0, 0,
                              tuple((d, None) for d in doors if d in remaining))
        memo[(room, remaining)] = found
        return found

    order = best(start, frozenset(doors)).order
    return _closings(order, rooms, start, frozenset(doors))


def _closings(order: Sequence[tuple[str, str | None]], rooms: _Rooms, start: str | None,
              remaining: frozenset[str]) -> list[Closing]:
    """The order as closings, with a drive to the side wherever the robot could reach the
    other side of the doorway without passing it (it then might close it from there)."""
    out: list[Closing] = []
    room = start
    for door, side in order:
        if side is None:
            out.append(Closing(door, "", False))
            continue
        other = next(r for r in rooms.sides[door] if r != side)
        drive = room != side and (
            room is None or other in rooms.reach(room, remaining, without=door))
        out.append(Closing(door, side, drive))
        room, remaining = side, remaining - {door}
    return out


def one_side_strands(door: str, links: Sequence[Link], open_now: Mapping[str, bool],
                     goal: str) -> bool:
    """Whether closing `door` from one of its sides leaves the robot no way to `goal` ("close
    the bathroom door and go to the kitchen" from inside the bathroom): then the side
    matters and the robot is sent to the right one."""
    rooms = _Rooms(links, [door], open_now)
    sides = rooms.sides.get(door, ())
    return any(goal not in rooms.reach(side, frozenset()) for side in sides)

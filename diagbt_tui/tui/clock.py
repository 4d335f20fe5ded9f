"""The simulation clock: speed, pause, and a manual mode for tests.

Real time drives the world through `set_interval` at a fixed rate; in manual mode no
timer advances anything and tests call `DiagbtApp.advance(sim_seconds)` instead.
"""

from __future__ import annotations

from dataclasses import dataclass

#: The simulation steps at this fixed rate on the UI thread.
SIM_HZ = 60.0
#: The tree pane reads a new snapshot at this rate.
TREE_HZ = 10.0
#: The map redraws at most this often.
MAP_FPS = 30.0
#: The speeds `+` and `-` move between.
SPEEDS = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)


@dataclass
class SimClock:
    """How fast sim time runs against wall time, and whether it runs at all."""

    speed: float = 1.0
    paused: bool = False
    manual: bool = False
    sim_seconds: float = 0.0

    def per_frame(self) -> float:
        """Sim seconds one 60 Hz frame advances (0 when paused or manual)."""
        if self.paused or self.manual:
            return 0.0
        return self.speed / SIM_HZ

    def faster(self) -> float:
        self.speed = next((s for s in SPEEDS if s > self.speed), SPEEDS[-1])
        return self.speed

    def slower(self) -> float:
        self.speed = next((s for s in reversed(SPEEDS) if s < self.speed), SPEEDS[0])
        return self.speed

    def set_speed(self, speed: float) -> float:
        """Clamp to the range `+`/`-` offer; 0 or less is refused by the caller."""
        self.speed = min(max(speed, SPEEDS[0]), SPEEDS[-1])
        return self.speed

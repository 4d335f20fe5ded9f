"""`diagbt bench world`: the headless real-time factor of the apartment.

Runs a long tour (every room and every piece of furniture, opening the closed doors
and driving around the box) through the real engine and behaviours, the tree at
10 Hz and the physics at 60 Hz, and reports simulated seconds per wall second.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import TYPE_CHECKING

from diagbt_tui.bt.spec import Node, action, fallback, sequence

if TYPE_CHECKING:
    from diagbt_tui.world.world import World

HELP = "headless real-time factor of the world on a tour of the apartment"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--world", default="apartment", help="world name or file")
    parser.add_argument("--repeat", type=int, default=3, help="tours to time (default: 3)")
    parser.add_argument("--json", action="store_true", help="print one JSON document")


def go(target: str) -> Node:
    """go_to, driving around an obstacle if it meets one (the paper's pattern)."""
    return fallback(
        action("go_to", target=target),
        sequence(action("avoid_obstacle"), action("go_to", target=target)),
    )


def tour() -> Node:
    """Every room and piece of furniture of the apartment, doors opened on the way."""
    first = ("kitchen", "fridge", "stove", "sink", "counter", "kitchen_table", "microwave",
             "living_room", "shelf", "desk", "couch", "coffee_table", "tv", "hallway",
             "shoe_rack", "bedroom_door")
    bedroom = ("bedroom", "bed", "nightstand", "wardrobe", "bathroom_door")
    bathroom = ("bathroom", "bathtub", "bathroom_sink", "bathroom_cabinet", "charging_dock")
    return sequence(
        *map(go, first), action("open", target="bedroom_door"),
        *map(go, bedroom), action("open", target="bathroom_door"),
        *map(go, bathroom),
    )


def _time_world(world: World) -> list[float]:
    """Accumulate the wall time spent inside `world.advance` (the physics side)."""
    spent = [0.0]
    advance = world.advance

    def timed(sim_seconds: float) -> None:
        t = time.perf_counter()
        advance(sim_seconds)
        spent[0] += time.perf_counter() - t

    world.advance = timed  # type: ignore[method-assign]
    return spent


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.errors import DiagbtError
    from diagbt_tui.world.runner import run_tree
    from diagbt_tui.world.world import World

    if args.repeat < 1:
        raise DiagbtError("--repeat must be at least 1")
    t0 = time.perf_counter()
    base = World.load(args.world)
    load_s = time.perf_counter() - t0
    factors, cpu_factors, world_factors, sims, walls = [], [], [], [], []
    status = "SUCCESS"
    for _ in range(args.repeat):
        world = base.copy()
        in_world = _time_world(world)
        start, cpu = time.perf_counter(), time.process_time()
        result = run_tree(world, tour(), max_sim_seconds=1800)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        status = result.status.value
        sims.append(result.sim_seconds)
        walls.append(wall)
        factors.append(result.sim_seconds / wall)
        cpu_factors.append(result.sim_seconds / cpu)
        world_factors.append(result.sim_seconds / in_world[0])
    doc = {
        "benchmark": "world real-time factor (tour of every room and piece of furniture)",
        "status": status,
        "sim_seconds": round(sims[-1], 1),
        "wall_seconds": [round(w, 3) for w in walls],
        "real_time_factor_median": round(statistics.median(factors), 1),
        "real_time_factor_min": round(min(factors), 1),
        "cpu_time_factor_median": round(statistics.median(cpu_factors), 1),
        "world_only_factor_median": round(statistics.median(world_factors), 1),
        "world_load_seconds": round(load_s, 3),
        "distance_battery_used": round(100 - world.battery, 1),
    }
    if args.json:
        print(json.dumps(doc))
    else:
        print(f"tour: {status} in {doc['sim_seconds']:g} simulated seconds "
              f"(battery used {doc['distance_battery_used']:g} %)")
        print(f"wall seconds per tour: {', '.join(f'{w:.3f}' for w in walls)}")
        print(f"real-time factor: median {doc['real_time_factor_median']:g}x, "
              f"worst {doc['real_time_factor_min']:g}x (sim seconds per wall second)")
        print(f"sim seconds per CPU second: median {doc['cpu_time_factor_median']:g}x; "
              f"physics + controller alone (engine ticks excluded): "
              f"{doc['world_only_factor_median']:g}x")
        print(f"world load: {load_s:.3f} s")
    return 0 if status == "SUCCESS" else 1

"""`diagbt bench tui`: how fast the app starts and how little it costs while running.

Measured in this process, headless (no terminal), at 160x45:
- first frame: from building the app (imports done: warm caches) to its first paint;
- model ready: from building the app to the session being ready (encoder loaded in
  the worker);
- CPU: process CPU time over wall time for a few seconds of the real clock (60 Hz
  sim, 10 Hz tree, 30 fps map) while the robot drives, as % of one core;
- one map frame: `MapPainter.update` + the rows it rebuilds, robot moving each frame
  (and, for comparison, a full repaint: static plan and every row, as after a resize);
- relabel: a 40-node tree whose every status changes, `TreePane.show`.

In a 160x45 pseudo-terminal, from the process's start: first frame, model ready, CPU
while driving, the quit question's delay after ctrl+q, and the seconds from the `y`
that answers it to the process's end.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import time
from pathlib import Path
from typing import Any

from diagbt_tui.bench.printing import print_results

HELP = "the app: first frame, model ready, CPU at 30 fps, map frame, tree relabel"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--seconds", type=float, default=5.0,
                        help="wall seconds of running for the CPU measure")
    parser.add_argument("--instruction", default="go to the bedroom",
                        help="what the robot is told to do while CPU is measured")
    parser.add_argument("--also-encoder", choices=("torch", "onnx"), default=None,
                        help="time the app in the terminal a second time with "
                             "DIAGBT_ENCODER set to this, in the same run, for the ratio")
    parser.add_argument("--against", metavar="DIR",
                        help="a checkout of older code whose app is timed in the terminal "
                             "too, in the same run (figures named terminal_against_...)")
    parser.add_argument("--json", action="store_true")


def run(args: argparse.Namespace) -> int:
    results = _measure_in_terminal(args.seconds, args.instruction)
    if args.against:
        older = _measure_in_terminal(args.seconds, args.instruction, tree=args.against)
        results.update({k.replace("terminal_", "terminal_against_"): v
                        for k, v in older.items()})
    if args.also_encoder:
        other = _measure_in_terminal(args.seconds, args.instruction, args.also_encoder)
        results.update({k.replace("terminal_", f"terminal_{args.also_encoder}_"): v
                        for k, v in other.items()})
        results[f"terminal_model_ready_ratio_{args.also_encoder}"] = round(
            other["terminal_model_ready_s"] / max(results["terminal_model_ready_s"], 1e-9), 2)
    results.update(asyncio.run(_measure(args.seconds, args.instruction)))
    results.update(_map_frame())
    results.update(asyncio.run(_relabel()))
    print_results(results, args.json, width=28)
    return 0


def _measure_in_terminal(seconds: float, instruction: str, encoder: str | None = None,
                         tree: str | None = None) -> dict[str, Any]:
    """The real thing: `diagbt` in a 160x45 pseudo-terminal, its output drained, its
    CPU time read from /proc while the robot drives (`encoder`: DIAGBT_ENCODER for it;
    `tree`: the checkout whose code runs, else this one)."""
    import os
    import pty
    import signal
    import struct
    import sys
    import tempfile
    import termios
    import threading
    from fcntl import ioctl

    skills = tempfile.mkdtemp(prefix="diagbt-bench-")
    started = time.perf_counter()
    pid, fd = pty.fork()
    if pid == 0:  # the child: the app, as `make run` starts it
        os.environ["TERM"] = "xterm-256color"
        if encoder:
            os.environ["DIAGBT_ENCODER"] = encoder
        if tree:  # `-m` puts the working folder first on sys.path
            os.environ["PYTHONPATH"] = str(Path(tree).resolve())
            os.chdir(tree)
        os.execv(sys.executable, [sys.executable, "-m", "diagbt_tui", "tui", "--skills", skills])
    ioctl(fd, termios.TIOCSWINSZ, struct.pack("HHHH", 45, 160, 0, 0))
    seen = bytearray()
    marks: dict[str, float] = {}

    def drain() -> None:
        while True:
            try:
                chunk = os.read(fd, 65536)
            except OSError:
                return
            if not chunk:
                return
            seen.extend(chunk[-4096:] if len(seen) > 1 << 20 else chunk)
            for key, needle in (("frame", b"plan"), ("ready", b"model ready"),
                                ("driving", b"driving"), ("asked", b"Quit (y)")):
                if key not in marks and needle in seen:
                    marks[key] = time.perf_counter() - started

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    try:
        _wait_for(lambda: "ready" in marks, 90.0)
        os.write(fd, instruction.encode() + b"\r")
        time.sleep(1.0)
        cpu0, wall0 = _cpu_seconds(pid), time.perf_counter()
        time.sleep(seconds)
        cpu, wall = _cpu_seconds(pid) - cpu0, time.perf_counter() - wall0
        asked = time.perf_counter()
        os.write(fd, b"\x11")  # ctrl+q, then "y" once asked: quit without saving
        _wait_for(lambda: "asked" in marks, 10.0)
        question = time.perf_counter() - asked if "asked" in marks else float("nan")
        said_y = time.perf_counter()
        os.write(fd, b"y")
        _wait_for(lambda: os.waitpid(pid, os.WNOHANG)[0] != 0, 30.0)
        quit_s = time.perf_counter() - said_y
    finally:
        try:
            os.kill(pid, signal.SIGTERM)
            os.waitpid(pid, 0)
        except (ProcessLookupError, ChildProcessError):
            pass
        os.close(fd)
    return {
        "terminal_first_frame_s": round(marks.get("frame", float("nan")), 2),
        "terminal_model_ready_s": round(marks.get("ready", float("nan")), 2),
        "terminal_cpu_percent_one_core": round(100 * cpu / wall, 1),
        "terminal_robot_was_driving": "driving" in marks,
        "terminal_quit_question_s": round(question, 3),
        "terminal_quit_after_y_s": round(quit_s, 3),
    }


def _wait_for(done: Any, limit: float) -> None:
    end = time.perf_counter() + limit
    while time.perf_counter() < end:
        try:
            if done():
                return
        except ChildProcessError:
            return
        time.sleep(0.05)


def _cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of process `pid` (Linux /proc)."""
    import os

    fields = open(f"/proc/{pid}/stat", encoding="ascii").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


async def _measure(seconds: float, instruction: str) -> dict[str, Any]:
    from diagbt_tui.tui.app import DiagbtApp

    started = time.perf_counter()
    app = DiagbtApp()
    ready: list[float] = []
    async with app.run_test(size=(160, 45)) as pilot:
        while app.mount_seconds is None:
            await pilot.pause(0.01)
        first_frame = app.mount_seconds
        while app.session is None and app.model_state == "loading":
            await asyncio.sleep(0.05)
        ready.append(time.perf_counter() - started)
        app.submit(instruction)
        await app.workers.wait_for_complete()
        await pilot.pause()
        wall0, cpu0, sim0 = time.perf_counter(), time.process_time(), app.sim_time
        await asyncio.sleep(seconds)
        wall = time.perf_counter() - wall0
        cpu = time.process_time() - cpu0
        sim = app.sim_time - sim0
    return {
        "first_frame_ms": round(first_frame * 1000, 1),
        "model_ready_s": round(ready[0], 2),
        "model_state": app.model_state,
        "cpu_percent_one_core": round(100 * cpu / wall, 1),
        "sim_seconds_per_wall_second": round(sim / wall, 2),
    }


def _map_frame() -> dict[str, Any]:
    import math

    from diagbt_tui.tui import session_port as port
    from diagbt_tui.tui.map_render import MapPainter, plain_view

    world = port.load_world("apartment", 0)
    view = plain_view(world.view())
    painter = MapPainter(view, 62, 42)
    times = []
    base = _get_robot(view)
    for i in range(300):
        moved = _move_robot(view, base, 0.05 * i, math.radians(3 * i))
        t0 = time.perf_counter()
        painter.update(moved)
        for row in range(painter.rows):
            painter.strip(row)
        times.append(time.perf_counter() - t0)
    full = []
    for _ in range(20):
        t0 = time.perf_counter()
        fresh = MapPainter(view, 62, 42)
        fresh.update(view)
        full.append(time.perf_counter() - t0)
    return {
        "map_full_repaint_ms_median": round(statistics.median(full) * 1000, 3),
        "map_frame_ms_median": round(statistics.median(times) * 1000, 3),
        "map_frame_ms_p95": round(sorted(times)[int(len(times) * 0.95)] * 1000, 3),
    }


def _get_robot(view: Any) -> tuple[float, float]:
    from diagbt_tui.tui.map_render import _get

    return tuple(_get(_get(view, "robot"), "position"))  # type: ignore[return-value]


def _move_robot(view: Any, base: tuple[float, float], dx: float, heading: float) -> Any:
    """The same view with the robot shifted east by `dx` (wrapping) and turned."""
    import dataclasses

    from diagbt_tui.tui.map_render import _get

    robot = _get(view, "robot")
    position = (base[0] + (dx % 6.0) - 3.0, base[1])
    if isinstance(view, dict):
        return {**view, "robot": {**dict(robot), "position": position, "heading": heading}}
    new_robot = dataclasses.replace(robot, position=position, heading=heading)
    return dataclasses.replace(view, robot=new_robot)


async def _relabel() -> dict[str, Any]:
    from textual.app import App, ComposeResult

    from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
    from diagbt_tui.bt.spec import action, condition, fallback, iter_nodes, sequence
    from diagbt_tui.tui.tree_pane import TreePane

    rooms = ["kitchen", "bedroom", "bathroom", "hallway", "living_room"]
    branches = [
        fallback(condition("in_room", room=r), sequence(action("go_to", target=r),
                 action("look_for", object="phone"), action("say", text=f"in the {r}")))
        for r in rooms * 2
    ]
    spec = sequence(*branches[:6], action("give", object="phone"),
                    action("say", text="done"), action("charge"))
    ids = [node_id for node_id, _ in iter_nodes(spec)]
    nodes = dict(iter_nodes(spec))

    class Host(App[None]):
        def compose(self) -> ComposeResult:
            yield TreePane(id="tree")

    times = []
    async with Host().run_test(size=(160, 45)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(spec, None)
        cycle = [Status.RUNNING, Status.SUCCESS, Status.FAILURE, Status.INVALID]
        for i in range(40):
            status = cycle[i % len(cycle)]
            snap = Snapshot(i, status, tuple(
                NodeState(n, nodes[n], status, f"step {i}") for n in ids))
            t0 = time.perf_counter()
            pane.show(spec, snap)
            times.append(time.perf_counter() - t0)
            await pilot.pause()
    return {
        "tree_nodes": len(ids),
        "relabel_all_ms_median": round(statistics.median(times) * 1000, 3),
        "relabel_all_ms_max": round(max(times) * 1000, 3),
    }

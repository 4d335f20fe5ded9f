"""`diagbt bench start`: what a start costs, measured from outside (new processes).

- `say` of an instruction that needs the encoder, wall seconds from process start to
  exit: this code, and (with `--against DIR`, a checkout of older code) that code, in
  the same run, alternating, so the ratio is not the machine's mood. Every timed run
  says a sentence the encoder has not seen (the vectors of earlier runs are kept on
  disk, so a repeated sentence would not need it); the skill texts' vectors are there
  from a warm-up run, as on any start after the first. A run whose vector file did not
  grow did not use the encoder and is reported as such.
- `say --file` of 200 instructions that need no encoder: wall seconds, per instruction
  ((200 lines - 1 line) / 199, and the whole run / 200), and the same in CPU seconds
  of the child (user + system), which a busy machine inflates far less than wall.
- a cold `import torch`, for scale.

The app's "model ready" is `diagbt bench tui`.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from diagbt_tui.bench.printing import print_results

HELP = "start-up: say needing the encoder, say --file per line, against older code"

#: instructions whose clause no synonym covers: each needs one forward pass
NEEDS_ENCODER = (
    "power down the stove", "wander over to the sofa", "fire up the tv",
    "stroll across to the bathroom", "hurry over to the bed", "deactivate the lamp",
    "saunter to the kitchen", "amble over to the fridge", "shut down the tv",
    "scurry to the hallway", "trot over to the table", "jog to the bedroom",
    "dash across to the sofa", "toddle to the kitchen", "meander to the bathroom",
    "make your way over to the shelf", "head across to the desk", "roll over to the bed",
    "zip over to the fridge", "glide to the living room",
)
WARM_UP = "please wander to the kitchen"
#: instructions a pattern or synonym grounds (no encoder), 200 lines of them
NO_ENCODER = ("go to the kitchen", "open the fridge", "pick up the cup",
              "turn on the tv", "close the door", "go to the bedroom and turn off the lamp",
              "bring me the book", "stop")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--repeat", type=int, default=5, help="timed runs of each (default 5)")
    parser.add_argument("--against", metavar="DIR",
                        help="a checkout of older code to time beside this one")
    parser.add_argument("--json", action="store_true")


def run(args: argparse.Namespace) -> int:
    here = str(Path(__file__).resolve().parents[2])
    trees = {"this": here, **({"against": str(Path(args.against).resolve())}
                              if args.against else {})}
    results: dict[str, Any] = {"trees": trees, "load_before": os.getloadavg()[0]}
    with tempfile.TemporaryDirectory(prefix="diagbt-bench-start-") as tmp:
        work = Path(tmp)
        lines = work / "no_encoder.txt"
        lines.write_text("\n".join(NO_ENCODER[i % len(NO_ENCODER)] for i in range(200)) + "\n")
        one = work / "one.txt"
        one.write_text(NO_ENCODER[0] + "\n")
        caches = {name: _prepared_cache(work / f"cache-{name}") for name in trees}
        for name, tree in trees.items():
            _say(tree, caches[name], work, WARM_UP)  # pyc files, skill-text vectors
        results["import_torch_s"] = _median([_wall([sys.executable, "-c", "import torch"],
                                                    {}) for _ in range(args.repeat)])
        say: dict[str, list[float]] = {name: [] for name in trees}
        used: dict[str, list[bool]] = {name: [] for name in trees}
        for i in range(args.repeat):
            sentence = NEEDS_ENCODER[i % len(NEEDS_ENCODER)]
            for name, tree in trees.items():
                before = _vector_bytes(caches[name])
                say[name].append(_say(tree, caches[name], work, sentence))
                used[name].append(_vector_bytes(caches[name]) > before)
        for name in trees:
            results[f"say_encoder_{name}_s"] = _median(say[name])
            results[f"say_encoder_{name}_runs_s"] = [round(x, 2) for x in say[name]]
            results[f"say_encoder_{name}_grew_vectors"] = sum(used[name])
        runs: dict[str, dict[str, list[tuple[float, float]]]] = {
            name: {"many": [], "few": []} for name in trees}
        for _ in range(args.repeat):  # alternating, as the say runs
            for name, tree in trees.items():
                runs[name]["many"].append(_say_file(tree, caches[name], work, lines))
                runs[name]["few"].append(_say_file(tree, caches[name], work, one))
        for name in trees:
            for unit, at in (("", 0), ("cpu_", 1)):
                many = _median([r[at] for r in runs[name]["many"]])
                few = _median([r[at] for r in runs[name]["few"]])
                results[f"say_file_{name}_200_lines_{unit}s"] = many
                results[f"say_file_{name}_{unit}ms_per_line"] = round(
                    (many - few) / 199 * 1000, 2)
                results[f"say_file_{name}_{unit}ms_per_line_whole"] = round(
                    many / 200 * 1000, 2)
        if "against" in trees:
            results["say_encoder_ratio"] = round(
                results["say_encoder_against_s"] / results["say_encoder_this_s"], 2)
            for unit in ("", "cpu_"):
                results[f"say_file_{unit}ratio"] = round(
                    results[f"say_file_against_{unit}ms_per_line"]
                    / max(results[f"say_file_this_{unit}ms_per_line"], 1e-9), 2)
    results["load_after"] = os.getloadavg()[0]
    print_results(results, args.json, width=36)
    return 0


def _prepared_cache(folder: Path) -> Path:
    """A cache folder of its own holding the user's ONNX files (linked, not rebuilt)
    and no vectors, so what a run reads is what the warm-up wrote."""
    folder.mkdir()
    from diagbt_tui import paths

    for built in sorted(paths.user_cache_dir().glob("minilm-*.onnx")):
        try:
            os.link(built, folder / built.name)
        except OSError:
            shutil.copy2(built, folder / built.name)
    return folder


def _vector_bytes(cache: Path) -> int:
    return sum(p.stat().st_size for p in cache.glob("*.vectors"))


def _env(tree: str, cache: Path, work: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env.update(PYTHONPATH=tree, HF_HUB_OFFLINE="1", TRANSFORMERS_OFFLINE="1",
               TOKENIZERS_PARALLELISM="false", DIAGBT_CACHE=str(cache),
               DIAGBT_SKILLS=str(work / "skills"))
    return env


def _say(tree: str, cache: Path, work: Path, sentence: str) -> float:
    return _timed([sys.executable, "-m", "diagbt_tui", "say", sentence, "--json"],
                  _env(tree, cache, work))[0]


def _say_file(tree: str, cache: Path, work: Path, lines: Path) -> tuple[float, float]:
    return _timed([sys.executable, "-m", "diagbt_tui", "say", "--file", str(lines), "--json"],
                  _env(tree, cache, work))


#: the children's working folder: not a tree's (`-m` puts the working folder first on
#: sys.path, which would run this tree's code for every tree)
_NEUTRAL = tempfile.gettempdir()


def _wall(command: list[str], env: dict[str, str]) -> float:
    return _timed(command, env)[0]


def _timed(command: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall seconds of `command` from outside, and the CPU seconds it used."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(command, env=env or None, stdout=subprocess.DEVNULL, cwd=_NEUTRAL,
                          stderr=subprocess.PIPE, text=True, check=False)
    elapsed = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(command[:5])}: exit {done.returncode}: {done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu


def _median(values: list[float]) -> float:
    return round(statistics.median(values), 3)

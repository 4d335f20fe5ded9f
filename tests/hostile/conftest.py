"""The hostile-input suite: every case of issue 21 as a file or an input.

Each test runs under a time budget the harness enforces (a SIGALRM timer): a case
that hangs fails with "over its budget" instead of blocking the suite. The default
is 20 s; `@pytest.mark.budget(S)` gives a test its own. Commands that might block in
a system call (a pipe, a device) run in a subprocess with `timeout=` as well.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DEFAULT_BUDGET = 20.0


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "budget(seconds): the time a hostile case may take")


class OverBudget(Exception):
    pass


@pytest.fixture(autouse=True)
def budget(request: pytest.FixtureRequest) -> Iterator[float]:
    marker = request.node.get_closest_marker("budget")
    seconds = float(marker.args[0]) if marker else DEFAULT_BUDGET

    def expire(signum: int, frame: object) -> None:
        raise OverBudget(f"{request.node.name} took over its budget of {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield seconds
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def diagbt(*args: str, timeout: float = 60.0, cwd: Path | None = None,
           env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """`diagbt ARGS` in a fresh process, killed after `timeout` seconds (a failure)."""
    environment = {**os.environ, "PYTHONPATH": str(REPO), "HF_HUB_OFFLINE": "1",
                   "TRANSFORMERS_OFFLINE": "1", "TOKENIZERS_PARALLELISM": "false",
                   **(env or {})}
    return subprocess.run([sys.executable, "-m", "diagbt_tui", *args], capture_output=True,
                          text=True, timeout=timeout, cwd=cwd, env=environment,
                          stdin=subprocess.DEVNULL)


def one_line(result: subprocess.CompletedProcess[str]) -> str:
    """The one stderr line of a refused command (exit status 2), or a failure."""
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2, (result.returncode, result.stdout[-500:], result.stderr)
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    return lines[0]

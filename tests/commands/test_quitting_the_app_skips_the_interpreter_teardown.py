"""Leaving the app: exit handlers and output flushed, the interpreter not taken apart
(its teardown would be most of the seconds between the user's `y` and the process ending)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

SCRIPT = """
import atexit, sys
from diagbt_tui.commands.tui import leave_now

class Torn:
    def __del__(self):
        print("torn down", flush=True)

kept = Torn()
atexit.register(lambda: print("exit handler ran"))
sys.stdout.write("buffered, not yet flushed")
leave_now(3)
print("after leaving")
"""


def test_leaving_runs_exit_handlers_and_flushes_but_tears_nothing_down(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    done = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True,
                          text=True, timeout=120, cwd=tmp_path, check=False)
    assert done.returncode == 3, done.stderr
    assert "buffered, not yet flushed" in done.stdout
    assert "exit handler ran" in done.stdout
    assert "torn down" not in done.stdout and "after leaving" not in done.stdout
    assert done.stderr == ""

"""The robot says byte for byte what the recorded baseline says, to every transcript,
every instruction of the language tables and a sample of them run to the end
(tests/dialogue/replies.py builds the document; timings and temporary paths masked)."""

from __future__ import annotations

import difflib
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import replies  # noqa: E402  (a script beside this test, runnable on its own)


@pytest.mark.slow
def test_every_reply_is_the_recorded_one() -> None:
    have = replies.dump(replies.record())
    want = replies.BASELINE.read_text(encoding="utf-8")
    diff = list(difflib.unified_diff(want.splitlines(), have.splitlines(), "baseline",
                                     "now", n=2, lineterm=""))
    assert not diff, "\n".join(diff[:80])

"""The skills the transcripts of tests/transcripts teach, learned by replaying them.

Each transcript replays into its own memory folder (the Fig. 6 halves share one, as a
user coming back the next day; the corrupt-memory story starts from its folder), once
per process. `taught_skills()` is every learned skill found there, by folder.
"""

from __future__ import annotations

import contextlib
import functools
import io
import shutil
import tempfile
from pathlib import Path

from diagbt_tui.memory.skill import Skill
from diagbt_tui.memory.store import SkillStore

TRANSCRIPTS = Path(__file__).resolve().parent / "transcripts"


@functools.cache
def taught_memories() -> dict[str, Path]:
    """Transcript stem -> the memory folder it was replayed into."""
    from diagbt_tui.cli import main

    root = Path(tempfile.mkdtemp(prefix="diagbt-taught-"))
    folders: dict[str, Path] = {}
    for path in sorted(TRANSCRIPTS.glob("*.yaml")):
        stem = path.stem
        folder = root / ("fig6" if stem.startswith("fig6_") else stem)
        if stem == "corrupt_memory" and not folder.exists():
            shutil.copytree(TRANSCRIPTS / "memory_corrupt", folder)
        with contextlib.redirect_stdout(io.StringIO()), \
                contextlib.redirect_stderr(io.StringIO()):
            main(["replay", str(path), "--skills", str(folder)])
        folders[stem] = folder
    return folders


def taught_skills() -> dict[Path, list[Skill]]:
    """Every learned skill of every replayed memory, by folder (each folder once)."""
    out: dict[Path, list[Skill]] = {}
    for folder in dict.fromkeys(taught_memories().values()):
        learned = SkillStore(user_dir=folder).learned()
        if learned:
            out[folder] = learned
    return out

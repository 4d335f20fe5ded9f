"""What the robot says to a fixed set of inputs, as one JSON document, for the
byte-identical check of tests/dialogue/test_replies_unchanged.py.

The document holds, timing fields masked:
- every transcript of tests/transcripts replayed (each turn's `replay --json` object,
  the tree of every plan reply, the world facts at the end);
- every instruction of tests/language/regression.yaml and heldout.yaml as `say --json`;
- a sample of them as `say --json --run` (how running the plan ended).

Record the baseline after a deliberate change of behaviour (and only then):

    PYTHONPATH=. .venv/bin/python tests/dialogue/replies.py --record
"""

from __future__ import annotations

import json
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[2]
TRANSCRIPTS = ROOT / "tests" / "transcripts"
TABLES = [ROOT / "tests" / "language" / "regression.yaml",
          ROOT / "tests" / "language" / "heldout.yaml"]
BASELINE = Path(__file__).with_name("replies_baseline.json")
MASKED = frozenset({"parse_ms"})  # wall-clock timings, different on every run
RUN_EVERY = 4  # every 4th instruction of the tables is also run to the end


def _masked(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: ("<masked>" if k in MASKED else _masked(v)) for k, v in value.items()}
    if isinstance(value, list):
        return [_masked(v) for v in value]
    return value


def _replay(path: Path, skills_dir: Path, encoder: Any) -> dict[str, Any]:
    from diagbt_tui.bt.canonical import to_dict
    from diagbt_tui.commands.replay import open_session
    from diagbt_tui.dialogue.replay import play
    from diagbt_tui.dialogue.transcript import load_transcript

    transcript = load_transcript(path)
    session = open_session(transcript.world, transcript.seed, skills_dir, encoder,
                           transcript_name=path.name, skills_source=transcript.skills)
    turns = []
    for result in play(session, transcript, strict=True):
        turn = result.to_dict()
        trees = [to_dict(r.tree) for r in result.replies if r.tree is not None]
        if trees:
            turn["trees"] = trees
        turn["asked"] = session.pending is not None
        turns.append(turn)
    return {"startup": [r.to_dict() for r in session.startup], "turns": turns,
            "facts": session.facts(), "skills": sorted(session.store.names())}


def _transcripts(encoder: Any) -> dict[str, Any]:
    import shutil

    from diagbt_tui.dialogue.replay import seed_memory
    from diagbt_tui.dialogue.transcript import load_transcript

    out: dict[str, Any] = {}
    with tempfile.TemporaryDirectory(prefix="diagbt-replies-") as tmp:
        for path in sorted(TRANSCRIPTS.glob("*.yaml")):
            if path.name.startswith("fig6_"):
                continue
            with tempfile.TemporaryDirectory(dir=tmp) as one:
                skills = seed_memory(load_transcript(path), one, path)
                out[path.stem] = _replay(path, skills, encoder)
        shared = Path(tmp) / "fig6"  # the two halves share one memory, as in the story
        shutil.rmtree(shared, ignore_errors=True)
        for half in ("fig6_part1", "fig6_part2"):
            out[half] = _replay(TRANSCRIPTS / f"{half}.yaml", shared, encoder)
    return out


def _instructions() -> list[str]:
    said: list[str] = []
    for table in TABLES:
        for case in yaml.safe_load(table.read_text(encoding="utf-8")):
            said.append(str(case["say"]))
    return said


def _say(encoder: Any) -> dict[str, Any]:
    from diagbt_tui.dialogue.oneturn import OneTurn
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.world import World

    texts = _instructions()
    with tempfile.TemporaryDirectory(prefix="diagbt-replies-say-") as tmp:
        store = SkillStore(user_dir=Path(tmp) / "skills")
        world = World.load("apartment", seed=0)
        turns = OneTurn(world.copy, store, encoder, 0, world_name="apartment")
        said = [turns.answer(text) for text in texts]
        run = [turns.answer(text, run=True, max_sim_seconds=600.0)
               for text in texts[::RUN_EVERY]]
    return {"say": said, "say_run": run}


def record() -> dict[str, Any]:
    """The whole document (about a minute and a half on two cores)."""
    from diagbt_tui.language.encoder import shared_encoder

    encoder = shared_encoder()
    return _masked({"transcripts": _transcripts(encoder), **_say(encoder)})


def dump(doc: dict[str, Any]) -> str:
    """`doc` as text, the temporary memory folders' paths masked (they differ per run)."""
    text = json.dumps(doc, indent=1, sort_keys=True, ensure_ascii=False) + "\n"
    return re.sub(r"[^\s'\"]*/diagbt-replies-[^\s'\"]*?/skills/", "<memory>/", text)


if __name__ == "__main__":
    text = dump(record())
    if "--record" in sys.argv:
        BASELINE.write_text(text, encoding="utf-8")
        print(f"recorded {BASELINE}")
    else:
        sys.stdout.write(text)

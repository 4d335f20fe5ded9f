"""Playing a transcript in the app: visibly (`diagbt replay FILE --tui`) or headless
for a screenshot (`diagbt tui --headless --transcript F --screenshot OUT.svg`).

The player only feeds the recorded user turns to the app and waits as the transcript
says; what happens is the session's business. Checking `expect` turns is
`diagbt replay --check`'s job; here they are shown as notes.
"""

from __future__ import annotations

import asyncio
import tempfile
from pathlib import Path
from typing import Any

from diagbt_tui.dialogue.replay import move_thing
from diagbt_tui.dialogue.transcript import (
    MAX_IDLE_SECONDS,
    ExpectTurn,
    MoveTurn,
    Transcript,
    UserTurn,
    WaitTurn,
    load_transcript,
)
from diagbt_tui.tui import session_port as port

#: Sim seconds the headless player advances between looks at the transcript.
HEADLESS_STEP = 0.1


class TranscriptPlayer:
    """Feeds a transcript's turns to a running app, one when the previous is done."""

    def __init__(self, transcript: Transcript) -> None:
        self.turns = list(transcript.turns)
        self.index = 0
        self._wait_started: float | None = None

    @property
    def done(self) -> bool:
        return self.index >= len(self.turns)

    def tick(self, app: Any) -> bool:
        """Play what can be played now; True if the player waits for sim time to pass."""
        while not self.done:
            if app.busy or app.session is None:
                return False
            turn = self.turns[self.index]
            now = app.sim_time
            if isinstance(turn, UserTurn):
                if turn.at is not None and now + 1e-9 < turn.at:
                    return True
                app.submit(turn.text)
            elif isinstance(turn, WaitTurn):
                if self._wait_started is None:
                    self._wait_started = now
                waited = now - self._wait_started
                limit = MAX_IDLE_SECONDS if turn.idle else float(turn.seconds or 0.0)
                if waited + 1e-9 < limit and not (turn.idle and port.is_idle(app.session)):
                    return True
                self._wait_started = None
            elif isinstance(turn, MoveTurn):
                failed = move_thing(app.session.world, turn)
                app.note("; ".join(failed) or f"move: {turn.thing} to {turn.to}")
            elif isinstance(turn, ExpectTurn):
                app.note(f"expect: {describe_checks(turn.checks)}")
            self.index += 1
        return False


def describe_checks(checks: Any, top: bool = True) -> str:
    """An `expect` turn in words for the chat: `tree has go_to(kitchen); status SUCCESS`."""
    if isinstance(checks, dict):
        parts = [f"{key} ({describe_checks(value, False)})" if isinstance(value, dict) and not top
                 else f"{key} {describe_checks(value, False)}" for key, value in checks.items()]
        return ("; " if top else ", ").join(parts)
    if isinstance(checks, (list, tuple)):
        return ", ".join(describe_checks(item, False) for item in checks)
    return str(checks)


def _skills_folder(transcript: Transcript, skills_dir: Path | None,
                   path: Path | None) -> tuple[Path, Any]:
    """The memory to play in: `skills_dir`, else a temporary folder seeded exactly as
    `diagbt replay` seeds it (the transcript's `skills:` and `learned_at_start`)."""
    if skills_dir is not None:
        return skills_dir, None
    from diagbt_tui.dialogue.replay import seed_memory

    temp = tempfile.TemporaryDirectory(prefix="diagbt-replay-")
    return seed_memory(transcript, temp.name, path or Path.cwd() / "transcript.yaml"), temp


def _refuse_other_skills(transcript: Transcript, folder: Path, path: Path) -> None:
    """Raise FileFormatError, as `diagbt replay` does, if the memory in `folder` lacks a
    skill the transcript started with or holds a different one."""
    from diagbt_tui.dialogue.replay import missing_skill
    from diagbt_tui.errors import FileFormatError
    from diagbt_tui.memory.store import SkillStore

    other_skill = missing_skill(transcript, SkillStore(user_dir=folder))
    if other_skill:
        raise FileFormatError(path, other_skill)


def run_replay(path: Path, speed: float = 1.0, skills_dir: Path | None = None,
               world: str | None = None) -> int:
    """Play transcript `path` visibly in the app at `speed`x (in `world`, if given,
    instead of the transcript's own); the exit status."""
    import dataclasses

    from diagbt_tui.tui.app import DiagbtApp

    transcript = load_transcript(path)
    if world:
        transcript = dataclasses.replace(transcript, world=world)
    folder, temp = _skills_folder(transcript, skills_dir, path)
    try:
        _refuse_other_skills(transcript, folder, path)
        app = DiagbtApp(world=transcript.world, skills_dir=folder, seed=transcript.seed)
        app.clock.set_speed(speed)
        app.player = TranscriptPlayer(transcript)
        return int(app.run() or 0)
    finally:
        if temp is not None:
            temp.cleanup()


def run_headless(
    transcript_path: Path | None,
    screenshot: Path,
    size: tuple[int, int] = (160, 45),
    *,
    world: str = "apartment",
    skills_dir: Path | None = None,
    seed: int = 0,
) -> int:
    """Play a transcript (if any) with no terminal and save the last screen as SVG."""
    from diagbt_tui.atomic import atomic_write_text
    from diagbt_tui.tui.app import DiagbtApp

    transcript = load_transcript(transcript_path) if transcript_path else Transcript(world, seed)
    folder, temp = _skills_folder(transcript, skills_dir, transcript_path)
    app = DiagbtApp(world=transcript.world, skills_dir=folder, seed=transcript.seed,
                    manual_clock=True)
    player = TranscriptPlayer(transcript)

    async def drive(pilot: Any) -> None:
        await play_headless(app, player, pilot)
        atomic_write_text(screenshot, app.export_screenshot())
        app.exit(0)

    try:
        return int(app.run(headless=True, size=size, auto_pilot=drive) or 0)
    finally:
        if temp is not None:
            temp.cleanup()


async def play_headless(app: Any, player: TranscriptPlayer, pilot: Any) -> None:
    """Step the manual clock only while the transcript waits for sim time."""
    await app.workers.wait_for_complete()
    while not player.done and app.model_state != "failed":
        waits = player.tick(app)
        if app.busy or app.session is None:
            await app.workers.wait_for_complete()
            await pilot.pause()
        elif waits:
            app.advance(HEADLESS_STEP)
            await asyncio.sleep(0)
    await pilot.pause()

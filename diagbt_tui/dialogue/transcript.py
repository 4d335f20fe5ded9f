"""The transcript format: what the TUI records and `diagbt replay` plays.

    diagbt_transcript: 1
    world: apartment
    seed: 0
    skills: shipped           # or a folder to start from
    turns:
      - user: go to the bedroom
        at: 0.0               # sim seconds (optional: right after the previous turn)
        robot: I'll open the bedroom door and go to the bedroom.
      - wait: idle            # until the tree ends or the robot asks (<= 300 sim s)
      - wait: 5               # or this many sim seconds
      - expect:
          reply: {kind: question, contains: which}
          status: SUCCESS
          world: {robot_room: bedroom, objects: {phone: user}}
          skills: {has: [find]}
          tree: {has: [avoid_obstacle], lacks: [], edited: [go_to]}

Loading checks every field and names the turn that is wrong (FileFormatError with the
line); dumping writes the same form back, so a recorded session replays as it was.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Union

import yaml

from diagbt_tui.dialogue.phrases import WordsLoader
from diagbt_tui.errors import FileFormatError
from diagbt_tui.yamlfile import yaml_error

FORMAT_VERSION = 1
EXPECT_KEYS = frozenset({"reply", "status", "world", "skills", "tree", "asked", "startup"})
STATUSES = frozenset({"SUCCESS", "FAILURE", "RUNNING", "INVALID", "NONE"})
MAX_IDLE_SECONDS = 300.0


@dataclass(frozen=True)
class UserTurn:
    """The user says `text` (at sim second `at`, if given); `robot` is what was recorded."""

    text: str
    at: float | None = None
    robot: str | None = None
    line: int | None = None


@dataclass(frozen=True)
class WaitTurn:
    """Run the world: until idle (`seconds` None) or for `seconds` sim seconds."""

    seconds: float | None = None
    line: int | None = None

    @property
    def idle(self) -> bool:
        return self.seconds is None


@dataclass(frozen=True)
class ExpectTurn:
    """Checks on the state after the previous turns (see the module docstring)."""

    checks: Mapping[str, Any]
    line: int | None = None


Turn = Union[UserTurn, WaitTurn, ExpectTurn]


@dataclass(frozen=True)
class Transcript:
    """One conversation: the world, seed, starting skills and the turns."""

    world: str = "apartment"
    seed: int = 0
    skills: str = "shipped"
    turns: tuple[Turn, ...] = ()
    path: str | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)


# --- reading ------------------------------------------------------------------------


class _LineLoader(WordsLoader):
    """A SafeLoader that remembers the line of every mapping (for error messages)."""


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> dict[str, Any]:
    mapping: dict[str, Any] = dict(yaml.SafeLoader.construct_mapping(loader, node, deep=True))  # type: ignore[arg-type]
    mapping["__line__"] = node.start_mark.line + 1
    return mapping


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _strip_lines(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _strip_lines(v) for k, v in value.items() if k != "__line__"}
    if isinstance(value, list):
        return [_strip_lines(v) for v in value]
    return value


def load_transcript(path: str | Path) -> Transcript:
    """Read and validate a transcript file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise FileFormatError(path, f"cannot read: {err.strerror or err}") from None
    return parse_transcript(text, path)


def parse_transcript(text: str, path: str | Path = "<transcript>") -> Transcript:
    """Validate the YAML text of a transcript."""
    try:
        data = yaml.load(text, Loader=_LineLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as err:
        raise yaml_error(path, err) from None
    if not isinstance(data, dict):
        raise FileFormatError(path, "a transcript is a mapping with diagbt_transcript, turns", 1)
    version = data.get("diagbt_transcript")
    if version != FORMAT_VERSION:
        raise FileFormatError(
            path, f"expected 'diagbt_transcript: {FORMAT_VERSION}', got {version!r}", 1
        )
    raw_turns = data.get("turns") or []
    if not isinstance(raw_turns, list):
        raise FileFormatError(path, "turns must be a list", data.get("__line__"))
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise FileFormatError(path, f"seed must be a whole number, got {seed!r}", 1)
    turns = tuple(_turn(t, path, i) for i, t in enumerate(raw_turns))
    meta = {k: _strip_lines(v) for k, v in data.items()
            if k not in ("diagbt_transcript", "world", "seed", "skills", "turns", "__line__")}
    return Transcript(
        world=str(data.get("world", "apartment")),
        seed=seed,
        skills=str(data.get("skills", "shipped")),
        turns=turns,
        path=str(path),
        meta=meta,
    )


def _turn(raw: Any, path: str | Path, index: int) -> Turn:
    where = f"turn {index + 1}"
    if not isinstance(raw, dict):
        raise FileFormatError(path, f"{where}: expected user, wait or expect, got {raw!r}")
    line = raw.get("__line__")
    keys = set(raw) - {"__line__"}
    if "user" in keys:
        extra = keys - {"user", "at", "robot"}
        if extra:
            listed = ", ".join(sorted(extra))
            raise FileFormatError(path, f"{where}: unknown field(s) {listed}", line)
        at = raw.get("at")
        if at is not None and (isinstance(at, bool) or not isinstance(at, (int, float)) or at < 0):
            raise FileFormatError(path, f"{where}: 'at' must be sim seconds >= 0, got {at!r}", line)
        robot = raw.get("robot")
        return UserTurn(str(raw["user"] if raw["user"] is not None else ""),
                        None if at is None else float(at),
                        None if robot is None else str(robot), line)
    if keys == {"wait"}:
        wait = raw["wait"]
        if wait == "idle":
            return WaitTurn(None, line)
        if isinstance(wait, bool) or not isinstance(wait, (int, float)) or wait < 0:
            raise FileFormatError(path, f"{where}: wait is 'idle' or seconds, got {wait!r}", line)
        return WaitTurn(float(wait), line)
    if keys == {"expect"}:
        checks = raw["expect"]
        if not isinstance(checks, dict):
            raise FileFormatError(path, f"{where}: expect must be a mapping", line)
        unknown = set(checks) - EXPECT_KEYS - {"__line__"}
        if unknown:
            raise FileFormatError(
                path, f"{where}: unknown expectation(s) {', '.join(sorted(unknown))} "
                f"(known: {', '.join(sorted(EXPECT_KEYS))})", line)
        status = checks.get("status")
        if status is not None and str(status).upper() not in STATUSES:
            raise FileFormatError(path, f"{where}: unknown status {status!r}", line)
        return ExpectTurn(_strip_lines(checks), line)
    raise FileFormatError(path, f"{where}: expected one of user, wait, expect", line)


# --- writing ------------------------------------------------------------------------


def transcript_to_dict(transcript: Transcript) -> dict[str, Any]:
    """The YAML form of a transcript (what `dump_transcript` writes)."""
    turns: list[dict[str, Any]] = []
    for turn in transcript.turns:
        if isinstance(turn, UserTurn):
            entry: dict[str, Any] = {"user": turn.text}
            if turn.at is not None:
                entry["at"] = round(turn.at, 3)
            if turn.robot is not None:
                entry["robot"] = turn.robot
            turns.append(entry)
        elif isinstance(turn, WaitTurn):
            turns.append({"wait": "idle" if turn.idle else turn.seconds})
        else:
            turns.append({"expect": dict(turn.checks)})
    return {
        "diagbt_transcript": FORMAT_VERSION,
        "world": transcript.world,
        "seed": transcript.seed,
        "skills": transcript.skills,
        **dict(transcript.meta),
        "turns": turns,
    }


def dump_transcript(transcript: Transcript) -> str:
    """The transcript as YAML text."""
    return yaml.safe_dump(
        transcript_to_dict(transcript), sort_keys=False, allow_unicode=True, width=100
    )


def save_transcript(transcript: Transcript, path: str | Path) -> None:
    """Write a transcript atomically."""
    from diagbt_tui.atomic import atomic_write_text

    atomic_write_text(Path(path), dump_transcript(transcript))

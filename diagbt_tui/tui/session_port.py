"""The one seam between the app and the core: build a world and a session, read replies.

The app presents whatever the dialogue `Session` says; this module only constructs
it and reads the fields of its replies. Nothing here decides anything.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ReplyView:
    """What the chat needs from one of the session's replies."""

    kind: str
    text: str
    options: tuple[str, ...] = ()


def read_reply(reply: Any) -> ReplyView:
    """A session Reply (or a plain string) as the chat shows it."""
    if isinstance(reply, str):
        return ReplyView("info", reply)
    kind = getattr(reply, "kind", "info")
    kind = getattr(kind, "value", kind)
    options = tuple(str(o) for o in (getattr(reply, "options", None) or ()))
    return ReplyView(str(kind), str(getattr(reply, "text", reply)), options)


def load_world(name: str, seed: int) -> Any:
    """The world the map draws (built on the UI thread: it is fast)."""
    from diagbt_tui.world.world import World

    return World.load(name, seed)


def build_session(world: Any, skills_dir: Path | None, seed: int) -> Any:
    """Load the encoder and build the dialogue session (slow: call from a worker)."""
    from diagbt_tui.dialogue.session import Session
    from diagbt_tui.language.encoder import shared_encoder

    encoder = shared_encoder()
    load = getattr(encoder, "load", None)
    if load is not None:
        load()
    return Session.create(world=world, skills_dir=skills_dir, encoder=encoder, seed=seed)


def startup_notes(session: Any) -> list[str]:
    """Problems the session met while starting (a corrupt skill file, say)."""
    notes = getattr(session, "startup_notes", None)
    if callable(notes):
        notes = notes()
    return [str(n) for n in (notes or ())]


def last_edit_ids(session: Any) -> frozenset[str]:
    return frozenset(getattr(session, "last_edit_ids", ()) or ())


def world_facts(world: Any) -> dict[str, Any]:
    if world is None:
        return {}
    try:
        return dict(world.facts())
    except AttributeError:
        return {}


def sim_seconds(world: Any, fallback: float) -> float:
    """The world's own clock when it has one (it is the one transcripts use)."""
    value = getattr(world, "time", None)
    return float(value) if isinstance(value, (int, float)) else fallback


def skill_count(session: Any) -> int | None:
    store = getattr(session, "store", None)
    return None if store is None else len(store)


def explain(session: Any, node_id: str) -> str:
    """Why the node is in the tree, in the session's words."""
    text = session.explain(node_id)
    return str(text) if text else f"node {node_id}: no explanation recorded"


def default_transcript_path() -> Path:
    import time

    return Path.cwd() / f"diagbt-transcript-{time.strftime('%Y%m%d-%H%M%S')}.yaml"


def default_export_path() -> Path:
    return Path.cwd() / "diagbt-skills.xml"


def save_transcript(session: Any, path: Path) -> None:
    session.save_transcript(path)


def export_skills(session: Any, path: Path) -> int:
    """Write every learned skill as one BT.CPP XML file; return how many."""
    from diagbt_tui.errors import DiagbtError
    from diagbt_tui.memory.atomic import atomic_write_text
    from diagbt_tui.memory.cli import export_btcpp

    learned = list(session.store.learned())
    if not learned:
        raise DiagbtError("no learned skills yet: teach the robot one first")
    atomic_write_text(path, export_btcpp(session.store, learned))
    return len(learned)


def describe_skills(session: Any, name: str | None, show: bool) -> str:
    """/skills: the names by kind; /show NAME: one skill's description and tree."""
    store = getattr(session, "store", None)
    if store is None:
        return "the skills are still loading"
    if show:
        from diagbt_tui.bt.render import render_text

        if not name:
            return "/show needs a skill name, e.g. /show go_to"
        skill = store.get(name)
        if skill is None:
            return f"no skill called {name!r} (see /skills)"
        lines = [f"{skill.name}: {skill.description}"]
        if skill.tree is not None:
            lines.append(render_text(skill.tree).rstrip())
        return "\n".join(lines)
    learned = {s.name for s in store.learned()}
    shipped = [n for n in store.names() if n not in learned]
    text = f"{len(shipped)} built in: {', '.join(shipped)}"
    if learned:
        text += f"\n{len(learned)} learned: {', '.join(sorted(learned))}"
    return text


def is_idle(session: Any) -> bool:
    """No tree running and no question waiting: a `wait: idle` turn is over."""
    idle = getattr(session, "idle", None)
    if callable(idle):
        idle = idle()
    if idle is not None:
        return bool(idle)
    snapshot = session.snapshot()
    return snapshot is None or snapshot.status.value != "RUNNING"

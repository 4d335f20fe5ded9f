"""The one seam between the app and the core: build a world and a session, read replies.

The app presents whatever the dialogue `Session` says; this module only constructs
it and reads the fields of its replies. Nothing here decides anything.
"""

from __future__ import annotations

import enum
import logging
import threading
from concurrent.futures import Future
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


def preload() -> None:
    """Import what reads `sys.stdout` at import time (py_trees) before Textual captures it."""
    import py_trees  # noqa: F401


def load_world(name: str, seed: int) -> Any:
    """The world the map draws (built on the UI thread: it is fast)."""
    from diagbt_tui.world.world import World

    return World.load(name, seed)


def build_session(world: Any, skills_dir: Path | None, seed: int,
                  world_name: str = "apartment") -> Any:
    """Load the encoder and build the dialogue session (slow: call from a worker)."""
    from diagbt_tui.dialogue.session import Session
    from diagbt_tui.language.encoder import shared_encoder

    encoder = shared_encoder()
    load = getattr(encoder, "load", None)
    if load is not None:
        load()
    return Session.create(world, skills_dir, encoder, seed, world_name=world_name,
                          skills_source=_skills_source(skills_dir))


@dataclass(frozen=True)
class Loading:
    """A session being built: its future result and the thread building it."""

    future: Future[Any]
    thread: threading.Thread


def build_session_in_background(world: Any, skills_dir: Path | None, seed: int,
                                world_name: str = "apartment") -> Loading:
    """`build_session` in a daemon thread: quitting while the model loads then need not
    wait the seconds it takes (a thread pool's threads are joined at exit)."""
    future: Future[Any] = Future()

    def run() -> None:
        try:
            future.set_result(build_session(world, skills_dir, seed, world_name))
        except BaseException as err:  # handed to whoever waits on the future
            future.set_exception(err)

    thread = threading.Thread(target=run, name="diagbt-load", daemon=True)
    thread.start()
    return Loading(future, thread)


def _skills_source(skills_dir: Path | None) -> str:
    """What a saved transcript starts from: "shipped", or the folder if it holds skills."""
    if skills_dir is not None and any(Path(skills_dir).glob("*.yaml")):
        return str(skills_dir)
    return "shipped"


def startup_replies(session: Any) -> list[Any]:
    """What the session says on starting (a corrupt skill file, say)."""
    return list(getattr(session, "startup", ()) or ())


def pop_events(session: Any) -> list[Any]:
    """What the robot said on its own since the last look (task done or failed)."""
    return list(session.pop_events()) if session is not None else []


def last_edit_ids(session: Any) -> frozenset[str]:
    return frozenset(getattr(session, "last_edit_ids", ()) or ())


def world_facts(world: Any) -> dict[str, Any]:
    if world is None:
        return {}
    try:
        return dict(world.facts())
    except AttributeError:
        return {}


def holding_name(world: Any, facts: dict[str, Any]) -> str | None:
    """What the robot holds as a person calls it ("blue mug", not the id "blue_mug")."""
    held = facts.get("holding")
    if not held:
        return None
    from diagbt_tui.errors import DiagbtError

    try:
        return str(world.name(held)).removeprefix("the ")
    except (AttributeError, DiagbtError):
        return str(held)


def sim_seconds(session: Any, fallback: float) -> float:
    """The session's clock (the one transcripts use), else the app's own count."""
    value = getattr(session, "sim_time", None)
    return float(value) if isinstance(value, (int, float)) else fallback


def skill_count(session: Any) -> int | None:
    store = getattr(session, "store", None)
    return None if store is None else len(store)


def explain(session: Any, node_id: str) -> str:
    """Why the node is in the tree: the words and the rule the session recorded."""
    for item in getattr(session, "explain", ()) or ():
        if getattr(item, "node_id", None) == node_id:
            words, by = getattr(item, "words", ""), getattr(item, "by", "")
            score = getattr(item, "score", None)
            text = f'from "{words}"' if words else "no words of yours"
            text += f", by {by}" if by else ""
            if isinstance(score, (int, float)):
                text += f" (score {score:.2f})"
            return text
    return "not from your words: the robot added it (a repair, a habit or an edit)"


class Expected(enum.Enum):
    """What the robot waits for from the user, as the input line hints it."""

    INSTRUCTION = "instruction"  # nothing asked: a new instruction
    LESSON_STEP = "lesson_step"  # teaching: the next step, or "done"
    YES_NO = "yes_no"  # an offer or a conflict: yes or no
    ONCE_OR_ALWAYS = "once_or_always"  # a habit offered: yes, yes from now on, or no
    CHOICE = "choice"  # which one: a number of the options, or a name
    ANSWER = "answer"  # an unknown name, a spelling: words


#: Pending.kind -> what its answer is (dialogue/pending.py lists the kinds)
_EXPECTED = {"teach": Expected.LESSON_STEP, "offer_teach": Expected.YES_NO,
             "conflict": Expected.YES_NO, "relearn": Expected.YES_NO,
             "forget": Expected.YES_NO, "which": Expected.CHOICE,
             "habit_offer": Expected.ONCE_OR_ALWAYS}


def expected_input(session: Any, asked: tuple[str, ...] = ()) -> Expected:
    """What the session waits for: nothing pending, an instruction; a habit offered,
    its three answers; else the options of the last question (`asked`: yes and no, or a
    choice), else its pending kind."""
    pending = getattr(session, "pending", None)
    if pending is None:
        return Expected.INSTRUCTION
    if _EXPECTED.get(getattr(pending, "kind", "")) is Expected.ONCE_OR_ALWAYS:
        return Expected.ONCE_OR_ALWAYS
    if asked:
        return Expected.YES_NO if tuple(asked) == ("yes", "no") else Expected.CHOICE
    return _EXPECTED.get(getattr(pending, "kind", ""), Expected.ANSWER)


def default_transcript_path() -> Path:
    """A new transcript file in the user's data folder (`transcripts/`), by time."""
    import time

    from diagbt_tui import paths

    name = f"diagbt-transcript-{time.strftime('%Y%m%d-%H%M%S')}.yaml"
    return paths.transcripts_dir() / name


def default_export_path() -> Path:
    """The BT.CPP export in the user's data folder (`exports/`)."""
    from diagbt_tui import paths

    return paths.exports_dir() / "diagbt-skills.xml"


def check_folder(path: Path, default: Path) -> None:
    """Refuse to write `path` into a folder that does not exist (a typo must not
    create folders); the default folder (`default`'s) is made when missing."""
    from diagbt_tui.errors import DiagbtError

    folder = path.expanduser().parent
    if folder == default.parent:
        folder.mkdir(parents=True, exist_ok=True)
    elif not folder.is_dir():
        raise DiagbtError(f"there is no folder {folder}")


def save_transcript(session: Any, path: Path) -> None:
    """The session's transcript, plus the sim time the user let pass since the last turn
    (the app steps the world itself, so that wait is the one thing only it saw)."""
    import dataclasses

    from diagbt_tui.dialogue.transcript import UserTurn, WaitTurn
    from diagbt_tui.dialogue.transcript import save_transcript as save

    document = session.transcript_document()
    turns = list(document.turns)
    last_at = next((t.at for t in reversed(turns) if isinstance(t, UserTurn)), None)
    if last_at is not None and session.sim_time - last_at > 1e-6:
        turns.append(WaitTurn(round(session.sim_time - last_at, 3)))
    save(dataclasses.replace(document, turns=tuple(turns)), path)


def learned_count(session: Any) -> int:
    """How many skills the user has taught (0 while the session is loading)."""
    store = getattr(session, "store", None)
    return 0 if store is None else len(list(store.learned()))


def export_skills(session: Any, path: Path) -> int:
    """Write every learned skill as one BT.CPP XML file; return how many."""
    from diagbt_tui.atomic import atomic_write_text
    from diagbt_tui.commands.skill_actions import export_btcpp
    from diagbt_tui.errors import DiagbtError

    learned = list(session.store.learned())
    if not learned:
        raise DiagbtError("no learned skills yet: teach the robot one first")
    atomic_write_text(path, export_btcpp(session.store, learned, session.world_name))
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
            return f"no skill called '{name}' (see /skills)"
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
    return session is not None and bool(session.idle)

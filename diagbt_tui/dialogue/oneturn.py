"""`diagbt say` as a one-turn session: the same checks and repairs as a conversation.

A closed door on the way gets opened, an object in a closed container gets its container
opened, a give fetches the thing first; only a question stops the tree from running.
The result is the `diagbt say --json` contract (kind tree | question | unknown | error).
"""

from __future__ import annotations

from typing import Any

from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.dialogue.session import Session


def one_turn(session: Session, text: str, run: bool = False,
             max_sim_seconds: float = 600.0) -> dict[str, Any]:
    """What the robot makes of `text` (and, with `run`, how running it ended)."""
    replies = session.say(text)
    said = " ".join(r.text for r in replies)
    pending = session.pending
    doc: dict[str, Any]
    if pending is not None and pending.kind in ("teach", "offer_teach"):
        doc = {"kind": "unknown", "text": said, "clause": pending.about or pending.request}
    elif pending is not None:
        last = replies[-1]
        doc = {"kind": "question", "text": said, "options": list(last.option_ids),
               "about": pending.about}
    elif replies and replies[-1].kind == "tree" and session.tree is not None:
        doc = {"kind": "tree", "text": said, "tree": to_dict(session.tree),
               "explain": [w.to_json() for w in session.explain]}
    else:
        kind = "error" if not replies or replies[-1].kind == "error" else replies[-1].kind
        doc = {"kind": kind, "text": said}
    if run and doc["kind"] == "tree":
        doc.update(run_to_end(session, max_sim_seconds))
    return doc


def run_to_end(session: Session, max_sim_seconds: float) -> dict[str, Any]:
    """Run the session's task until it ends (or the limit): status, failure, world facts."""
    started = session.sim_time
    session.run_until_idle(max_sim_seconds)
    snapshot = session.snapshot()
    failed = snapshot.failed_leaf() if snapshot is not None else None
    return {
        "status": session.status,
        "sim_seconds": round(session.sim_time - started, 1),
        "failed": {"node": failed.id, "feedback": failed.feedback} if failed else None,
        "world": session.facts(),
    }

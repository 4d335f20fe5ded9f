"""Fixtures of the dialogue tests: the real encoder, and a session on the apartment."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.session import Session
from diagbt_tui.language.encoder import shared_encoder


@pytest.fixture(scope="module")
def encoder():  # type: ignore[no-untyped-def]
    return shared_encoder()


@pytest.fixture
def session(tmp_path: Path, encoder) -> Session:  # type: ignore[no-untyped-def]
    return open_session("apartment", 0, tmp_path / "skills", encoder)

""""let me teach you how to chore1" taught `let_teach_how_to`, which then caught every
later "let me teach you how to ...": the one word after the intro is the task."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.language.encoder import shared_encoder


@pytest.mark.budget(240)
def test_a_lesson_of_one_word_is_that_task_not_the_intro(tmp_path: Path) -> None:
    session = open_session("apartment", 0, tmp_path / "memory", shared_encoder())
    first = session.say("let me teach you how to chore1")
    assert "chore1" in first[-1].text and first[-1].kind == "question"
    session.say("say hello")
    session.say("done")
    session.say("yes")
    learned = [s.name for s in session.store.learned()]
    assert learned and not any(name.startswith("let") for name in learned), learned

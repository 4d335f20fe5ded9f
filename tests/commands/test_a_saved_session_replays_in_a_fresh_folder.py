"""A session the app saves (ctrl+s, `/save`) replays on another machine: the file alone,
copied into an empty folder with an empty skill memory, plays as it was recorded, the
skill the session started with included; a copy whose skill was edited or removed, or
one played in another world, is refused in one line, never "all expectations hold"."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.dialogue.transcript import MAX_IDLE_SECONDS
from diagbt_tui.tui import session_port as port
from tests.hostile.conftest import diagbt, one_line

# a session built as the app builds it, and a second process per case
pytestmark = pytest.mark.slow

FIND_LESSON = ("find my phone", "go to each room and look for it", "then pick it up", "done",
               "yes")
COFFEE_LESSON = ("make me a coffee", "go to the kitchen", "switch the microwave on",
                 "switch the microwave off", "bring me the cup", "done", "yes")


def _session(skills: Path) -> Any:
    """A session on a new apartment, built by the app's own builder."""
    return port.build_session(port.load_world("apartment", 0), skills, 0, "apartment")


def _talk(session: Any, *said: str) -> None:
    """Each message, then the world runs until the robot is done or asks (the app's
    clock would run it; the recorded `at:` of the next message keeps the time)."""
    for text in said:
        session.say(text)
        session.run_until_idle(MAX_IDLE_SECONDS)


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The transcript of a session that starts with a learned `find`, uses it, teaches
    `make_coffee` and uses that, saved as the app's ctrl+s saves it."""
    user = tmp_path_factory.mktemp("user")
    skills = user / "skills"
    _talk(_session(skills), *FIND_LESSON)  # the day before
    session = _session(skills)
    _talk(session, "find the keys", *COFFEE_LESSON, "make coffee")
    path = user / "diagbt-transcript.yaml"
    port.save_transcript(session, path)
    return path


def _elsewhere(tmp_path: Path, saved: Path, edit: Any = None) -> Path:
    """Only the saved file, copied into an empty folder (edited by `edit(data)`)."""
    folder = tmp_path / "elsewhere"
    folder.mkdir()
    copy = folder / saved.name
    data = yaml.safe_load(saved.read_text(encoding="utf-8"))
    if edit is not None:
        edit(data)
    copy.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True),
                    encoding="utf-8")
    return copy


def _replay(copy: Path, *options: str) -> subprocess.CompletedProcess[str]:
    """`diagbt replay COPY --check` in a new process whose home, data and skill folders
    are new and empty (the encoder's model cache is the one thing kept: it is no data
    of the session)."""
    home = copy.parent.parent / "home"
    env = {"HOME": str(home), "DIAGBT_DATA": str(home / "data"),
           "DIAGBT_SKILLS": str(home / "skills"), "DIAGBT_CACHE": str(paths.user_cache_dir()),
           "HF_HOME": os.environ.get("HF_HOME", str(Path.home() / ".cache" / "huggingface"))}
    return diagbt("replay", copy.name, "--check", *options, cwd=copy.parent, env=env,
                  timeout=300)


def test_the_saved_session_carries_its_skill_and_world(saved: Path) -> None:
    data = yaml.safe_load(saved.read_text(encoding="utf-8"))
    assert data["learned_at_start"] == ["find"]
    assert data["skills_at_start"]["find"]["params"] == [{"name": "object", "type": "object"}]
    assert set(data["skills_sha256"]) == {"find"}
    assert len(data["world_sha256"]) == 64 and data["world"] == "apartment"
    said = [t for t in data["turns"] if "user" in t]
    assert said[0]["user"] == "find the keys" and "find the keys" in said[0]["robot"]


def test_the_file_alone_replays_as_recorded_in_a_fresh_folder(
        tmp_path: Path, saved: Path) -> None:
    copy = _elsewhere(tmp_path, saved)
    result = _replay(copy)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr
    assert "all expectations hold" in result.stdout
    assert "robot said" not in result.stdout  # every recorded line said again
    assert "I don't know how to find" not in result.stdout
    home = copy.parent.parent / "home"
    assert not (home / "skills").exists() and not (home / "data").exists()
    assert sorted(p.name for p in copy.parent.iterdir()) == [copy.name]  # nothing written


def _edit_find(data: dict[str, Any]) -> None:
    find = data["skills_at_start"]["find"]
    find["tree"] = {"type": "action", "name": "say", "args": {"text": "found it"}}


def _drop_find(data: dict[str, Any]) -> None:
    del data["skills_at_start"]["find"]


@pytest.mark.parametrize(("edit", "why"), [
    (_edit_find, "skill 'find' is not the one the transcript started with"),
    (_drop_find, "the transcript starts with skill 'find', which is not in the memory"),
], ids=["edited", "removed"])
def test_a_copy_whose_skill_was_edited_or_removed_is_refused_naming_it(
        tmp_path: Path, saved: Path, edit: Any, why: str) -> None:
    copy = _elsewhere(tmp_path, saved, edit)
    result = _replay(copy)
    assert why in one_line(result)
    assert "all expectations hold" not in result.stdout


def test_a_copy_stripped_of_its_start_fails_the_check_on_the_recorded_lines(
        tmp_path: Path, saved: Path) -> None:
    def strip(data: dict[str, Any]) -> None:
        for key in ("learned_at_start", "skills_at_start", "skills_sha256"):
            del data[key]

    result = _replay(_elsewhere(tmp_path, saved, strip))
    assert result.returncode == 1, result.stdout[-3000:] + result.stderr
    assert "robot said \"I don't know how to find the keys yet." in result.stdout
    assert "all expectations hold" not in result.stdout


def test_the_saved_session_in_another_world_is_refused_in_one_line(
        tmp_path: Path, saved: Path) -> None:
    copy = _elsewhere(tmp_path, saved)
    line = one_line(_replay(copy, "--world", "office"))
    assert line == (f"diagbt: {copy.name}: the transcript was recorded in world 'apartment'; "
                    "'office' is another world file (play it without --world)")

"""Where shipped data lives (worlds, skills) and where learned data goes."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
REPO_DIR = PACKAGE_DIR.parent


def worlds_dir() -> Path:
    """The shipped world files (`worlds/` beside the package, or DIAGBT_WORLDS)."""
    return Path(os.environ.get("DIAGBT_WORLDS", REPO_DIR / "worlds"))


def shipped_skills_dir() -> Path:
    """The shipped skill memory (`skills/` beside the package): never written."""
    return Path(os.environ.get("DIAGBT_SHIPPED_SKILLS", REPO_DIR / "skills"))


def user_skills_dir() -> Path:
    """Where learned skills go: DIAGBT_SKILLS, else the platform's user data folder."""
    env = os.environ.get("DIAGBT_SKILLS")
    if env:
        return Path(env)
    from platformdirs import user_data_dir

    return Path(user_data_dir("diagbt", appauthor=False)) / "skills"


def world_file(name_or_path: str) -> Path:
    """A world by name ("apartment") or by path."""
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists():
        return candidate
    return worlds_dir() / f"{name_or_path}.yaml"


def user_cache_dir() -> Path:
    """Files rebuilt when missing (the ONNX encoder): DIAGBT_CACHE, else the platform's
    user cache folder (`~/.cache/diagbt` on Linux)."""
    env = os.environ.get("DIAGBT_CACHE")
    if env:
        return Path(env)
    from platformdirs import user_cache_dir as platform_cache_dir

    return Path(platform_cache_dir("diagbt", appauthor=False))


def user_data_dir() -> Path:
    """The user's diagbt data folder: DIAGBT_DATA, else the platform's
    (`~/.local/share/diagbt` on Linux; XDG_DATA_HOME moves it)."""
    env = os.environ.get("DIAGBT_DATA")
    if env:
        return Path(env)
    from platformdirs import user_data_dir as platform_data_dir

    return Path(platform_data_dir("diagbt", appauthor=False))


def input_history_file() -> Path:
    """What the user typed in the app, one message a line, kept across runs."""
    return user_data_dir() / "history.txt"


def transcripts_dir() -> Path:
    """Where /save and ctrl+s put a transcript when no path is given."""
    return user_data_dir() / "transcripts"


def exports_dir() -> Path:
    """Where /export and ctrl+e put the BT.CPP XML when no path is given."""
    return user_data_dir() / "exports"

"""Crash-safe file writes and a folder lock, shared by every package that saves files.

A file is either its old content or its new content, never half of each: the new
text goes to a temporary file in the same folder, is flushed and fsynced, then
renamed over the target (`os.replace` is atomic on POSIX), and the folder itself is
fsynced so the rename survives a power cut. A lock file serialises
read-modify-write between processes that share one folder (the skill memory).
Core and edge packages alike import this one module; it depends on nothing of ours.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import stat
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path

LOCK_NAME = ".lock"
#: A staged file is `.<target name>.<random>.tmp` beside its target.
TMP_SUFFIX = ".tmp"


class NotRegularFileError(OSError):
    """The target exists and is not a regular file (a device, a pipe, a folder): writing
    "over" it would replace the node itself (`--out /dev/full`, as root)."""


def refuse_non_regular(path: Path) -> None:
    """NotRegularFileError unless `path` is missing or (a link to) a regular file."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        if os.path.islink(path):  # a dangling link: the rename would replace the link
            raise NotRegularFileError(errno.EINVAL, "is a link to nothing", str(path)) from None
        return
    except OSError:
        return  # unreadable: the write itself will say why
    if not stat.S_ISREG(mode):
        raise NotRegularFileError(errno.EINVAL, "is not a regular file (a device, pipe or "
                                  "folder)", str(path))


def atomic_write_text(path: Path, text: str) -> None:
    """Replace `path` with `text` atomically; on any error the old file is untouched."""
    atomic_write_texts([(Path(path), text)])


def atomic_write_texts(files: Sequence[tuple[Path, str]]) -> None:
    """Replace each path with its text, all or none where it matters: every text is
    written and fsynced to a temporary file first (a full disk stops it there, nothing
    replaced), and only then is each renamed over its target."""
    staged: list[tuple[Path, Path]] = []
    try:
        for path, text in files:
            staged.append((_staged(Path(path), text), Path(path)))
        for tmp, path in staged:
            os.replace(tmp, path)
    except BaseException:
        for tmp, _ in staged:
            with contextlib.suppress(OSError):
                tmp.unlink()
        raise
    for folder in dict.fromkeys(path.parent for _, path in staged):
        fsync_dir(folder)


def _staged(path: Path, text: str) -> Path:
    """A fsynced temporary file beside `path` holding `text`, with the mode `path` keeps."""
    refuse_non_regular(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TMP_SUFFIX)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, _mode_for(path))
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    return tmp


def _mode_for(path: Path) -> int:
    """Keep an existing file's mode; a new one gets 0644 (mkstemp's 0600 is too private)."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        return 0o644


def fsync_dir(folder: Path) -> None:
    """Make a rename or unlink in `folder` durable (a no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def remove_file(path: Path) -> None:
    """Delete `path` and make the deletion durable."""
    path.unlink()
    fsync_dir(path.parent)


@contextlib.contextmanager
def folder_lock(folder: Path) -> Iterator[None]:
    """Hold an exclusive lock on `folder` (a `.lock` file in it) for a read-modify-write."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / LOCK_NAME, "a+b") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


def sweep_stale(folder: Path, suffixes: Sequence[str] = (".yaml", ".yml")) -> list[Path]:
    """Delete the staged files a killed writer left in `folder` (`.x.yaml.ab12.tmp`),
    under the folder's lock so no write in progress loses its file; the ones removed.

    >>> sweep_stale(Path("~/.local/share/diagbt/skills"))
    [PosixPath('.../.tidy.yaml.k2j1.tmp')]
    """
    folder = Path(folder)
    stale = [p for p in _staged_files(folder, suffixes)]
    if not stale:
        return []
    removed = []
    try:
        with folder_lock(folder):
            for path in _staged_files(folder, suffixes):
                with contextlib.suppress(OSError):
                    path.unlink()
                    removed.append(path)
    except OSError:  # a read-only folder: leave them
        return removed
    if removed:
        fsync_dir(folder)
    return removed


def _staged_files(folder: Path, suffixes: Sequence[str]) -> list[Path]:
    try:
        names = os.listdir(folder)
    except OSError:
        return []
    return [folder / name for name in sorted(names)
            if name.startswith(".") and name.endswith(TMP_SUFFIX)
            and any(f"{suffix}." in name for suffix in suffixes)
            and os.path.isfile(folder / name) and not os.path.islink(folder / name)]

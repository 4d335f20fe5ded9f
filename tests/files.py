"""A test's input file, written in its temporary folder.

    path = write_file(tmp_path, "tree.yaml", "tree: go_to(target=kitchen)\n")
"""

from __future__ import annotations

from pathlib import Path


def write_file(folder: Path, name: str, content: str | bytes) -> Path:
    """`folder / name` holding `content`: text as UTF-8, bytes as they are."""
    path = folder / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path

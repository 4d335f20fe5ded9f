"""A phrase book is parsed once per file version: every session opened over an unchanged
dialogue.yaml shares it, and an edited file is read again."""

from __future__ import annotations

import os
from pathlib import Path

from diagbt_tui import paths
from diagbt_tui.dialogue.phrases import load_phrases


def _copy_of_the_shipped_book(tmp_path: Path) -> Path:
    book = tmp_path / "dialogue.yaml"
    book.write_text((paths.shipped_skills_dir() / "dialogue.yaml").read_text(encoding="utf-8"),
                    encoding="utf-8")
    return book


def test_an_unchanged_phrase_book_is_read_once(tmp_path: Path) -> None:
    book = _copy_of_the_shipped_book(tmp_path)
    assert load_phrases(book) is load_phrases(book)


def test_an_edited_phrase_book_is_read_again(tmp_path: Path) -> None:
    book = _copy_of_the_shipped_book(tmp_path)
    before = load_phrases(book)
    text = book.read_text(encoding="utf-8")
    book.write_text(text.replace("phrases:\n", "phrases:\n  zz_new_phrase: \"Hello there.\"\n", 1),
                    encoding="utf-8")
    stat = book.stat()
    os.utime(book, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000))
    after = load_phrases(book)
    assert "zz_new_phrase" not in before.templates
    assert after.templates["zz_new_phrase"] == "Hello there."

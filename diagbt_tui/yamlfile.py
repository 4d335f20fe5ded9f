"""A YAML syntax error as one line a person can act on: path, line, what is wrong.

Every file diagbt reads by hand (trees, skills, worlds, grammars, transcripts) reports
its syntax errors through `yaml_error`, so they all read the same.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from diagbt_tui.errors import FileFormatError


def yaml_error(path: str | Path, err: yaml.YAMLError) -> FileFormatError:
    """The FileFormatError for `err`, with the line of the problem (and where it opened)."""
    if isinstance(err, yaml.reader.ReaderError):  # a control character: say which, where
        what = f"{err.reason} (character #x{err.character:04x} at position {err.position})" \
            if isinstance(err.character, int) else err.reason
        return FileFormatError(path, f"not valid YAML: {what}")
    if not isinstance(err, yaml.MarkedYAMLError):
        return FileFormatError(path, f"not valid YAML: {' '.join(str(err).split())}")
    mark = err.problem_mark or err.context_mark
    what = ": ".join(str(p) for p in (err.context, err.problem) if p) or "syntax error"
    line = mark.line + 1 if mark else None
    if err.context_mark is not None and line is not None and err.context_mark.line + 1 != line:
        what += f" (opened on line {err.context_mark.line + 1})"
    return FileFormatError(path, f"not valid YAML: {what}", line)


def duplicate_key(root: yaml.Node | None) -> yaml.ScalarNode | None:
    """The first key given twice in one mapping (YAML silently keeps the last), or None.

    Each node is visited once, so an anchor used inside itself (`&a [*a]`) ends too.
    """
    stack = [root] if root is not None else []
    seen: set[int] = set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            keys: set[str] = set()
            for key, value in node.value:
                if isinstance(key, yaml.ScalarNode):
                    if key.value in keys:
                        return key
                    keys.add(key.value)
                stack += [key, value]
        elif isinstance(node, yaml.SequenceNode):
            stack += node.value
    return None


def refuse_duplicate_keys(root: yaml.Node | None, path: str | Path) -> None:
    """A key given twice (YAML silently keeps the last) is a mistake worth its line."""
    key = duplicate_key(root)
    if key is not None:
        raise FileFormatError(path, f"{key.value!r} is given twice", key.start_mark.line + 1)

"""Reading any file diagbt is given: the one path, and the limits it enforces.

Trees, skills, worlds, transcripts, BT.CPP XML and DiaGBT folders are all read here, so
a file from someone else can neither hang nor crash diagbt. Every refusal is one
FileFormatError with the path and, where there is one, the line:

- only regular files are read: a pipe, a socket or a device (or a link to one, such as
  `/dev/zero`) is refused before a byte is read, so nothing waits for a writer;
- at most `Limits.max_bytes` bytes (8 MB; `diagbt --max-file-mb N` or
  DIAGBT_MAX_FILE_MB raises it), checked before the file is read;
- UTF-8 text only (a BOM is dropped); NUL bytes mean a binary file;
- YAML: no aliases (`*name`), so no alias bomb can expand; at most `Limits.max_depth`
  (100) nested mappings and lists, counted while composing, so the pure-Python
  parts never recurse deeply; no key given twice in one mapping; no `.nan`, `.inf` or
  float that overflows; no whole number of more than `Limits.max_digits` (20) digits;
- at most `Limits.max_values` (200,000) values (scalars, lists, mappings, or XML
  elements) in one file: a tree of 20,000 nodes reads in about a second, one of
  100,000 nodes is refused at once rather than read for a minute;
- JSON: the same depth, duplicate-key, size and number rules;
- XML: no entity declarations (no "billion laughs"), the same depth and size.

    >>> load_yaml("tree.yaml").data
    {'type': 'action', 'name': 'go_to', 'args': {'target': 'kitchen'}}

Unknown keys are each format's own business, but are refused through `unknown_key`
so they read alike. `yaml_error` turns a YAML syntax error into the same one line.
"""

from __future__ import annotations

import gc
import json
import math
import os
import stat
from collections.abc import Collection, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from xml.parsers import expat

import yaml

from diagbt_tui.errors import FileFormatError

#: The environment variable that raises the size cap, in megabytes (`--max-file-mb`).
MAX_MB_ENV = "DIAGBT_MAX_FILE_MB"
DEFAULT_MAX_MB = 8.0
_FLOAT_TAG = "tag:yaml.org,2002:float"
_INT_TAG = "tag:yaml.org,2002:int"
#: libyaml's parser when PyYAML has it (several times faster; it keeps line marks too)
FastLoader: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclass(frozen=True)
class Limits:
    """What a file may hold; `current()` gives the ones in force."""

    max_bytes: int = int(DEFAULT_MAX_MB * 1024 * 1024)
    max_depth: int = 100
    max_digits: int = 20
    max_values: int = 200_000

    @staticmethod
    def current() -> Limits:
        """The defaults, with the size cap DIAGBT_MAX_FILE_MB sets (if it is a number > 0)."""
        raw = os.environ.get(MAX_MB_ENV, "")
        try:
            mb = float(raw) if raw else DEFAULT_MAX_MB
        except ValueError:
            mb = DEFAULT_MAX_MB
        if not (math.isfinite(mb) and mb > 0):
            mb = DEFAULT_MAX_MB
        return Limits(max_bytes=int(mb * 1024 * 1024))


@dataclass(frozen=True)
class YamlDocument:
    """One YAML document: the data, the node graph (with line marks), and the text."""

    data: Any
    root: yaml.Node | None
    text: str


# --- bytes and text ------------------------------------------------------------


def read_bytes(path: str | Path, limits: Limits | None = None) -> bytes:
    """A regular file's bytes, at most `limits.max_bytes`; FileFormatError otherwise."""
    limits = limits or Limits.current()
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)  # a pipe opens without a writer
    except FileNotFoundError:
        raise FileFormatError(path, "no such file") from None
    except IsADirectoryError:
        raise FileFormatError(path, "is a directory, not a file") from None
    except PermissionError:
        raise FileFormatError(path, "permission denied") from None
    except OSError as err:
        raise FileFormatError(path, f"cannot read: {err.strerror or err}") from None
    info = os.fstat(fd)
    if not stat.S_ISREG(info.st_mode) or info.st_size > limits.max_bytes:
        os.close(fd)
        if stat.S_ISDIR(info.st_mode):
            raise FileFormatError(path, "is a directory, not a file")
        if not stat.S_ISREG(info.st_mode):
            raise FileFormatError(path, "is not a regular file (a pipe, socket or device)")
        raise _too_big(path, limits)
    with os.fdopen(fd, "rb") as handle:
        try:
            data = handle.read(limits.max_bytes + 1)
        except OSError as err:
            raise FileFormatError(path, f"cannot read: {err.strerror or err}") from None
    if len(data) > limits.max_bytes:  # it grew while we looked
        raise _too_big(path, limits)
    return data


def _too_big(path: str | Path, limits: Limits) -> FileFormatError:
    mb = limits.max_bytes / (1024 * 1024)
    return FileFormatError(path, f"is larger than {mb:g} MB, the most diagbt reads "
                           f"(raise it with --max-file-mb or {MAX_MB_ENV})")


def read_text(path: str | Path, limits: Limits | None = None) -> str:
    """A regular file's text (UTF-8, a BOM dropped); one clear FileFormatError if not."""
    return decode(read_bytes(path, limits), path)


def decode(data: bytes, path: str | Path) -> str:
    """`data` as UTF-8 text; FileFormatError with the line of the first bad byte."""
    if b"\0" in data:
        raise FileFormatError(path, "is a binary file, not text", data[: data.index(b"\0")]
                              .count(b"\n") + 1)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise FileFormatError(path, f"is not UTF-8 text (byte {err.start})", line) from None


def regular_files(folder: Path, pattern: str = "*") -> list[Path]:
    """The regular files directly in `folder` matching `pattern`, sorted; links to
    something else than a regular file, pipes and devices are left out (and unread)."""
    found = []
    for path in sorted(folder.glob(pattern)):
        try:
            if stat.S_ISREG(path.stat().st_mode):
                found.append(path)
        except OSError:
            continue
    return found


# --- YAML ----------------------------------------------------------------------


def load_yaml(path: str | Path, loader: type | None = None,
              limits: Limits | None = None) -> YamlDocument:
    """The YAML document in the file at `path`, read and checked as the module says."""
    limits = limits or Limits.current()
    text = read_text(path, limits)
    data, root = parse_yaml(text, path, loader, limits)
    return YamlDocument(data, root, text)


def parse_yaml(text: str, path: str | Path = "<string>", loader: type | None = None,
               limits: Limits | None = None) -> tuple[Any, yaml.Node | None]:
    """The data and the node graph of the one YAML document in `text`.

    `loader` is a SafeLoader class (its resolvers and constructors are used), by
    default libyaml's. Aliases, depth, duplicate keys and numbers as the module says.
    """
    limits = limits or Limits.current()
    instance = (loader or FastLoader)(text)
    collecting = gc.isenabled()
    gc.disable()  # nothing here is garbage yet: a 20,000-node tree loads twice as fast
    try:
        root = _Composer(instance, path, limits).document()
        data = instance.construct_document(root) if root is not None else None
    except yaml.YAMLError as err:
        raise yaml_error(path, err) from None
    except RecursionError:  # not reachable within max_depth; kept as a last line
        raise FileFormatError(path, "nested too deeply") from None
    finally:
        instance.dispose()
        if collecting:
            gc.enable()
    return data, root


def compose_yaml(text: str, path: str | Path = "<string>") -> yaml.Node | None:
    """The node graph of `text` (for finding lines), or None if it is not valid YAML."""
    instance = FastLoader(text)
    try:
        return _Composer(instance, path, Limits.current()).document()
    except (yaml.YAMLError, FileFormatError):
        return None
    finally:
        instance.dispose()


@dataclass
class _Frame:
    node: yaml.CollectionNode
    key: yaml.Node | None = None
    keys: set[str] = field(default_factory=set)


class _Composer:
    """PyYAML's composer, iterative, with this module's refusals as it goes."""

    def __init__(self, loader: Any, path: str | Path, limits: Limits) -> None:
        self.loader = loader
        self.path = path
        self.limits = limits
        self._tags: dict[tuple[str, Any], str] = {}

    def document(self) -> yaml.Node | None:
        get = self.loader.get_event
        get()  # StreamStart
        if self.loader.check_event(yaml.StreamEndEvent):
            return None
        get()  # DocumentStart
        root = self._node()
        get()  # DocumentEnd
        if not self.loader.check_event(yaml.StreamEndEvent):
            event = get()
            raise FileFormatError(self.path, "expected one YAML document, found another",
                                  event.start_mark.line + 1)
        return root

    def _node(self) -> yaml.Node:
        stack: list[_Frame] = []
        root: yaml.Node | None = None
        budget = 2 * self.limits.max_values  # a collection has a start and an end event
        while True:
            event = self.loader.get_event()
            budget -= 1
            if budget < 0:
                raise _too_many(self.path, self.limits, event.start_mark.line + 1)
            if isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
                frame = stack.pop()
                frame.node.end_mark = event.end_mark
                if not stack:
                    return frame.node
                continue
            node = self._make(event, len(stack))
            if stack:
                self._attach(stack[-1], node)
            else:
                root = node
            if isinstance(node, yaml.CollectionNode):
                stack.append(_Frame(node))
            elif not stack:
                assert root is not None
                return root

    def _make(self, event: Any, depth: int) -> yaml.Node:
        line = event.start_mark.line + 1 if event.start_mark is not None else None
        if isinstance(event, yaml.AliasEvent):
            raise FileFormatError(self.path, f"YAML aliases are not allowed (*{event.anchor})",
                                  line)
        if isinstance(event, yaml.ScalarEvent):
            tag = event.tag
            if tag is None or tag == "!":  # resolved once per spelling: most of them repeat
                key = (event.value, event.implicit)
                tag = self._tags.get(key)
                if tag is None:
                    tag = self._tags[key] = self.loader.resolve(yaml.ScalarNode, event.value,
                                                                event.implicit)
            marks: tuple[Any, Any] = (event.start_mark, event.end_mark)  # libyaml's Marks
            node = yaml.ScalarNode(tag, event.value, *marks, style=event.style)
            self._check_number(node, line)
            return node
        if depth >= self.limits.max_depth:
            raise FileFormatError(self.path, f"nested too deeply (more than "
                                  f"{self.limits.max_depth} levels)", line)
        kind = yaml.SequenceNode if isinstance(event, yaml.SequenceStartEvent) \
            else yaml.MappingNode
        tag = event.tag
        if tag is None or tag == "!":
            tag = self.loader.resolve(kind, None, event.implicit)
        return kind(tag, [], event.start_mark, None, flow_style=event.flow_style)

    def _attach(self, frame: _Frame, node: yaml.Node) -> None:
        if isinstance(frame.node, yaml.SequenceNode):
            frame.node.value.append(node)
        elif frame.key is None:
            if isinstance(node, yaml.ScalarNode):
                if node.value in frame.keys:
                    raise FileFormatError(self.path, f"{node.value!r} is given twice",
                                          node.start_mark.line + 1)
                frame.keys.add(node.value)
            frame.key = node
        else:
            frame.node.value.append((frame.key, node))
            frame.key = None

    def _check_number(self, node: yaml.ScalarNode, line: int | None) -> None:
        if node.tag == _INT_TAG and len(node.value) > self.limits.max_digits:
            raise FileFormatError(self.path, f"{node.value[:12]}... is too large a number "
                                  f"(more than {self.limits.max_digits} digits)", line)
        if node.tag == _FLOAT_TAG:
            value = self.loader.construct_yaml_float(node)
            if not math.isfinite(value):
                raise FileFormatError(self.path, f"{node.value!r} is not a finite number", line)


def _too_many(path: str | Path, limits: Limits, line: int | None = None) -> FileFormatError:
    return FileFormatError(path, f"holds more than {limits.max_values:,} values, the most "
                           "diagbt reads from one file", line)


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


def unknown_key(path: str | Path, node: yaml.Node | None, known: Collection[str],
                what: str) -> FileFormatError | None:
    """The error for the first key of mapping `node` not in `known`, or None.

    >>> unknown_key("w.yaml", root, {"rooms", "walls"}, "a world file")
    FileFormatError('w.yaml:3: a world file has no field 'colour' (known: rooms, walls)')
    """
    if not isinstance(node, yaml.MappingNode):
        return None
    for key, _ in node.value:
        if isinstance(key, yaml.ScalarNode) and key.value not in known:
            return FileFormatError(path, f"{what} has no field {key.value!r} "
                                   f"(known: {', '.join(sorted(known))})",
                                   key.start_mark.line + 1)
    return None


# --- JSON ----------------------------------------------------------------------


class _Refused(ValueError):
    pass


def parse_json(text: str, path: str | Path = "<string>",
               limits: Limits | None = None) -> Any:
    """The JSON value in `text` (None if blank), with the YAML rules on depth, keys and
    numbers (NaN, Infinity, 1e400 and 21-digit numbers refused)."""
    limits = limits or Limits.current()
    if not text.strip():
        return None

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        seen: dict[str, Any] = {}
        for key, value in items:
            if key in seen:
                raise _Refused(f"{key!r} is given twice", key)
            seen[key] = value
        return seen

    def number(spelling: str) -> float:
        value = float(spelling)
        if not math.isfinite(value):
            raise _Refused(f"{spelling} is not a finite number", spelling)
        return value

    def whole(spelling: str) -> int:
        if len(spelling.lstrip("-")) > limits.max_digits:
            raise _Refused(f"{spelling[:12]}... is too large a number (more than "
                           f"{limits.max_digits} digits)", spelling)
        return int(spelling)

    def constant(spelling: str) -> Any:
        raise _Refused(f"{spelling} is not a finite number", spelling)

    try:
        data = json.loads(text, object_pairs_hook=pairs, parse_float=number, parse_int=whole,
                          parse_constant=constant)
    except _Refused as err:
        raise FileFormatError(path, str(err.args[0]), _line_of_token(text, err.args[1])) \
            from None
    except json.JSONDecodeError as err:
        raise FileFormatError(path, f"JSON syntax error: {err.msg}", err.lineno) from None
    except RecursionError:
        raise FileFormatError(path, f"nested too deeply (more than {limits.max_depth} "
                              "levels)") from None
    depth, values = _shape(data)
    if depth > limits.max_depth:
        raise FileFormatError(path, f"nested too deeply (more than {limits.max_depth} levels)")
    if values > limits.max_values:
        raise _too_many(path, limits)
    return data


def _line_of_token(text: str, token: str) -> int | None:
    """The line where `token` first appears (a JSON key in quotes, or a number)."""
    for needle in (json.dumps(token), token):
        at = text.find(needle)
        if at >= 0:
            if needle != token:  # a key: the second time it is given
                again = text.find(needle, at + 1)
                at = again if again >= 0 else at
            return text.count("\n", 0, at) + 1
    return None


def _shape(data: Any) -> tuple[int, int]:
    """(how deep, how many values) `data` is."""
    deepest, count, stack = 0, 0, [(data, 0)]
    while stack:
        value, depth = stack.pop()
        count += 1
        if isinstance(value, (dict, list)):
            deepest = max(deepest, depth + 1)
            stack += [(v, depth + 1) for v in (value.values() if isinstance(value, dict)
                                               else value)]
    return deepest, count


# --- XML -----------------------------------------------------------------------


@dataclass
class XmlElement:
    """One XML element: tag, attributes, the line it starts on, children, and its text."""

    tag: str
    attrs: dict[str, str]
    line: int
    children: list[XmlElement] = field(default_factory=list)
    text: str = ""

    def iter(self, tag: str) -> Iterator[XmlElement]:
        """This element and every one below it named `tag`, in document order."""
        stack = [self]
        while stack:
            element = stack.pop()
            if element.tag == tag:
                yield element
            stack += reversed(element.children)


def parse_xml(text: str | bytes, path: str | Path = "<string>",
              limits: Limits | None = None) -> XmlElement:
    """The root element of `text`: no entity declarations, at most max_depth deep."""
    limits = limits or Limits.current()
    parser = expat.ParserCreate()
    stack: list[XmlElement] = []
    roots: list[XmlElement] = []

    count = [0]

    def start(tag: str, attrs: dict[str, str]) -> None:
        count[0] += 1
        if count[0] > limits.max_values:
            raise _too_many(path, limits, parser.CurrentLineNumber)
        if len(stack) >= limits.max_depth:
            raise FileFormatError(path, f"nested too deeply (more than {limits.max_depth} "
                                  "levels)", parser.CurrentLineNumber)
        element = XmlElement(tag, attrs, parser.CurrentLineNumber)
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def data(chars: str) -> None:
        if stack:
            stack[-1].text += chars

    def refuse_entities(*_: object) -> None:
        raise FileFormatError(path, "entity declarations are not allowed",
                              parser.CurrentLineNumber)

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda _tag: stack.pop()
    parser.CharacterDataHandler = data
    parser.EntityDeclHandler = refuse_entities
    try:
        parser.Parse(text, True)
    except expat.ExpatError as err:
        raise FileFormatError(path, f"XML syntax error: {expat.ErrorString(err.code)}",
                              err.lineno) from None
    if not roots:
        raise FileFormatError(path, "the file holds no XML element")
    return roots[0]


def load_xml(path: str | Path, limits: Limits | None = None) -> XmlElement:
    """The root element of the XML file at `path` (its own encoding declaration kept)."""
    limits = limits or Limits.current()
    return parse_xml(read_bytes(path, limits), path, limits)


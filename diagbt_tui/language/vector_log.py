"""Embeddings kept on disk between runs, so a start does not embed the skill texts again.

One append-only file per model (its name carries the model's fingerprint): each record
is a 4-byte little-endian text length, the UTF-8 text, then the float32 vector. New
vectors are appended in one `write` per batch; a record cut short by a crash is ignored
on reading, and a file that grew past `MAX_RECORDS` is rewritten (atomically) with the
newest records only. Reading a corrupt file gives what precedes the damage; nothing
here raises for a bad cache, it only costs a forward pass.

    log = VectorLog(cache_dir / "minilm-1a2b.vectors", dim=384)
    known = log.read()                 # {"go to": array([...], dtype=float32), ...}
    log.append({"go to": vector})
"""

from __future__ import annotations

import logging
import os
import struct
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from diagbt_tui.atomic import fsync_dir

log = logging.getLogger(__name__)

#: past this many records the file is rewritten with the newest KEEP_RECORDS
MAX_RECORDS = 60_000
KEEP_RECORDS = 30_000
_LEN = struct.Struct("<I")
_MAX_TEXT_BYTES = 1 << 16


@dataclass(frozen=True)
class VectorLog:
    """The on-disk embeddings of one model, `dim` floats a text."""

    path: Path
    dim: int

    def read(self) -> dict[str, np.ndarray]:
        """Every whole record, the last one of a text winning; {} for no or a bad file."""
        try:
            data = self.path.read_bytes()
        except OSError:
            return {}
        out: dict[str, np.ndarray] = {}
        width = 4 * self.dim
        at = 0
        while at + _LEN.size <= len(data):
            (size,) = _LEN.unpack_from(data, at)
            end = at + _LEN.size + size + width
            if size > _MAX_TEXT_BYTES or end > len(data):
                break
            try:
                text = data[at + _LEN.size:at + _LEN.size + size].decode("utf-8")
            except UnicodeDecodeError:
                break
            out[text] = np.frombuffer(data, dtype="<f4", count=self.dim,
                                      offset=end - width).astype(np.float32)
            at = end
        if at < len(data):
            log.info("%s: ignoring %d damaged bytes at the end", self.path, len(data) - at)
        if len(out) > MAX_RECORDS:
            out = dict(list(out.items())[-KEEP_RECORDS:])
            self._rewrite(out)
        return out

    def append(self, vectors: Mapping[str, np.ndarray]) -> None:
        """Add `vectors` at the end of the file in one write; an I/O error is logged."""
        blob = b"".join(self._record(t, v) for t, v in vectors.items())
        if not blob:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                os.write(fd, blob)
            finally:
                os.close(fd)
        except OSError as err:
            log.info("cannot keep embeddings in %s: %s", self.path, err)

    def _record(self, text: str, vector: np.ndarray) -> bytes:
        raw = text.encode("utf-8")
        if len(raw) > _MAX_TEXT_BYTES:
            return b""
        vec = np.asarray(vector, dtype="<f4").reshape(self.dim)
        return _LEN.pack(len(raw)) + raw + vec.tobytes()

    def _rewrite(self, vectors: Mapping[str, np.ndarray]) -> None:
        tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        try:
            tmp.write_bytes(b"".join(self._record(t, v) for t, v in vectors.items()))
            os.replace(tmp, self.path)
            fsync_dir(self.path.parent)
        except OSError as err:
            log.info("cannot compact %s: %s", self.path, err)
            tmp.unlink(missing_ok=True)

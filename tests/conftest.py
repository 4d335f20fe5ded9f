"""Settings for every test: the shared encoder keeps its vectors in memory only, so a
test counts the forward passes of this run, not of earlier runs on this machine (the
ONNX file itself is shared: it is built once per model and machine)."""

from __future__ import annotations

import os

os.environ.setdefault("DIAGBT_VECTORS", "0")

"""How a benchmark prints its figures: one JSON document, or one aligned line a figure.

    print_results({"load_after": 0.5}, as_json=False, width=12)
    # load_after   0.5
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any


def print_results(results: Mapping[str, Any], as_json: bool, width: int) -> None:
    """`results` as indented JSON, or as `key value` lines with keys padded to `width`."""
    if as_json:
        print(json.dumps(results, indent=2))
        return
    for key, value in results.items():
        print(f"{key:{width}s} {value}")

"""Hooks used by the tests: one that hangs, and one that stops a run at a chosen asset and says so."""

import time
from pathlib import Path

_CALLS = {"n": 0}


def hang(value, **kwargs):
    time.sleep(3600)
    return value


def pause_at(record, *, n: int, marker: str, release: str | None = None):
    """after_export hook: at the n-th finished asset, create ``marker`` and wait until ``release`` exists
    (forever without one). A test waits for the marker, so it knows exactly where the run is when it
    kills or signals it: n assets written, the n-th not yet recorded in the journal."""
    _CALLS["n"] += 1
    if _CALLS["n"] == n:
        Path(marker).write_text(str(n))
        while release is None or not Path(release).exists():
            time.sleep(0.01)
    return record

"""Helpers shared by the benchmark scripts: the shared data location, a machine description, steady rates."""

from __future__ import annotations

import os
import platform
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED_CMU = ROOT.parent / "shared" / "data" / "cmu"


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def require_shared() -> Path:
    zip_path = SHARED_CMU / "cmu-mocap.zip"
    if not zip_path.is_file():
        print(f"skipped: needs the shared CMU data at {zip_path}")
        raise SystemExit(0)
    return zip_path


def steady_rate(folder: Path, pattern: str, chunk: int = 16) -> float:
    """Files per second a batch wrote into ``folder`` after its first chunk, from the files' modification
    times: from the moment the first ``chunk`` files (one worker's first chunk) exist to the last file,
    so the process start and the first chunk are left out. Files land in bursts of a chunk per worker,
    so a short run overstates the rate by about one chunk per other worker."""
    import numpy as np

    stamps = np.sort([p.stat().st_mtime for p in Path(folder).rglob(pattern)])
    if len(stamps) <= chunk:
        return float("nan")
    return (len(stamps) - chunk) / max(float(stamps[-1] - stamps[chunk - 1]), 1e-9)

"""Helpers shared by the benchmark scripts: the shared data location and a machine description."""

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

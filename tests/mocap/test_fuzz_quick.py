"""A quick subset of the reader fuzzing (the long run: benchmarks/fuzz_readers.py)."""


import pytest

from motiongen.errors import MotionFormatError
from motiongen.mocap.bvh import read_bvh
from benchmarks.baselines.fuzz import fuzz, seed_files


def test_fuzzed_readers_parse_or_raise_motion_format_error(cmu_dir):
    seeds, asf = seed_files(cmu_dir)
    totals = fuzz(seeds, asf, 150, seed=12345)
    print(totals.merge_line())
    assert sum(totals.tried.values()) == 450
    assert totals.crashes == []
    assert all(totals.rejected[r] > 0 and totals.parsed[r] > 0 for r in ("asf", "amc", "bvh"))


HUGE_SCRIPT = """
import resource, sys
from motiongen.errors import MotionFormatError
from motiongen.mocap.bvh import read_bvh
text = open(sys.argv[1], "rb").read().replace(b"Frames: 61", b"Frames: 1000000000")
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
try:
    read_bvh("huge.bvh", data=text)
except MotionFormatError as e:
    assert "declares 1000000000 frames but the file has 61" in str(e) and e.line is not None, e
    print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)
"""


def test_huge_declared_frame_count_does_not_allocate(cmu_dir):
    """In a fresh process, so the peak RSS measures this read alone (it can fail: an allocation from
    the header would show as gigabytes)."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", HUGE_SCRIPT, str(cmu_dir / "bvh/02/02_03.bvh")], capture_output=True, text=True, check=True)
    assert int(out.stdout.strip()) < 50 * 1024  # KiB: < 50 MiB


def test_files_over_the_size_limit_are_refused_before_reading(tmp_path, monkeypatch):
    import motiongen.mocap.asfamc as asfamc

    monkeypatch.setattr(asfamc, "MAX_FILE_BYTES", 1000)
    p = tmp_path / "big.bvh"
    p.write_bytes(b"HIERARCHY\n" + b" " * 2000)
    with pytest.raises(MotionFormatError, match="accept at most"):
        read_bvh(p)

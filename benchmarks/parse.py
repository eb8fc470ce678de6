"""Reader figures on the shared CMU data: parse speed (frames/s) for AMC and BVH, every file parsed.

Run: .venv/bin/python benchmarks/parse.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import machine, require_shared  # noqa: E402
from motiongen.mocap.asfamc import read_amc, read_asf  # noqa: E402
from motiongen.mocap.bvh import read_bvh  # noqa: E402
from motiongen.mocap.sources import Source  # noqa: E402


def main():
    src = Source(require_shared())
    members = sorted(src.members)
    asfs = {Path(m).stem: m for m in members if m.endswith(".asf")}
    amcs = [m for m in members if m.endswith(".amc")]
    bvhs = [m for m in members if m.endswith(".bvh")]
    # Read bytes first so the timing is parsing, not unzipping.
    blobs = {m: src.read(m) for m in amcs + bvhs + list(asfs.values())}
    print(f"machine: {machine()}")
    for kind, files in (("amc", amcs), ("bvh", bvhs)):
        frames = 0
        failures = []
        t0 = time.perf_counter()
        asf_cache = {}
        for m in files:
            try:
                if kind == "amc":
                    subj = Path(m).stem.split("_")[0]
                    if subj not in asf_cache:
                        asf_cache[subj] = read_asf(m, data=blobs[asfs[subj]])
                    motion = read_amc(m, asf_cache[subj], data=blobs[m])
                else:
                    motion = read_bvh(m, data=blobs[m])
                frames += motion.num_frames
            except Exception as e:  # report every failure by name
                failures.append((m, repr(e)))
        dt = time.perf_counter() - t0
        mb = sum(len(blobs[m]) for m in files) / 2**20
        print(f"{kind}: {len(files)} files, {frames} frames, failures {len(failures)}, {dt:.2f} s, "
              f"{frames / dt:,.0f} frames/s, {mb / dt:.1f} MiB/s")
        for m, e in failures:
            print(f"  FAILED {m}: {e}")
    # Memory of one parse: the README's "about 20x the file" (run in a fresh process per file).
    import subprocess

    largest = max(amcs, key=lambda m: len(blobs[m]))
    code = (
        "import zipfile\nfrom motiongen.mocap.asfamc import read_amc, read_asf\n"
        f"z = zipfile.ZipFile({str(src.path)!r}); amc = z.read({largest!r}); asf = read_asf('a', data=z.read({asfs[Path(largest).stem.split('_')[0]]!r}))\n"
        "import tracemalloc\ntracemalloc.start()\nread_amc('m', asf, data=amc)\n"
        "print(tracemalloc.get_traced_memory()[1] / 2**20)\n"
    )
    grew = float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip())
    size = len(blobs[largest]) / 2**20
    print(f"largest file {largest}: {size:.1f} MiB, peak Python allocations {grew:.0f} MiB while parsing it ({grew / size:.0f}x the file)")


if __name__ == "__main__":
    main()

"""The review gallery at scale: writing the page for COUNT assets, and its first render in headless Chromium.

Exports COUNT 4-s glb clips (genmm; reused when FOLDER already holds them), then:

* ``motiongen gallery`` (in process): the first write (every clip's script) and a rewrite (nothing
  changed: only the page and data are written again);
* opens the page from ``file://`` in Debian's headless Chromium (``tests/gallery/drive.mjs``, SwiftShader:
  WebGL on the CPU) ``--repeats`` times and reports, from the page's own clock (``performance.now()``,
  ms since navigation started): the viewer script running, the tiles built, the first tile drawn, and
  **every tile visible at load drawn** (their clip scripts loaded, parsed by three.js and rendered) —
  the first render; then the page's frame rate while those tiles play, and how long tiles half-way
  down the page take to play after a scroll.

    python benchmarks/gallery.py --count 2000
    python benchmarks/gallery.py --count 24 --folder runs/gallery-24

It also times the first write for OTHER clips written only as USD (usda) and only as BVH, whose
joint positions the gallery reads back from each file.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, machine  # noqa: E402

DRIVER = ROOT / "tests" / "gallery" / "drive.mjs"


def ensure_batch(folder: Path, count: int, fmt: str = "glb") -> float | None:
    manifest = folder / "manifest.json"
    if manifest.is_file() and len(json.loads(manifest.read_text())["assets"]) == count:
        return None
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "motiongen.cli", "export", "--format", fmt, "--count", str(count), "--seconds", "4",
                    "--workers", "2", "--out", str(folder), "--quiet"], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def cpu_pressure() -> str:
    """The share of the last minute some task waited for a CPU (Linux PSI): a busy shared host shows here."""
    try:
        line = Path("/proc/pressure/cpu").read_text().splitlines()[0]
        return next(f.split("=")[1] for f in line.split() if f.startswith("avg60=")) + " %"
    except (OSError, StopIteration, IndexError):
        return "n/a"


def open_page(page: Path) -> dict:
    proc = subprocess.run(["node", str(DRIVER), json.dumps({"page": str(page), "mode": "bench", "width": 1400, "height": 900})],
                          capture_output=True, text=True, check=True, cwd=ROOT)
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    if "driver_error" in result:
        raise SystemExit(result["driver_error"])
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--folder", type=Path, default=None, help="where the clips are (default runs/gallery-COUNT)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--other", type=int, default=20, help="clips of the USD-only and BVH-only folders")
    args = ap.parse_args()
    from motiongen.gallery import write_gallery
    from motiongen.gallery.build import GALLERY_FOLDER

    folder = args.folder or ROOT / "runs" / f"gallery-{args.count}"
    exported = ensure_batch(folder, args.count)
    print(f"machine: {machine()}; CPU pressure before (/proc/pressure/cpu, some avg60): {cpu_pressure()}")
    print(f"{args.count} glb clips of 4 s in {folder}" + ("" if exported is None else f" (exported in {exported:.0f} s)"))
    gallery = folder / GALLERY_FOLDER
    if gallery.exists():
        import shutil

        shutil.rmtree(gallery)
    first = write_gallery(folder)
    again = write_gallery(folder)
    size = sum(p.stat().st_size for p in gallery.rglob("*") if p.is_file())
    data_size = (gallery / "data.js").stat().st_size
    print(f"motiongen gallery: first write {first.seconds:.2f} s ({first.payloads_written} clip scripts), "
          f"rewrite {again.seconds:.2f} s ({again.payloads_written} written, {again.payloads_kept} unchanged); "
          f"gallery/ {size / 1e6:.0f} MB, data.js {data_size / 1e3:.0f} kB")
    import os

    os.sync()   # the page's timings should not include the disk writing back what the gallery just wrote
    time.sleep(2)
    runs = []
    for _ in range(args.repeats):
        runs.append(open_page(folder / "index.html"))
        time.sleep(3)   # the last browser's processes wind down before the next load is timed
    visible = runs[0]["status"]["initialVisible"]
    errors = sum(len(r["console_errors"]) + len(r["page_errors"]) + len(r["status"]["errors"]) for r in runs)
    outside = sum(len(r["outside_requests"]) for r in runs)
    print(f"headless Chromium (SwiftShader: WebGL on the CPU), 1400x900 window, {visible} tiles visible at load, "
          f"{args.repeats} loads; console errors {errors}, requests outside the folder {outside}")

    def row(label: str, values: list[float], unit: str = "s", scale: float = 1000.0) -> None:
        print(f"  {label:<38}: median {statistics.median(values) / scale:.2f} {unit} (all: "
              + ", ".join(f"{v / scale:.2f}" for v in values) + ")")

    row("viewer script running", [r["status"]["viewerScriptMs"] for r in runs])
    row("tiles built (data.js read)", [r["status"]["tilesBuiltMs"] for r in runs])
    row("first tile drawn", [r["status"]["firstTileMs"] for r in runs])
    row("every visible tile drawn (first render)", [r["status"]["allVisibleMs"] for r in runs])
    row("playing: page frames per second", [r["page_fps"] for r in runs], unit="fps", scale=1.0)
    row("scrolled half-way: every tile there drawn", [r["scroll_drawn_ms"] for r in runs])
    print(f"  CPU pressure after the loads: {cpu_pressure()} (the loads themselves add to it)")
    # clips written only as USD or BVH are read back through their format's API for the page
    for fmt in ("usda", "bvh"):
        other = ROOT / "runs" / f"gallery-{fmt}-{args.other}"
        ensure_batch(other, args.other, fmt)
        import shutil

        shutil.rmtree(other / GALLERY_FOLDER, ignore_errors=True)
        result = write_gallery(other)
        print(f"{args.other} {fmt}-only clips: first write {result.seconds:.2f} s ({result.seconds / args.other * 1000:.0f} ms per clip: "
              "joint positions read back from each file)")


if __name__ == "__main__":
    main()

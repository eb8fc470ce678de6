"""A batch killed with SIGKILL at random points in turn, then rerun: is every asset written once?

Runs ``motiongen export --format glb --count N`` (the shipped default model) into one folder, kills it
with SIGKILL at ``--kills`` random moments in turn (each time once a random number of new files has
appeared, restarting the same command after each kill), then lets the last run finish. Every write of
an asset is an atomic rename, so it gets a new inode: the script records each asset's inodes and
reports how many assets were written more than once (at most the ones in flight at a kill), whether
all N verify against the manifest, and whether the folder equals an uninterrupted run's.

Run: .venv/bin/python benchmarks/kill_resume.py [--count 200] [--kills 5] [--seed 0]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, machine  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--kills", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="motiongen-kill-"))
    out, ref = tmp / "out", tmp / "ref"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    cmd = lambda folder: [sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--count", str(args.count),  # noqa: E731
                          "--seconds", "4", "--out", str(folder), "--quiet"]
    print(f"machine: {machine()}; {args.count} glb clips, {args.kills} SIGKILLs in turn")
    subprocess.run(cmd(ref), env=env, check=True, capture_output=True)
    rng = random.Random(args.seed)
    inodes: dict[str, set[int]] = {}

    def assets(folder):
        return [p for p in folder.glob("*.glb") if not p.name.startswith(".")]  # not a temp file mid-write

    def scan():
        for p in assets(out):
            inodes.setdefault(p.name, set()).add(p.stat().st_ino)

    in_flight = 0
    for k in range(args.kills):
        have = len(assets(out)) if out.exists() else 0
        target = min(args.count - 1, have + rng.randint(5, max(6, (args.count - have) // (args.kills - k + 1))))
        proc = subprocess.Popen(cmd(out), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 600
        while time.time() < deadline and proc.poll() is None and len(assets(out)) < target:
            scan()
            time.sleep(0.02)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        scan()
        in_flight += 1  # one asset at a time is in flight in a single process
        print(f"kill {k + 1}: {len(assets(out))} files on disk")
    subprocess.run(cmd(out), env=env, check=True, capture_output=True)
    scan()
    twice = {n: len(s) for n, s in inodes.items() if len(s) > 1}
    m = json.loads((out / "manifest.json").read_text())
    verified = sum(1 for r in m["assets"] if hashlib.sha256((out / r["path"]).read_bytes()).hexdigest() == r["sha256"])
    digest = lambda folder: {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in assets(folder)}  # noqa: E731
    print(f"assets: {len(assets(out))} on disk, {len(m['assets'])} in the manifest, {verified} verify")
    print(f"written more than once: {len(twice)} (at most {in_flight}, one in flight per kill): {sorted(twice)}")
    print(f"equal to an uninterrupted run: {digest(out) == digest(ref)}")
    print(f"journals left: {len(list(out.glob('.motiongen-journal-*')))}")


if __name__ == "__main__":
    main()

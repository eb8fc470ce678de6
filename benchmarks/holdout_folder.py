"""A folder of mocap files for ``motiongen eval --holdout``: a prepared dataset's held-out takes, copied out
of its source zip as the files they were read from (the AMC and its subject's ASF where a take has one,
else the BVH), so the folder route can be checked against the dataset's own held-out split.

    .venv/bin/python benchmarks/holdout_folder.py --data data/cmu30_subjects.npz --out /tmp/held_out_takes
    motiongen train genmm --data data/cmu30_subjects.npz --out runs/genmm-subjects
    motiongen eval --data data/cmu30_subjects.npz --holdout /tmp/held_out_takes --models runs/genmm-subjects/model.pt
"""

from __future__ import annotations

import argparse
import sys
import zipfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=Path("data/cmu30_subjects.npz"))
    ap.add_argument("--source", type=Path, default=None, help="the CMU zip (default: the dataset's recorded source)")
    ap.add_argument("--held-out", default="auto", choices=["auto", "test", "val+test"])
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    from motiongen.eval.evaluate import held_out_splits, trial_positions
    from motiongen.represent.dataset import Dataset

    ds = Dataset(args.data)
    source = args.source or Path(str(ds["source"]))
    if not source.is_file() or source.suffix != ".zip":
        raise SystemExit(f"--source: {source} is not the CMU zip")
    ids = [str(ds["trial_ids"][k]) for k, _ in trial_positions(ds, held_out_splits(ds, args.held_out))]
    z = zipfile.ZipFile(source)
    names = set(z.namelist())
    written, missing = 0, []
    for t in ids:
        s = t.split("_")[0]
        amc, bvh = f"asfamc/{s}/{t}.amc", f"bvh/{s}/{t}.bvh"
        files = [amc, f"asfamc/{s}/{s}.asf"] if amc in names else [bvh] if bvh in names else []
        if not files:
            missing.append(t)
            continue
        for f in files:
            (args.out / f).parent.mkdir(parents=True, exist_ok=True)
            (args.out / f).write_bytes(z.read(f))
        written += 1
    print(f"{written} held-out takes of {args.data} written under {args.out}" + (f"; not in the zip: {', '.join(missing)}" if missing else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

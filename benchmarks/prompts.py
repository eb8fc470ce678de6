"""Prompts in words (motiongen.text): accuracy on tests/text/prompts.yaml and parse+match time per prompt.

Accuracy, against the shipped genmm bank (200 takes) and, when ../shared/data/cmu/subset.tsv exists, the
full take index (260 takes), for the development prompts, the held-out ones (written before the matcher
and not tuned on), the "late" ones (written after the tuning, evaluated once) and all: holdable prompts answered correctly, lacking ones refused with suggestions,
and prompts answered wrongly (silently wrong). Then the time of parse_prompt per prompt (median, max,
first call) in this process, and in fresh processes the cold costs: importing motiongen.text, building
an index (loads simplemma's dictionary) and the first parse, or loading a saved index (no simplemma)
and the first parse. Then one plan goes through motiongen.text.schedule into genmm's synthesis. Last,
per part of a few prompts, FID (the eval's learned features, motiongen/eval/extractor.py) of the part's
4-s windows, made as `motiongen export` makes them (the clip request, then genmm), against the 4-s
windows (every 3rd frame) of the bank takes the part matched, beside the FID of unconditioned genmm clips
against the same windows: how much nearer the prompt brings the clips to what it matched. Parts whose
takes are shorter than 4 s have no window to compare with (none in the list).

Run: .venv/bin/python benchmarks/prompts.py [--fid-only] [--clips N]
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import ROOT, SHARED_CMU, machine  # noqa: E402
from motiongen.text import TakeIndex, parse_prompt, PromptError  # noqa: E402
from motiongen.text.evaluate import evaluate, load_prompt_set, summary  # noqa: E402

PROMPTS = ROOT / "tests" / "text" / "prompts.yaml"


def pct(x: float) -> str:
    return f"{100 * x:5.1f} %"


def accuracy(label: str, index: TakeIndex, cases) -> None:
    print(f"\n{label} ({len(index)} takes, {index.seconds_of(range(len(index))) / 60:.1f} min)")
    print(f"  {'set':9} {'holdable correct':>22} {'lacking refused':>22} {'silently wrong':>20}")
    failures = []
    for name, subset in [(g, [c for c in cases if c.group == g]) for g in ("dev", "holdout", "late")] + [("all", cases)]:
        outcomes = evaluate(subset, index)
        s = summary(outcomes)
        print(f"  {name:9} {s['holdable_correct']:4d}/{s['holdable']:<4d} {pct(s['holdable_correct_rate'])}"
              f"      {s['lacking_refused']:4d}/{s['lacking']:<4d} {pct(s['lacking_refused_rate'])}"
              f"    {s['silently_wrong']:4d}/{s['total']:<4d} {pct(s['silently_wrong_rate'])}")
        if name == "all":
            failures = [o for o in outcomes if o.status not in ("correct", "refused")]
    for o in failures:
        print(f"  {o.status} ({o.case.section}) {o.case.prompt!r}: {o.detail[:300]}")


def timing(index: TakeIndex, cases) -> None:
    prompts = [c.prompt for c in cases]
    fresh = TakeIndex(index.takes, forms=index.forms)     # an index no prompt has gone through yet
    times = []
    for p in prompts:
        t0 = time.perf_counter()
        try:
            parse_prompt(p, fresh)
        except PromptError:
            pass
        times.append(time.perf_counter() - t0)
    print(f"\nparse+match per prompt, {len(prompts)} prompts against the bank index (this process, index built):")
    print(f"  first call {1000 * times[0]:.1f} ms, median {1000 * statistics.median(times):.2f} ms, "
          f"max {1000 * max(times):.1f} ms")


COLD = r"""
import json, sys, time
import numpy   # the pipeline has it loaded before any prompt: not counted
t0 = time.perf_counter()
from motiongen.text import TakeIndex, parse_prompt
t1 = time.perf_counter()
mode, path = sys.argv[1], sys.argv[2]
data = json.load(open(path))
if mode == "build":
    index = TakeIndex.from_meta(*data)
else:
    index = TakeIndex.from_dict(data)
t2 = time.perf_counter()
parse_prompt("a character climbs stairs, then waves for 3 s", index)
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "index": t2 - t1, "first": t3 - t2, "simplemma": "simplemma" in sys.modules}))
"""


LEMMATISER = r"""
import json, time
t0 = time.perf_counter()
import simplemma
t1 = time.perf_counter()
simplemma.lemmatize("walks", lang="en")
t2 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "first": t2 - t1}))
"""


def cold(index: TakeIndex, runs: int = 3) -> None:
    meta = [list(index.ids), [t.description for t in index.takes], [list(t.tags) for t in index.takes],
            [t.seconds for t in index.takes]]
    with tempfile.TemporaryDirectory() as tmp:
        meta_path, saved_path = Path(tmp) / "meta.json", Path(tmp) / "index.json"
        meta_path.write_text(json.dumps(meta))
        saved_path.write_text(json.dumps(index.to_dict()))
        print(f"\ncold start in a fresh process (best of {runs}; numpy already imported; saved index "
              f"{saved_path.stat().st_size / 1024:.0f} KiB):")
        rows = [json.loads(subprocess.run([sys.executable, "-c", LEMMATISER], capture_output=True, text=True,
                                          check=True).stdout) for _ in range(runs)]
        best = min(rows, key=lambda r: r["import"] + r["first"])
        print(f"  {'simplemma alone':44}: import {1000 * best['import']:.0f} ms, first lemmatize (loads its English "
              f"dictionary) {1000 * best['first']:.0f} ms")
        for mode, path, what in (("build", meta_path, "build the index from the bank's takes"),
                                 ("load", saved_path, "load a saved index (TakeIndex.from_dict)")):
            rows = []
            for _ in range(runs):
                out = subprocess.run([sys.executable, "-c", COLD, mode, str(path)], capture_output=True, text=True,
                                     cwd=ROOT, check=True)
                rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
            best = min(rows, key=lambda r: r["import"] + r["index"] + r["first"])
            print(f"  {what:44}: import {1000 * best['import']:.0f} ms, index {1000 * best['index']:.0f} ms, "
                  f"first parse {1000 * best['first']:.1f} ms, total {1000 * (best['import'] + best['index'] + best['first']):.0f} ms"
                  f" (simplemma loaded: {best['simplemma']})")


def synthesis(generator, index: TakeIndex) -> None:
    import numpy as np

    from motiongen.text.schedule import schedule_for_plan

    plan = parse_prompt("a character climbs stairs, then waves", index, seconds=6)
    schedule = schedule_for_plan(plan, generator)
    frames = generator.frames_for(plan.seconds)
    t0 = time.perf_counter()
    res = generator.synthesizer.run([np.random.default_rng(7)], frames, schedule=schedule)
    dt = time.perf_counter() - t0
    ids = generator.meta["trial_ids"]
    bounds = schedule.bounds(res.trials.shape[1])
    print(f"\nsynthesis from a plan ({plan.text!r}, {frames} frames, {dt:.2f} s): trials of the finest patches per part")
    start = 0
    for part, end in zip(plan.parts, bounds):
        used = sorted({ids[k] for k in res.trials[0][start:end]})
        print(f"  {part.text!r}: {used} (part takes: {list(part.take_ids)})")
        start = end


FID_PROMPTS = ["walk", "run", "jump", "a character climbs stairs", "wave", "sit down", "do a cartwheel",
               "climb a ladder", "dance", "a boxer throws punches", "act like a chicken", "mop the floor",
               "walks, then climbs stairs, then waves"]


def per_part_fid(clips: int = 64, min_windows: int = 100) -> None:
    """Per part of FID_PROMPTS (4 s each): FID of its windows against its matched takes' windows, and of
    unconditioned clips against the same windows; features z-scored with the whole bank's windows (as
    the eval z-scores with the training windows'). Parts whose takes hold fewer than ``min_windows``
    4-s windows get no FID (a 64-D covariance from a few overlapping windows says nothing)."""
    import numpy as np

    from motiongen.clips import build_request, sample_batch
    from motiongen.clips.request import generator_for
    from motiongen.eval.evaluate import _floored_std, cut_windows, windows_to_features
    from motiongen.eval.extractor import load_extractor
    from motiongen.eval.metrics import fid
    from motiongen.schemas.job import AssetGroup

    extractor = load_extractor()
    gen = generator_for("genmm")
    bank = gen.bank_positions()
    t0 = time.perf_counter()
    everything = extractor.features(windows_to_features(cut_windows([t for t in bank if len(t) >= 120], 15)))
    mean, std = everything.mean(axis=0), _floored_std(everything)

    def feats(windows):
        return (extractor.features(windows_to_features(windows)) - mean) / std

    seeds = list(range(1000, 1000 + clips))
    free = feats(sample_batch(build_request(AssetGroup(seconds=4)), seeds).positions)
    print(f"\nper-part FID against the matched takes ({clips} clips per prompt, seeds {seeds[0]}..{seeds[-1]}, the "
          f"generator's clips before IK; the eval's learned features z-scored with all {len(everything)} bank windows "
          f"(every 15th frame); reference: the matched takes' 4-s windows, every 3rd frame; no FID under "
          f"{min_windows} windows):")
    print(f"  {'part':44} {'takes':>5} {'s held':>7} {'windows':>7} {'FID part':>9} {'FID unconditioned':>18}")
    shares = []
    for prompt in FID_PROMPTS:
        request = build_request(AssetGroup(prompt=prompt, count=clips))
        batch = sample_batch(request, seeds)
        positions = batch.positions
        matched = {i for part in request.plan.parts for i in part.take_ids}
        shares.append(min(sum(x["share"] for x in srcs if x["trial"] in matched) for srcs in batch.meta["sources"]))
        for n, part in enumerate(request.plan.parts):
            ref_trials = [bank[k] for k in part.takes if len(bank[k]) >= 120]
            windows = sum(max(0, (len(t) - 120) // 3 + 1) for t in ref_trials)
            label = repr(part.text) + (f" of {len(request.plan.parts)}" if len(request.plan.parts) > 1 else "")
            head = f"  {label:44} {len(part.takes):5d} {part.matched_seconds:7.1f} {windows:7d}"
            if windows < min_windows or part.seconds != 4.0:
                print(f"{head} {'-':>9} {'-':>18}")
                continue
            ref = feats(cut_windows(ref_trials, 3))
            mine = feats(positions[:, 120 * n:120 * (n + 1)])
            print(f"{head} {fid(mine, ref):9.2f} {fid(free, ref):18.2f}")
    print(f"  share of each clip's patches from its prompt's matched takes (extra.sources in the manifest): "
          f"min over the {len(FID_PROMPTS)} prompts' {clips} clips {min(shares):.3f}")
    print(f"  ({time.perf_counter() - t0:.0f} s)")


def main():
    from motiongen.models import load

    clips = int(sys.argv[sys.argv.index("--clips") + 1]) if "--clips" in sys.argv else 64
    if "--fid-only" in sys.argv:
        print(f"machine: {machine()}")
        per_part_fid(clips)
        return

    print(f"machine: {machine()}")
    cases = load_prompt_set(PROMPTS)
    n_hold = sum(c.parts is not None for c in cases)
    print(f"prompt set: {len(cases)} prompts ({n_hold} holdable in subset.tsv, {len(cases) - n_hold} lacking; "
          f"{sum(c.group == 'holdout' for c in cases)} held out, written before the matcher; "
          f"{sum(c.group == 'late' for c in cases)} 'late', written after tuning and evaluated once)")
    t0 = time.perf_counter()
    generator = load("genmm")
    t1 = time.perf_counter()
    bank_index = TakeIndex.from_generator(generator)
    t2 = time.perf_counter()
    print(f"genmm bank loaded in {t1 - t0:.2f} s; its index built in {1000 * (t2 - t1):.0f} ms (simplemma's dictionary "
          f"loaded on the way)")
    accuracy("shipped genmm bank", bank_index, cases)
    tsv = SHARED_CMU / "subset.tsv"
    if tsv.is_file():
        accuracy(f"full take index {tsv.name}", TakeIndex.from_tsv(tsv), cases)
    else:
        print(f"\n(no {tsv}: the full take index is skipped)")
    timing(bank_index, cases)
    cold(bank_index)
    synthesis(generator, bank_index)
    per_part_fid(clips)


if __name__ == "__main__":
    main()

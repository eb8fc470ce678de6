"""genmm's near-copy guards on prompt parts made from few takes (issue 26): for take sets of 1 to 66 takes,
N clips of a part of 4 s (alone, or after a 4-s walk with --two), with the product's prompt schedule
(the verbatim-run guard per part, over min(part, the motion its takes hold), each part kept to its takes,
twice the attempts) or, with --clip-guard, the guards a sequence gets (the run over the whole clip).

Columns, for the part: its longest verbatim run from one take as a share of the part (median, max) and as
a share of min(part, motion held) (max); its share of patches from its own takes (min); the distance of
its 4-s window to the nearest 4-s window of the bank (pose_sequence_vectors, m; median, min) against the
novelty threshold; the share of clips the novelty filter still flags as near copies; seconds per clip.

With --sets it prints instead how many distinct take sets the parts of the prompt set
(tests/text/prompts.yaml) match in the shipped bank, by number of takes, and the motion they hold.

Run: .venv/bin/python benchmarks/prompt_guards.py [N] [--two] [--clip-guard] | --sets
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks._common import machine  # noqa: E402
from motiongen.mocap.kinds import Segment  # noqa: E402
from motiongen.models import load  # noqa: E402
from motiongen.models.genmm.synthesis import Schedule  # noqa: E402

SETS = {
    "1 take 1.6 s (side step)": ["127_13"],
    "1 take 3.4 s (high jump)": ["16_03"],
    "1 take 5 s (kick ball)": ["11_01"],
    "1 take 10 s (climb 3 steps)": ["14_21"],
    "1 take 17 s (jump up and down)": ["49_02"],
    "1 take 27 s (chicken)": ["29_22"],
    "1 take 36 s (dog)": ["29_17"],
    "2 takes 4.2 s (run jump over)": ["127_26", "127_27"],
    "2 takes 8.7 s (cartwheel)": ["49_07", "49_08"],
    "2 takes 25 s (climb ladder)": ["14_34", "14_35"],
    "3 takes 8 s (walk 90 right)": ["16_19", "16_29", "16_30"],
    "3 takes 107 s (wave)": ["14_24", "14_25", "14_26"],
}


def take_sets() -> None:
    """The distinct take sets the prompt set's parts match in the bank, by size."""
    from motiongen.text import PromptError, TakeIndex, parse_prompt
    from motiongen.text.evaluate import load_prompt_set

    index = TakeIndex.from_generator(load("genmm"))
    sets: dict[tuple[str, ...], float] = {}
    cases = load_prompt_set(Path(__file__).resolve().parents[1] / "tests" / "text" / "prompts.yaml")
    for case in cases:
        try:
            plan = parse_prompt(case.prompt, index)
        except PromptError:
            continue
        for part in plan.parts:
            sets[part.take_ids] = part.matched_seconds
    print(f"distinct take sets matched by the parts of the {len(cases)} prompts, in the shipped bank: {len(sets)}")
    for size, label in ((1, "1 take"), (2, "2 takes"), (3, "3 takes"), (4, "4-9 takes"), (10, "10 or more")):
        held = [s for ids, s in sets.items() if (len(ids) == size if size < 4 else 4 <= len(ids) < 10 if size == 4 else len(ids) >= 10)]
        if held:
            print(f"  {label:10}: {len(held):3d} sets, {min(held):6.1f}-{max(held):6.1f} s of motion, "
                  f"{sum(h < 30 for h in held)} under MIN_KIND_SECONDS (30 s)")


def main(argv: list[str]) -> None:
    if "--sets" in argv:
        take_sets()
        return
    n = int(argv[0]) if argv and argv[0].isdigit() else 16
    two, clip_guard = "--two" in argv, "--clip-guard" in argv
    g = load("genmm")
    syn, nov, thr = g.synthesizer, g.novelty_index(), g.novelty_threshold_m
    ids = list(g.meta["trial_ids"])
    walk = [i for i, t in zip(ids, g.meta["trial_tags"]) if "walk" in t]
    sets = {**SETS, f"{len(walk)} takes 230 s (walk)": walk}
    print(f"machine: {machine()}")
    print(f"{n} clips per set, seeds 0..{n - 1}; {'a 4-s walk, then ' if two else ''}the part (4 s); guards: "
          f"{'as a sequence gets them (run over the whole clip, attempts ' + str(syn.attempts) + ')' if clip_guard else 'the prompt schedule (run per part over min(part, held), parts kept to their takes, attempts ' + str(2 * syn.attempts) + ')'}; "
          f"max_run {syn.max_run}; novelty threshold {thr:.3f} m")
    print(f"{'take set':32} {'run/part med':>12} {'max':>5} {'run/held max':>12} {'own min':>7} {'dist med':>8} "
          f"{'min':>6} {'copy':>5} {'s/clip':>6}")
    for label, take_ids in sets.items():
        part = Segment((), 4.0, takes=tuple(take_ids), name="part")
        segs = (Segment((), 4.0, takes=tuple(walk), name="walk"), part) if two else (part,)
        sched = g.schedule_for(segs)
        if clip_guard:
            sched = Schedule(sched.ends, sched.trials)
        frames = 120 * len(segs)
        t0 = time.perf_counter()
        res = syn.run([np.random.default_rng(s) for s in range(n)], frames, reject=g._is_copy, schedule=sched)
        dt = (time.perf_counter() - t0) / n
        length = syn.lengths(frames)[-1]
        seg = sched.segment_of(np.arange(res.trials.shape[1]) + syn.patch // 2, length)
        cols = np.nonzero(seg == len(segs) - 1)[0]
        one = Schedule((1.0,), (sched.trials[-1],), per_segment=True)
        span = len(cols) + syn.patch - 1
        r_part = syn.segment_runs(res.trials[:, cols], res.local[:, cols], one, span)
        held = int(syn.levels[-1].lengths[sched.trials[-1]].sum())
        r_held = syn.segment_runs(res.trials[:, cols], res.local[:, cols], one, span, held=np.array([held]))
        own = np.isin(res.trials[:, cols], np.flatnonzero(sched.trials[-1])).mean(axis=1)
        P = g.to_positions(g.normalizer.denormalize(res.X / g.weights))
        d = nov._nearest_exact(P[:, -120:], np.full(n, -1), 1e3, k=64)
        copy = g._is_copy(res.X)
        print(f"{label:32} {np.median(r_part):12.2f} {r_part.max():5.2f} {r_held.max():12.2f} {own.min():7.2f} "
              f"{np.median(d):8.2f} {d.min():6.2f} {copy.mean():5.2f} {dt:6.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])

"""Mutation fuzzing of the readers: every input must parse to a valid Motion or raise MotionFormatError.

Used by ``benchmarks/fuzz_readers.py`` (the long run, with totals) and by a quick subset in the
default tests. Mutations of real CMU files: truncation at every section, byte flips, deleted and
duplicated lines, huge/negative numbers, NaN/inf, wrong channel counts, hierarchy cycles and
duplicate names, empty files, binary garbage and enormous declared frame counts.
"""

from __future__ import annotations

import random
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from motiongen.core.motion import Motion
from motiongen.errors import MotionFormatError

_NUMBER = re.compile(rb"-?\d+(\.\d+)?(e[-+]?\d+)?", re.IGNORECASE)


def _lines(data: bytes) -> list[bytes]:
    return data.split(b"\n")


def mutate(data: bytes, rng: random.Random) -> tuple[str, bytes]:
    """One random mutation of ``data``: (its name, the mutated bytes)."""
    kind = rng.choice(MUTATIONS)
    return kind.__name__.lstrip("_"), kind(data, rng)


def _truncate(data, rng):
    return data[: rng.randrange(0, len(data) + 1)]


def _truncate_at_section(data, rng):
    marks = [m.start() for m in re.finditer(rb"(:\w+|MOTION|Frames:|Frame Time:|JOINT|End Site|begin|\n\d+\r?\n)", data)]
    cut = rng.choice(marks) if marks else 0
    return data[: cut + rng.randrange(0, 12)]


def _flip_bytes(data, rng):
    b = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        if b:
            b[rng.randrange(len(b))] = rng.randrange(256)
    return bytes(b)


def _delete_line(data, rng):
    ls = _lines(data)
    if len(ls) > 1:
        del ls[rng.randrange(len(ls))]
    return b"\n".join(ls)


def _duplicate_line(data, rng):
    ls = _lines(data)
    i = rng.randrange(len(ls))
    ls.insert(i, ls[i])
    return b"\n".join(ls)


def _replace_number(data, rng, choices=(b"1e308", b"-1e308", b"-99999999", b"nan", b"inf", b"-inf", b"0", b"1e-320", b"abc", b"")):
    ms = list(_NUMBER.finditer(data))
    if not ms:
        return data
    m = rng.choice(ms)
    return data[: m.start()] + rng.choice(choices) + data[m.end():]


def _huge_frame_count(data, rng):
    return re.sub(rb"Frames:\s*\d+", b"Frames: " + str(rng.choice([10**9, 2**31, 10**18, -5])).encode(), data, count=1)


def _channel_count(data, rng):
    return re.sub(rb"CHANNELS (\d+)", lambda m: b"CHANNELS " + str(int(m.group(1)) + rng.choice([-2, -1, 1, 2, 1000])).encode(), data, count=rng.randint(1, 3))


def _duplicate_name(data, rng):
    names = re.findall(rb"(?:JOINT|name)\s+(\S+)", data)
    if len(names) < 2:
        return data
    a, b = rng.sample(names, 2)
    return data.replace(b, a, 1)


def _hierarchy_cycle(data, rng):
    # ASF: make a bone its own ancestor; BVH: unbalance the braces.
    if b":hierarchy" in data:
        return data.replace(b"lfemur ltibia", b"lfemur ltibia\r\n  ltibia lfemur", 1)
    return data.replace(b"}", b"", 1) if rng.random() < 0.5 else data.replace(b"{", b"{ {", 1)


def _empty(data, rng):
    return b"" if rng.random() < 0.5 else b"\n\r\n  \t\n"


def _garbage(data, rng):
    return bytes(rng.randrange(256) for _ in range(rng.randint(1, 2000)))


def _swap_tokens(data, rng):
    ls = _lines(data)
    i = rng.randrange(len(ls))
    toks = ls[i].split()
    rng.shuffle(toks)
    ls[i] = b" ".join(toks)
    return b"\n".join(ls)


MUTATIONS = [_truncate, _truncate_at_section, _flip_bytes, _delete_line, _duplicate_line, _replace_number, _replace_number,
             _huge_frame_count, _channel_count, _duplicate_name, _hierarchy_cycle, _empty, _garbage, _swap_tokens]


@dataclass
class FuzzTotals:
    tried: Counter = field(default_factory=Counter)
    parsed: Counter = field(default_factory=Counter)
    rejected: Counter = field(default_factory=Counter)
    crashes: list = field(default_factory=list)  # (reader, mutation, exception repr, input head)

    def merge_line(self) -> str:
        return ", ".join(f"{r}: {self.tried[r]} tried, {self.parsed[r]} parsed, {self.rejected[r]} MotionFormatError"
                         for r in sorted(self.tried)) + f"; other exceptions: {len(self.crashes)}"


def _check_motion(m) -> None:
    if not isinstance(m, Motion):
        raise AssertionError(f"reader returned {type(m).__name__}, not a Motion")


def fuzz(seeds: dict[str, bytes], asf_data: bytes, iterations: int, *, seed: int = 0, totals: FuzzTotals | None = None) -> FuzzTotals:
    """Mutate each seed file ``iterations`` times and run its reader; count outcomes.

    ``seeds``: {"asf": ..., "amc": ..., "bvh": ...} file contents; AMC mutants are read against the
    unmutated ``asf_data``.
    """
    from motiongen.mocap.asfamc import read_amc, read_asf
    from motiongen.mocap.bvh import read_bvh

    rng = random.Random(seed)
    totals = totals or FuzzTotals()
    asf = read_asf("seed.asf", data=asf_data)
    for _ in range(iterations):
        for reader, base in seeds.items():
            name, data = mutate(base, rng)
            totals.tried[reader] += 1
            try:
                if reader == "asf":
                    s = read_asf("fuzz.asf", data=data)
                    if not s.skeleton.num_joints:
                        raise AssertionError("empty skeleton")
                elif reader == "amc":
                    _check_motion(read_amc("fuzz.amc", asf, data=data))
                else:
                    _check_motion(read_bvh("fuzz.bvh", data=data))
                totals.parsed[reader] += 1
            except MotionFormatError as e:
                if e.path is None:
                    totals.crashes.append((reader, name, f"MotionFormatError without a file: {e}", data[:80]))
                else:
                    totals.rejected[reader] += 1
            except Exception as e:  # noqa: BLE001 - this is what the fuzzer looks for
                totals.crashes.append((reader, name, repr(e)[:300], data[:80]))
    return totals


def seed_files(folder: Path) -> tuple[dict[str, bytes], bytes]:
    asf = (folder / "asfamc/02/02.asf").read_bytes()
    return {"asf": asf, "amc": (folder / "asfamc/02/02_03.amc").read_bytes(), "bvh": (folder / "bvh/02/02_03.bvh").read_bytes()}, asf

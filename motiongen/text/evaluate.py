"""Scoring prompt parsing against a prompt set (``tests/text/prompts.yaml``): the acceptance measure.

A *case* is a prompt with, per expected part, the take ids that are correct answers (a *holdable*
prompt), or with none (a *lacking* prompt: the data has no such motion). Against an index:

* a holdable case whose every part has a correct take in the index must be answered: **correct** when
  it has the expected number of parts and each part matched at least one correct take with at least
  :data:`MIN_CORRECT_SHARE` of the matched seconds from correct takes (and the expected lengths and
  paces, where the case gives them); a refusal is a **miss**, any other answer **wrong**;
* a lacking case, or a holdable one some part of which has no correct take in the index (the shipped
  bank holds 200 of subset.tsv's 260 takes), must be refused with suggestions: **refused**; an answer
  is **wrong**.

"Silently wrong" is every *wrong*: a plan was returned, and it is not what was asked.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from motiongen.text.index import TakeIndex
from motiongen.text.parse import PromptError, PromptPlan, parse_prompt

MIN_CORRECT_SHARE = 0.6


@dataclass(frozen=True)
class Case:
    """One prompt of a prompt set: ``parts`` (per expected part, the correct take ids; None for a
    lacking prompt), optional expected ``seconds`` and ``pace`` per part, and its ``section``
    ("prompts", "lacking": development; "holdout", "holdout_lacking": written before the matcher;
    "late", "late_lacking": written after the tuning and evaluated once)."""

    prompt: str
    parts: tuple[frozenset[str], ...] | None
    seconds: tuple[float, ...] | None = None
    pace: tuple[str | None, ...] | None = None
    section: str = "prompts"

    @property
    def holdout(self) -> bool:
        return self.section.startswith("holdout")

    @property
    def group(self) -> str:
        """"dev", "holdout" or "late"."""
        return "holdout" if self.holdout else "late" if self.section.startswith("late") else "dev"

    def ids(self) -> set[str]:
        return set().union(*self.parts) if self.parts else set()


@dataclass
class Outcome:
    """How one case fared: ``status`` ("correct", "refused", "miss", "wrong"), whether it was expected
    to be answered (``holdable`` for this index), a ``detail`` line, and the plan or error."""

    case: Case
    status: str
    holdable: bool
    detail: str
    plan: PromptPlan | None = None
    error: PromptError | None = None
    suggestions: bool = field(default=False)


def load_prompt_set(path) -> list[Case]:
    """The cases of a prompt-set YAML (see tests/text/prompts.yaml for the format)."""
    import yaml

    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    groups = {}
    for k, v in (data.get("groups") or {}).items():
        if not isinstance(v, str):   # YAML reads an unquoted 14_20 as the integer 1420
            raise ValueError(f"{path}: group {k}: quote the take ids ({v!r} is not a text)")
        groups[k] = v.split()

    def expand(spec: str) -> frozenset[str]:
        out: list[str] = []
        for tok in str(spec).split():
            if tok.startswith("@"):
                if tok[1:] not in groups:
                    raise ValueError(f"{path}: unknown group {tok}")
                out += groups[tok[1:]]
            else:
                out.append(tok)
        return frozenset(out)

    cases: list[Case] = []
    for section in ("holdout", "prompts", "late"):
        for entry in data.get(section) or []:
            secs = entry.get("seconds")
            pace = entry.get("pace")
            if not all(isinstance(p, str) for p in entry["parts"]):
                raise ValueError(f"{path}: {entry['prompt']!r}: quote the parts' take ids")
            cases.append(Case(str(entry["prompt"]), tuple(expand(p) for p in entry["parts"]),
                              tuple(float(s) for s in secs) if secs is not None else None,
                              tuple(pace) if pace is not None else None, section))
    for section in ("holdout_lacking", "lacking", "late_lacking"):
        for entry in data.get(section) or []:
            cases.append(Case(str(entry), None, section=section))
    return cases


def judge(case: Case, index: TakeIndex) -> Outcome:
    """Parse ``case.prompt`` against ``index`` and say how it fared (see the module docstring)."""
    holdable = case.parts is not None and all(p & set(index.ids) for p in case.parts)
    try:
        plan = parse_prompt(case.prompt, index)
    except PromptError as e:
        suggested = bool(e.nearest)
        if holdable:
            return Outcome(case, "miss", True, f"refused: {e}", error=e, suggestions=suggested)
        return Outcome(case, "refused" if suggested else "wrong", False,
                       "refused" if suggested else f"refused without suggestions: {e}", error=e, suggestions=suggested)
    if not holdable:
        return Outcome(case, "wrong", False, "answered a prompt the data lacks: " +
                       " | ".join(f"{p.text!r} -> {sorted(set(p.descriptions))}" for p in plan.parts), plan=plan)
    if len(plan.parts) != len(case.parts):
        return Outcome(case, "wrong", True, f"{len(plan.parts)} parts, expected {len(case.parts)}: "
                       + " | ".join(repr(p.text) for p in plan.parts), plan=plan)
    problems = []
    for n, (part, correct) in enumerate(zip(plan.parts, case.parts), start=1):
        matched = set(part.take_ids)
        total = sum(index.takes[k].seconds for k in part.takes)
        good = sum(index.takes[k].seconds for k in part.takes if index.takes[k].id in correct)
        if not matched & correct:
            problems.append(f"part {n} {part.text!r} matched no correct take: {sorted(set(part.descriptions))}")
        elif total > 0 and good / total < MIN_CORRECT_SHARE:
            problems.append(f"part {n} {part.text!r}: only {good / total:.0%} of the matched seconds are correct")
        if case.seconds is not None and abs(part.seconds - case.seconds[n - 1]) > 1e-6:
            problems.append(f"part {n} lasts {part.seconds:g} s, expected {case.seconds[n - 1]:g} s")
        if case.pace is not None and part.pace != case.pace[n - 1]:
            problems.append(f"part {n} pace {part.pace}, expected {case.pace[n - 1]}")
    if problems:
        return Outcome(case, "wrong", True, "; ".join(problems), plan=plan)
    return Outcome(case, "correct", True, "ok", plan=plan)


def evaluate(cases, index: TakeIndex) -> list[Outcome]:
    return [judge(c, index) for c in cases]


def summary(outcomes: list[Outcome]) -> dict:
    """Counts and rates: holdable prompts answered correctly, lacking ones refused with suggestions,
    and prompts answered wrongly (silently wrong) among all."""
    hold = [o for o in outcomes if o.holdable]
    lack = [o for o in outcomes if not o.holdable]
    wrong = [o for o in outcomes if o.status == "wrong"]
    n_ok = sum(o.status == "correct" for o in hold)
    n_ref = sum(o.status == "refused" for o in lack)

    def rate(a: int, b: int) -> float:
        return a / b if b else float("nan")

    return {"holdable": len(hold), "holdable_correct": n_ok, "holdable_correct_rate": rate(n_ok, len(hold)),
            "lacking": len(lack), "lacking_refused": n_ref, "lacking_refused_rate": rate(n_ref, len(lack)),
            "total": len(outcomes), "silently_wrong": len(wrong), "silently_wrong_rate": rate(len(wrong), len(outcomes))}

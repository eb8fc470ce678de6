"""Prompts in words, answered from what the data says: retrieval over the takes' descriptions and tags
(lemmas, a synonym table, stop words), not a language model.

    from motiongen.models import load
    from motiongen.text import TakeIndex, parse_prompt, explain

    index = TakeIndex.from_generator(load("genmm"))     # or TakeIndex.from_tsv("subset.tsv")
    plan = parse_prompt("a character climbs stairs, then waves for 3 s", index, seconds=8)
    print(explain(plan))                                 # how each word was read, which takes matched
    plan.to_dict()                                       # JSON-compatible, for manifests and assets

A prompt the data cannot answer raises :class:`PromptError` (a ValueError) naming every word it cannot
match and the nearest motions the data has. See :mod:`motiongen.text.parse` for how prompts are read.
"""

from motiongen.text.index import Take, TakeIndex
from motiongen.text.parse import PromptError, PromptPart, PromptPlan, WordReading, explain, parse_prompt

__all__ = ["Take", "TakeIndex", "PromptError", "PromptPart", "PromptPlan", "WordReading", "explain", "parse_prompt"]

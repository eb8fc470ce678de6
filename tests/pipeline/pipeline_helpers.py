"""Helpers of the pipeline tests (a module of its own, imported as `tests.pipeline.pipeline_helpers`)."""

from pathlib import Path


def job_dict(model: Path, out: Path, count: int = 6, formats=("glb", "usda"), **group) -> dict:
    g = {"model": str(model), "count": count, "seconds": 1.0, "formats": list(formats), "name": "{model}_{index:04d}"}
    g.update(group)
    return {"output": str(out), "chunk_size": 4, "assets": [g]}

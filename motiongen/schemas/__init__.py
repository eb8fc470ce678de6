"""Pydantic models of job files and manifests, and their checked-in JSON Schemas.

Regenerate the checked-in files with ``python -m motiongen.schemas`` (a test fails when they drift).
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

SCHEMA_FILES = {"job": "job.schema.json", "manifest": "manifest.schema.json", "rig-map": "rig_map.schema.json",
                "review": "review.schema.json"}


def generate(which: str) -> str:
    from motiongen.schemas.job import Job, Manifest
    from motiongen.schemas.review import Review
    from motiongen.schemas.rig_map import RigMap

    model = {"job": Job, "manifest": Manifest, "rig-map": RigMap, "review": Review}[which]
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://motiongen.dev/schemas/{SCHEMA_FILES[which]}"
    return json.dumps(schema, indent=2, sort_keys=True) + "\n"


def schema_text(which: str) -> str:
    """The checked-in schema text."""
    return resources.files("motiongen.schemas").joinpath(SCHEMA_FILES[which]).read_text()


def write_all(folder: str | Path | None = None):
    folder = Path(__file__).parent if folder is None else Path(folder)
    for which, name in SCHEMA_FILES.items():
        (folder / name).write_text(generate(which))

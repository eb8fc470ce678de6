"""Pydantic models of job files and manifests, and their checked-in JSON Schemas.

Regenerate the checked-in files with ``python -m motiongen.schemas`` (a test fails when they drift).
"""

from __future__ import annotations

import importlib
import json
from importlib import resources
from pathlib import Path

# The one table of schemas: name (``motiongen schema NAME``) -> checked-in file, and the module and
# pydantic model it is generated from (imported only when generating).
SCHEMAS = {
    "job": ("job.schema.json", "motiongen.schemas.job", "Job"),
    "manifest": ("manifest.schema.json", "motiongen.schemas.job", "Manifest"),
    "rig-map": ("rig_map.schema.json", "motiongen.schemas.rig_map", "RigMap"),
    "review": ("review.schema.json", "motiongen.schemas.review", "Review"),
}
SCHEMA_FILES = {which: file for which, (file, _, _) in SCHEMAS.items()}


def generate(which: str) -> str:
    _, module, name = SCHEMAS[which]
    model = getattr(importlib.import_module(module), name)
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

"""Reading a YAML or JSON document of the user's (a job, a gallery review, a rig map) into its pydantic
model: the one loader and the one error formatter.

Errors name the file, then each field path with what was wrong (``assets[0].count: Input should be
greater than or equal to 1 (got '-1')``), as one exception of the caller's class.
"""

from __future__ import annotations

import json
from pathlib import Path


def load_file(path, model, *, what: str, error=None, formats: str = "yaml"):
    """``model.model_validate`` of the YAML/JSON file ``path`` (``formats``: "yaml" reads JSON too, being a
    superset; "json" reads JSON only). ``what`` names the document in messages ("job file"); ``error``
    is the exception class raised (default :class:`motiongen.errors.ValidationError`)."""
    from pydantic import ValidationError as PydanticValidationError

    from motiongen.errors import ValidationError

    error = error or ValidationError
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise error(f"{path}: cannot read the {what}: {e.strerror}") from None
    except UnicodeDecodeError:
        raise error(f"{path}: not a UTF-8 text file") from None
    as_json = formats == "json" or path.suffix.lower() == ".json"
    try:
        if as_json:
            data = json.loads(text)
        else:
            import yaml

            data = yaml.safe_load(text)
    except Exception as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise error(f"{path}: not valid {'JSON' if as_json else 'YAML'}: {first}") from None
    if not isinstance(data, dict):
        raise error(f"{path}: a {what} must be a mapping, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except PydanticValidationError as e:
        raise error(f"{path}: invalid {what}:\n" + format_validation_error(e)) from None


def format_validation_error(e) -> str:
    """A pydantic ValidationError as lines ``  field.path[0]: what was wrong (got ...)``."""
    lines = []
    for err in e.errors():
        loc = ".".join(str(x) if not isinstance(x, int) else f"[{x}]" for x in err["loc"]).replace(".[", "[")
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "extra_forbidden":
            msg = "unknown key (not allowed)"
        got = err.get("input")
        got_text = "" if err["type"] in ("missing", "extra_forbidden") else f" (got {str(got)[:60]!r})"
        lines.append(f"  {loc or '(top level)'}: {msg}{got_text}")
    return "\n".join(lines)

"""Small helpers shared by CLI commands: help texts from the registries, errors named by option."""

from __future__ import annotations

import contextlib

from motiongen.mocap.kinds import KINDS
from motiongen.registry import DEFAULT_MODEL, MODELS

MODEL_HELP = (f"{', '.join(repr(m) for m in MODELS)}, 'default' (the shipped default, {DEFAULT_MODEL}) or a checkpoint path.")
KIND_HELP = f"Kind of motion; repeat to mix: {', '.join(KINDS)} (see `motiongen kinds`)."

#: an asset group's fields whose command-line option is not ``--<field with dashes>``
_OPTIONS = {"formats": "--format", "output": "--out", "ik": "--refine/--clean-feet", "kind": "--kind"}


def option_for(field: str) -> str:
    """The command-line option of an asset group's (or job's) field."""
    return _OPTIONS.get(field, "--" + field.replace("_", "-"))


@contextlib.contextmanager
def option_error():
    """Re-raise a bad value of a one-group command (``export``) as a JobError naming its option: a pydantic
    error by its field's location, a :class:`~motiongen.clips.RequestError` by its field."""
    from pydantic import ValidationError as PydanticValidationError

    from motiongen.clips.request import RequestError
    from motiongen.errors import JobError

    try:
        yield
    except PydanticValidationError as e:
        err = e.errors()[0]
        loc = [x for x in err["loc"] if not isinstance(x, int) and x != "assets"]
        raise JobError(f"{option_for(str(loc[0])) if loc else '--out'}: {err['msg'].removeprefix('Value error, ')}") from None
    except RequestError as e:
        raise JobError(f"{option_for(e.field)}: {e.reason}") from None

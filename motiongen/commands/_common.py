"""Small helpers shared by CLI commands: help texts from the registries, errors named by option."""

from __future__ import annotations

import contextlib
import signal

from motiongen.mocap.kinds import KINDS
from motiongen.registry import CHOICE_EXTENSIONS, DEFAULT_MODEL, MODELS

MODEL_HELP = (f"{', '.join(repr(m) for m in MODELS)}, 'default' (the shipped default, {DEFAULT_MODEL}) or a checkpoint path.")
KIND_HELP = f"Kind of motion; repeat to mix: {', '.join(KINDS)} (see `motiongen kinds`)."
FORMAT_HELP = "Asset format; repeat for several: " + ", ".join(f"{c} ({ext})" for c, ext in CHOICE_EXTENSIONS.items()) + "."
PROJECT_HELP = ("Generators that are not example-based: re-make each clip from real motion patches (projection onto the "
                f"{DEFAULT_MODEL} bank); example-based clips are made that way already.")

#: what every interrupted command ends with (stderr), with exit code 130
ABORT_MESSAGE = "Aborted. Complete assets are kept: rerun the same command to resume."


def interrupted_exit_code(signum) -> int:
    """128 + the signal that stopped a batch: 130 for Ctrl-C (SIGINT), 143 for SIGTERM."""
    return 128 + int(signum if signum is not None else signal.SIGTERM)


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

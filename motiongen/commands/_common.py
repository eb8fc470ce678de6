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

PROMPT_HELP = ("What to make, in words: 'a character climbs stairs, then waves for 3 s'. Read against the takes the "
               "model's bank holds (their descriptions and tags; not a language model): each part is made only from the "
               "takes it matched; 4 s per part unless it says 'for N seconds' (with --seconds, the parts share it). A "
               "motion the data lacks is refused, naming the nearest it has.")
EXPLAIN_HELP = "With --prompt: print how the prompt was read and, per part, the takes it matched and why (before the work)."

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


def explain_prompt(group) -> None:
    """Print how a group's prompt was read (``--explain``): the request's :func:`motiongen.text.explain`, or
    a JobError naming ``--explain`` when there is no prompt. Parsed as the job will (same bank, same
    seconds), so what it prints is what is made."""
    import click

    from motiongen.clips.request import build_request
    from motiongen.errors import JobError
    from motiongen.text import explain

    if group.prompt is None:
        raise JobError("--explain: explains how a --prompt was read; give one")
    click.echo(explain(build_request(group).plan))


def load_rig_target(rig, rig_map=None, option: str = "--rig"):
    """``motiongen.clips.rig_target`` for a command's ``--rig``/``--rig-map``: a rig that cannot be loaded or mapped
    raises its own error (same type) with the option named first, so the one-line message says which argument
    (``error: --rig: /x/hero.glb: ...``)."""
    from motiongen.clips import rig_target
    from motiongen.errors import MotiongenError

    try:
        return rig_target(rig, rig_map)
    except MotiongenError as e:
        text = str(e)
        if not text.startswith(option + ":"):
            e.args = (f"{option}: {text}",)
        raise

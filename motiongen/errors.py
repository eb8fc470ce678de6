"""The one exception hierarchy of motiongen.

Every error that a user can cause (bad file, bad job, bad checkpoint, missing optional dependency)
derives from :class:`MotiongenError`. The CLI turns these into a one-line message and exit code 1 in
one place (``motiongen.cli``); anything else is a bug and shows a traceback.
"""

from __future__ import annotations

from pathlib import Path


class MotiongenError(Exception):
    """Base class of every error motiongen raises on purpose."""


class MotionFormatError(MotiongenError):
    """A motion file (ASF, AMC, BVH, positions npz, ...) is malformed.

    ``path`` and ``line`` (1-based, or None when the problem is not on one line) locate the problem;
    the message says what was expected and what was found.
    """

    def __init__(self, message: str, path: str | Path | None = None, line: int | None = None):
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = message
        where = ""
        if self.path is not None:
            where = self.path + (f":{line}" if line is not None else "") + ": "
        elif line is not None:
            where = f"line {line}: "
        super().__init__(where + message)


class ValidationError(MotiongenError, ValueError):
    """A value handed to a motiongen function has the wrong shape, dtype or content."""


class CheckpointError(MotiongenError):
    """A checkpoint file is missing, corrupt, foreign, tampered with or of an unknown version."""


class HookError(MotiongenError):
    """A user hook failed to import, has the wrong signature, or raised while running."""


class JobError(MotiongenError):
    """A job file is invalid; the message names the field path."""


class ExportError(MotiongenError):
    """An asset could not be written (unwritable folder, existing file without overwrite, ...)."""


class IKError(MotiongenError):
    """Inverse kinematics cannot run on the given targets (NaN, degenerate frames, wrong joints)."""


class MissingDependencyError(MotiongenError):
    """An optional dependency needed for the requested feature is not installed."""

    def __init__(self, package: str, feature: str, extra: str | None = None):
        hint = f"pip install 'motiongen[{extra}]'" if extra else f"pip install {package}"
        super().__init__(f"{feature} needs the Python package '{package}', which is not installed; install it with: {hint}")
        self.package = package

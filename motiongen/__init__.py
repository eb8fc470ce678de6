"""motiongen: believable human motion from a learned motion manifold, as UsdSkel, glTF and BVH assets.

The Python API (``generate``, ``export``, ``run``) loads lazily so that ``import motiongen`` stays
cheap and does not import torch or pxr.
"""

from motiongen._version import __version__  # noqa: E402,F401

from motiongen.errors import (  # noqa: E402
    CheckpointError,
    ExportError,
    HookError,
    IKError,
    JobError,
    MissingDependencyError,
    MotionFormatError,
    MotiongenError,
    ValidationError,
)

__all__ = [
    "__version__", "MotiongenError", "MotionFormatError", "CheckpointError", "HookError", "JobError",
    "ExportError", "IKError", "MissingDependencyError", "ValidationError", "generate", "export", "run",
]


def __getattr__(name):
    if name in ("generate", "export", "run"):
        from motiongen import api

        return getattr(api, name)
    raise AttributeError(f"module 'motiongen' has no attribute {name!r}")

"""Hooks: user functions called at named stages of a job.

A hook is declared as ``package.module:function`` or as the name of an entry point in the
``motiongen.hooks`` group, with keyword arguments. Each takes the stage's value as its first argument
and returns the (possibly new) value. **Hooks run the code they name, with your permissions**: run
only job files you trust.

All hooks of a job are imported and signature-checked (``inspect.signature(f).bind(value, **kwargs)``)
before any sampling, so a typo fails in a second, not after an hour of work.
"""

from __future__ import annotations

import contextlib
import importlib
import inspect
import os
import sys
import threading
from dataclasses import dataclass
from importlib import metadata
from typing import Any, Callable

from motiongen.errors import HookError
from motiongen.schemas.job import HOOK_STAGES, Hooks, HookSpec

ENTRY_POINT_GROUP = "motiongen.hooks"


@dataclass
class LoadedHook:
    stage: str
    name: str
    function: Callable
    kwargs: dict[str, Any]
    timeout_s: float | None = None

    def __call__(self, value, *, asset: str = "-"):
        try:
            if self.timeout_s is None:
                result = self.function(value, **self.kwargs)
            else:
                result = _call_with_timeout(self.function, value, self.kwargs, self.timeout_s)
        except HookError:
            raise
        except Exception as e:
            raise HookError(f"hook {self.name!r} at stage {self.stage} failed on asset {asset}: {type(e).__name__}: {e}") from e
        if result is None:
            raise HookError(f"hook {self.name!r} at stage {self.stage} returned None on asset {asset}; a hook must return the value it was given (or a replacement)")
        return result


class _HookTimeout(Exception):
    pass


def _call_with_timeout(function, value, kwargs, timeout_s):
    """Run ``function`` in a daemon thread; raise if it does not return in time (it is abandoned)."""
    box: dict = {}

    def target():
        try:
            box["result"] = function(value, **kwargs)
        except BaseException as e:  # noqa: BLE001 - re-raised in the caller
            box["error"] = e

    t = threading.Thread(target=target, daemon=True)
    t.start()
    t.join(timeout_s)
    if t.is_alive():
        raise _HookTimeout(f"did not return within {timeout_s:g} s (timeout_s)")
    if "error" in box:
        raise box["error"]
    return box["result"]


@contextlib.contextmanager
def _importable_from_here():
    """Hook modules are found like ``python -m`` finds them: in the current folder first (so
    ``examples.hooks:...`` works from a clone without PYTHONPATH), then installed packages."""
    here = os.getcwd()
    added = here not in sys.path
    if added:
        sys.path.insert(0, here)
    try:
        yield
    finally:
        if added and here in sys.path:
            sys.path.remove(here)


def resolve(ref: str) -> Callable:
    """Import ``module:function`` or look up an entry point in the ``motiongen.hooks`` group."""
    if ":" in ref:
        module_name, _, attr = ref.partition(":")
        try:
            with _importable_from_here():
                module = importlib.import_module(module_name)
        except Exception as e:
            raise HookError(f"hook {ref!r}: cannot import module {module_name!r}: {type(e).__name__}: {e}") from None
        obj = module
        for part in attr.split("."):
            try:
                obj = getattr(obj, part)
            except AttributeError:
                raise HookError(f"hook {ref!r}: module {module_name!r} has no attribute {attr!r}") from None
        if not callable(obj):
            raise HookError(f"hook {ref!r} is not callable")
        return obj
    eps = [ep for ep in metadata.entry_points(group=ENTRY_POINT_GROUP) if ep.name == ref]
    if not eps:
        raise HookError(f"hook {ref!r}: not 'module:function' and no entry point of that name in group {ENTRY_POINT_GROUP!r}")
    try:
        return eps[0].load()
    except Exception as e:
        raise HookError(f"hook {ref!r}: entry point failed to load: {type(e).__name__}: {e}") from None


def load_hooks(hooks: Hooks) -> dict[str, list[LoadedHook]]:
    """Import and signature-check every hook; returns stage -> hooks in declaration order."""
    loaded: dict[str, list[LoadedHook]] = {}
    for stage in HOOK_STAGES:
        specs: list[HookSpec] = getattr(hooks, stage)
        out = []
        for i, spec in enumerate(specs):
            fn = resolve(spec.hook)
            try:
                sig = inspect.signature(fn)
                sig.bind(object(), **spec.kwargs)
            except TypeError as e:
                raise HookError(f"hooks.{stage}[{i}] ({spec.hook}): does not accept (value, **{sorted(spec.kwargs)}): {e}") from None
            except ValueError:
                pass  # builtins without a signature: checked when called
            out.append(LoadedHook(stage, spec.hook, fn, dict(spec.kwargs), spec.timeout_s))
        loaded[stage] = out
    return loaded


def run_stage(hooks: dict[str, list[LoadedHook]], stage: str, value, *, asset: str = "-"):
    for h in hooks.get(stage, []):
        value = h(value, asset=asset)
    return value


def document_callback(hooks: dict[str, list[LoadedHook]], asset: str):
    """The exporters' ``on_document`` callable for this asset, or None when no hook is declared."""
    if not hooks.get("on_document"):
        return None
    return lambda doc: run_stage(hooks, "on_document", doc, asset=asset)

"""Config dataclasses shared by the models: dict round trip and ``key=value`` overrides."""

from __future__ import annotations

import dataclasses
import json
import typing
from typing import Any

from motiongen.errors import ValidationError


class ConfigMixin:
    """Mixed into each model's frozen config dataclass (plain values only: int, float, bool, str, tuples)."""

    def to_dict(self) -> dict[str, Any]:
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            out[f.name] = list(v) if isinstance(v, tuple) else v
        return out

    @classmethod
    def from_dict(cls, d: dict[str, Any]):
        if not isinstance(d, dict):
            raise ValidationError(f"{cls.__name__}: config must be a dict, got {type(d).__name__}")
        known = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - set(known))
        if unknown:
            raise ValidationError(f"{cls.__name__}: unknown config keys {unknown}; known: {sorted(known)}")
        hints = typing.get_type_hints(cls)
        return cls(**{k: _coerce(k, v, hints[k]) for k, v in d.items()})

    def replace(self, **changes):
        return self.from_dict({**self.to_dict(), **changes})

    def with_overrides(self, overrides: list[str] | tuple[str, ...]):
        """Apply ``["key=value", ...]``; values parse as JSON (``lr=3e-4``, ``channels=[32,64]``) or fall back to strings."""
        changes = {}
        for item in overrides:
            if "=" not in item:
                raise ValidationError(f"config override {item!r} must look like key=value")
            key, raw = item.split("=", 1)
            key = key.strip()
            try:
                value = json.loads(raw)
            except json.JSONDecodeError:
                value = raw
            changes[key] = value
        return self.replace(**changes)


def _coerce(key: str, value, hint):
    origin = typing.get_origin(hint)
    try:
        if hint is bool:
            if isinstance(value, str):
                if value.lower() in ("1", "true", "yes"):
                    return True
                if value.lower() in ("0", "false", "no"):
                    return False
                raise ValueError(value)
            return bool(value)
        if hint is int:
            if isinstance(value, float) and not value.is_integer():
                raise ValueError(value)
            return int(value)
        if hint is float:
            return float(value)
        if hint is str:
            return str(value)
        if origin is tuple:
            (elem,) = {a for a in typing.get_args(hint) if a is not Ellipsis}
            return tuple(_coerce(key, v, elem) for v in value)
    except (TypeError, ValueError):
        raise ValidationError(f"config key {key!r}: cannot use {value!r} as {getattr(hint, '__name__', hint)}") from None
    return value

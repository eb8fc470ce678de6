"""Torch devices by name (torch is imported when a device is resolved, not with this module)."""

from __future__ import annotations

from motiongen.errors import ValidationError


def resolve_device(device):
    """"auto" -> cuda when available else cpu; anything else as torch understands it (a ``torch.device``)."""
    import torch

    if isinstance(device, torch.device):
        return device
    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        dev = torch.device(device)
    except (RuntimeError, TypeError):
        raise ValidationError(f"device must be 'auto', 'cpu' or 'cuda[:k]', got {device!r}") from None
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise ValidationError("device 'cuda' was requested but torch sees no CUDA device; use --device cpu")
    return dev

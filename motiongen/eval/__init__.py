"""Evaluation: metrics and previews (submodules import their heavy dependencies themselves)."""

"""Small helpers shared by CLI commands."""

from __future__ import annotations

import click

from motiongen.schemas.job import FORMATS


def format_choice():
    return click.Choice(FORMATS, case_sensitive=False)

"""``motiongen schema {job,manifest,rig-map,review}``: print a JSON Schema."""

from __future__ import annotations

import click

from motiongen.schemas import SCHEMA_FILES


@click.command(name="schema")
@click.argument("which", type=click.Choice(list(SCHEMA_FILES)))
def command(which):
    """Print the JSON Schema of job files, of manifest.json, of rig map files or of the gallery's review.json (for editors and validators)."""
    from motiongen.schemas import schema_text

    click.echo(schema_text(which), nl=False)

"""``motiongen schema {job,manifest,rig-map}``: print a JSON Schema."""

from __future__ import annotations

import click


@click.command(name="schema")
@click.argument("which", type=click.Choice(["job", "manifest", "rig-map"]))
def command(which):
    """Print the JSON Schema of job files, of manifest.json or of rig map files (for editors and validators)."""
    from motiongen.schemas import schema_text

    click.echo(schema_text(which), nl=False)

"""``motiongen schema {job,manifest}``: print a JSON Schema."""

from __future__ import annotations

import click


@click.command(name="schema")
@click.argument("which", type=click.Choice(["job", "manifest"]))
def command(which):
    """Print the JSON Schema of job files or of manifest.json (for editors and validators)."""
    from motiongen.schemas import schema_text

    click.echo(schema_text(which), nl=False)

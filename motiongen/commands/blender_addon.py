"""``motiongen blender-addon --out DIR``: the Blender add-on, packaged as a Blender extension zip."""

from __future__ import annotations

from pathlib import Path

import click


@click.command(name="blender-addon")
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), default=Path("."), show_default=True,
              help="Folder to write motiongen-VERSION.zip into.")
@click.option("--command", "motiongen_command", default=None, metavar="CMD",
              help="The motiongen command the add-on runs, as its preferences' default [default: this motiongen].")
def command(out, motiongen_command):
    """Write the Blender add-on (a "motiongen" panel in the 3D view's sidebar) as an extension zip.

    \b
    Install it in Blender 4.2 or later: Edit > Preferences > Get Extensions >
    (menu, top right) Install from Disk..., pick the zip. Then, in the 3D view,
    press N and open the "motiongen" tab: pick a kind (or write a prompt), the
    seconds, seed, count and loop, select your character's armature, Generate.
    Each clip becomes an Action on the armature (retargeted as --rig does);
    with no armature selected the mannequin is added. Blender's Python needs
    nothing installed: the add-on runs this motiongen command (its path is in
    the add-on's preferences).

    \b
    Example:
      motiongen blender-addon --out dist/
    """
    from motiongen.blender.package import build_addon

    path = build_addon(out, command=motiongen_command)
    click.echo(f"wrote {path}: in Blender, Edit > Preferences > Get Extensions > Install from Disk...")

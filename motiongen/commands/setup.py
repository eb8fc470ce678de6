"""``motiongen setup fbx``: the Blender environment motiongen reads and writes FBX with."""

from __future__ import annotations

from pathlib import Path

import click


@click.group(name="setup")
def command():
    """Install what an optional feature runs beside motiongen.

    \b
    Examples:
      motiongen setup fbx            # Blender's bpy in a Python 3.11 venv of its own (FBX in and out)
      motiongen setup fbx --check    # which Python runs Blender, and its version
    """


@command.command(name="fbx")
@click.option("--venv", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="Where to create the environment [default: $MOTIONGEN_HOME/bpy-venv, "
                   "else ~/.local/share/motiongen/bpy-venv]. Elsewhere than the default, point MOTIONGEN_BPY_PYTHON at "
                   "its bin/python.")
@click.option("--python", "python", default=None, metavar="EXE",
              help="The Python 3.11 to make the venv with [default: this Python if it is 3.11, else python3.11 on the PATH].")
@click.option("--check", is_flag=True, help="Only say which Python runs Blender and Blender's version (starts it once).")
def fbx(venv, python, check):
    """Blender's Python module for FBX: a Python 3.11 venv with pip install bpy==5.0.1 (about 350 MB).

    \b
    bpy pins numpy < 2 and motiongen numpy 2, so motiongen runs Blender in a
    subprocess of that venv's Python (found by MOTIONGEN_BPY_PYTHON, else here).
    Blender's own FBX exporter and importer then write and read every FBX.
    """
    from motiongen import blender

    if not check:
        exe = blender.setup_venv(venv, python, echo=click.echo)
        default = venv is None or Path(venv).resolve() == blender.default_venv().resolve()
        if not default:
            click.echo(f"set {blender.ENV_PYTHON}={exe} so that motiongen uses it")
            return
    exe, where = blender.bpy_python("FBX")
    click.echo(f"Blender {blender.version()} runs in {exe} (found by: {where})")

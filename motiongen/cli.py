"""The ``motiongen`` command line: a click group whose subcommands load lazily.

Each subcommand lives in ``motiongen/commands/<name>.py`` as a click command called ``command``;
it is imported only when used, so ``motiongen export --help`` imports neither torch nor pxr.
``MotiongenError`` becomes a one-line message and exit code 1 here, in one place; ``--debug``
shows the traceback instead.
"""

from __future__ import annotations

import importlib
import signal
import sys
import threading

import click

from motiongen._version import __version__
from motiongen.errors import MotiongenError

# name -> one-line help (shown in `motiongen --help` without importing the command's module).
COMMANDS: dict[str, str] = {
    "demo": "Run the end-to-end demo on the shipped default model.",
    "data": "Prepare training data from CMU mocap (prepare, download, info).",
    "train": "Build (genmm) or train (wgan-gp, vrnn) a generator on a prepared dataset.",
    "sample": "Sample joint-position clips from a model; interpolate on the motion manifold.",
    "ik": "Solve joint rotations from a joint-positions file (debugging).",
    "convert": "Convert a mocap file (BVH, ASF/AMC, an animated glTF/USD/FBX character) to USD, glTF, BVH or FBX.",
    "export": "Generate motions and write them as USD, glTF, BVH or FBX assets.",
    "gallery": "Write an offline HTML page that plays every clip of an output folder (review, reject, redo).",
    "kinds": "List the kinds of motion (--kind) with the minutes of data of each.",
    "run": "Run a batch job file (YAML or JSON).",
    "schema": "Print the JSON Schema of job files or manifests.",
    "eval": "Evaluate models against real CMU motion (FID, diversity, foot skating, ...).",
    "preview": "Draw stick-figure previews of any motion source (PNG grid, GIF, MP4).",
    "setup": "Install what an optional feature runs beside motiongen (setup fbx: Blender's bpy, for FBX).",
    "blender-addon": "Write the Blender add-on (a motiongen panel in the 3D view) as an extension zip.",
}


class LazyGroup(click.Group):
    def list_commands(self, ctx):
        return sorted(COMMANDS)

    def get_command(self, ctx, name):
        if name not in COMMANDS:
            return None
        module_name = f"motiongen.commands.{name.replace('-', '_')}"
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as e:
            if e.name == module_name:
                return _unavailable(name)
            raise
        return module.command

    def format_commands(self, ctx, formatter):
        rows = [(name, COMMANDS[name]) for name in self.list_commands(ctx)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


def _unavailable(name: str) -> click.Command:
    @click.command(name=name, help=COMMANDS[name] + " (not available in this build)")
    def stub():
        raise MotiongenError(f"'motiongen {name}' is not available in this build")

    return stub


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="motiongen")
@click.option("--debug", is_flag=True, help="Show full tracebacks for errors.")
@click.pass_context
def cli(ctx, debug):
    """motiongen: believable human motion, generated, as ready-to-use assets.

    \b
    Quick start:
      motiongen export --format usd          8 clips of 4 s from the shipped model
      motiongen export --format glb --count 64 --seed 7 --out clips/
      motiongen convert 02_03.bvh 02_03.usda  any mocap file to USD/glTF/BVH
      motiongen run job.yaml                 a batch job (see `motiongen schema job`)
    """
    ctx.ensure_object(dict)
    ctx.obj["debug"] = debug


def usage_message(e: click.ClickException) -> str:
    """Click's message for a bad command line, with a "did you mean" for a misspelt choice or option."""
    import difflib
    import re

    text = e.format_message()
    choices = None
    param = getattr(e, "param", None)
    if param is not None and isinstance(getattr(param, "type", None), click.Choice):
        choices = list(param.type.choices)
    m = re.search(r"'([^']*)' is not one of", text)
    if choices and m:
        close = difflib.get_close_matches(m.group(1), choices, n=1, cutoff=0.5)
        if close:
            text += f" Did you mean {close[0]!r}?"
    if isinstance(e, click.NoSuchOption) and e.possibilities:
        text = f"no such option {e.option_name!r}; did you mean {sorted(e.possibilities)[0]!r}?"
    ctx = getattr(e, "ctx", None)
    if ctx is not None and isinstance(e, click.UsageError):
        text += f" (see '{ctx.command_path} --help')"
    return text


def main(argv=None):
    """Console entry point: runs the group and turns MotiongenError into a one-line message.

    Every interrupt ends the same way, wherever it lands — in a third-party import, in a library that
    catches KeyboardInterrupt, in a batch (which finishes the asset in flight): the one-line resume hint
    and exit code 130."""
    args = sys.argv[1:] if argv is None else list(argv)
    debug = "--debug" in args
    interrupts: list[int] = []

    def on_interrupt(signum, frame):
        interrupts.append(signum)
        raise KeyboardInterrupt

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, on_interrupt)
    try:
        cli.main(args=args, prog_name="motiongen", standalone_mode=False)
    except SystemExit as e:
        if interrupts or e.code == 130:
            _aborted()
        raise
    except (click.exceptions.Abort, KeyboardInterrupt):
        _aborted()
    except click.ClickException as e:
        # every bad value is one line and exit 1, like motiongen's own errors (click's usage block: --help)
        click.echo(f"error: {usage_message(e)}", err=True)
        sys.exit(1)
    except MotiongenError as e:
        if interrupts:
            _aborted()
        if debug:
            raise
        click.echo(f"error: {e}", err=True)
        sys.exit(1)
    except BaseException:
        if interrupts and not debug:   # an interrupt that surfaced as another error inside someone else's code
            _aborted()
        raise
    if interrupts:   # an interrupt a library swallowed: the command may have cut its work short
        _aborted()
    sys.exit(0)


def _aborted():
    """The one end of an interrupted command: the resume hint and exit code 130 (a further Ctrl-C while it
    exits, or one a library re-raises, is ignored, so nothing replaces this exit by a traceback)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    from motiongen.commands._common import ABORT_MESSAGE

    click.echo(ABORT_MESSAGE, err=True)
    sys.exit(130)


if __name__ == "__main__":
    main()

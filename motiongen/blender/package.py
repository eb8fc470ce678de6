"""The Blender add-on (``motiongen/blender/addon``) as a Blender extension zip (stdlib only)."""

from __future__ import annotations

import shlex
import sys
import zipfile
from pathlib import Path

ADDON = Path(__file__).with_name("addon")
FILES = ("__init__.py", "posing.py")


def default_command() -> str:
    """The command line that runs this motiongen: its console script when it was started as one, else
    ``python -m motiongen.cli`` with this Python."""
    argv0 = Path(sys.argv[0]) if sys.argv and sys.argv[0] else None
    if argv0 is not None and argv0.name == "motiongen" and argv0.is_file():
        return str(argv0.absolute())
    return shlex.join([sys.executable, "-m", "motiongen.cli"])


def build_addon(out: str | Path, *, command: str | None = None) -> Path:
    """Write ``out/motiongen-VERSION.zip``: the extension manifest, the add-on and ``_motiongen_info.py``
    (this motiongen's version, kinds of motion and command, the preferences' default). Same inputs, same bytes."""
    from motiongen._version import __version__
    from motiongen.mocap.kinds import KINDS

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"motiongen-{__version__}.zip"
    info = (f'"""Written by `motiongen blender-addon`."""\n\nVERSION = {__version__!r}\nKINDS = {tuple(KINDS)!r}\n'
            f"COMMAND = {command or default_command()!r}\n")
    manifest = (ADDON / "blender_manifest.toml").read_text().replace("{version}", __version__)
    entries = [("blender_manifest.toml", manifest.encode()), ("_motiongen_info.py", info.encode())]
    entries += [(name, (ADDON / name).read_bytes()) for name in FILES]
    tmp = path.with_suffix(".zip.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            zi = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            zi.external_attr = 0o644 << 16
            zi.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(zi, data)
    tmp.replace(path)
    return path

"""Blender, run beside motiongen: FBX is read and written by Blender's own FBX importer and exporter.

Blender's Python module ``bpy`` (the ``bpy`` wheel on PyPI, Python 3.11 only) pins numpy < 2 and
motiongen pins numpy 2, so the two cannot share one environment. motiongen runs Blender in a
**subprocess of a Python that has bpy** — :mod:`motiongen.blender.worker`, a small server that reads
JSON requests on stdin — and talks to it through files (glb in, FBX out; FBX in, glb and .npy out). The
server is started on the first FBX request of a process and kept for the next ones (about 1 s to start;
each FBX costs a fraction of a second after that), one per process (worker processes of a job each have
their own), and stopped when the process exits.

Which Python (:func:`bpy_python`), first match wins:

1. ``MOTIONGEN_BPY_PYTHON``: the path of a Python executable that can ``import bpy``;
2. the Python running motiongen, when it can import bpy itself;
3. the environment ``motiongen setup fbx`` creates: ``$MOTIONGEN_HOME/bpy-venv`` (default
   ``${XDG_DATA_HOME:-~/.local/share}/motiongen/bpy-venv``), ``pip install bpy==5.0.1`` in a Python 3.11
   venv.

None of them: :class:`BlenderMissing`, one line naming ``motiongen setup fbx``. This package imports
only the standard library (and motiongen's errors).
"""

from __future__ import annotations

import atexit
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

from motiongen.errors import MissingDependencyError, MotiongenError

#: the bpy release motiongen is tested with (``motiongen setup fbx`` installs it)
BPY_VERSION = "5.0.1"
#: the Python bpy wheels are built for
BPY_PYTHON_VERSION = (3, 11)
ENV_PYTHON = "MOTIONGEN_BPY_PYTHON"
WORKER = Path(__file__).with_name("worker.py")
#: seconds one request may take before the server is stopped (a 10-minute clip on a large character
#: takes well under a minute)
REQUEST_TIMEOUT_S = float(os.environ.get("MOTIONGEN_BLENDER_TIMEOUT", "900"))

INSTALL_HINT = (f"run `motiongen setup fbx` (a Python {BPY_PYTHON_VERSION[0]}.{BPY_PYTHON_VERSION[1]} venv with "
                f"pip install bpy=={BPY_VERSION}), or set {ENV_PYTHON} to a Python that has bpy")


class BlenderMissing(MissingDependencyError):
    """No Python with Blender's ``bpy`` was found (the message says how to install one)."""

    def __init__(self, feature: str, detail: str = ""):
        MotiongenError.__init__(self, f"{feature} needs Blender's Python module bpy, which motiongen runs in an environment of "
                                      f"its own{detail}: {INSTALL_HINT}")
        self.package = "bpy"


class BlenderError(MotiongenError):
    """Blender could not do what was asked (the message is one line; ``log`` is the server's output)."""

    def __init__(self, message: str, log: str = ""):
        super().__init__(message)
        self.log = log


def home() -> Path:
    """motiongen's own data folder: ``$MOTIONGEN_HOME``, else ``${XDG_DATA_HOME:-~/.local/share}/motiongen``."""
    if os.environ.get("MOTIONGEN_HOME"):
        return Path(os.environ["MOTIONGEN_HOME"]).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local", "share")
    return Path(base) / "motiongen"


def default_venv() -> Path:
    """Where ``motiongen setup fbx`` puts the bpy environment."""
    return home() / "bpy-venv"


def venv_python(venv: Path) -> Path:
    return venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")


def bpy_python(feature: str = "FBX") -> tuple[str, str]:
    """(the Python executable that runs Blender, where it was found: 'MOTIONGEN_BPY_PYTHON', 'this Python' or
    the venv's path). Raises :class:`BlenderMissing`."""
    given = os.environ.get(ENV_PYTHON)
    if given:
        exe = shutil.which(given) or given
        if not os.path.isfile(exe):
            raise BlenderMissing(feature, f" ({ENV_PYTHON}={given} is not a file)")
        return exe, ENV_PYTHON
    if importlib.util.find_spec("bpy") is not None:
        return sys.executable, "this Python"
    exe = venv_python(default_venv())
    if exe.is_file():
        return str(exe), str(default_venv())
    raise BlenderMissing(feature)


class _Server:
    """One worker.py process and its answer pipe."""

    def __init__(self, python: str, where: str, feature: str):
        self.python, self.where, self.pid_owner = python, where, os.getpid()
        self.user_dir = tempfile.mkdtemp(prefix="motiongen-blender-user-")
        self.log = tempfile.NamedTemporaryFile(prefix="motiongen-blender-", suffix=".log", delete=False)
        read_fd, write_fd = os.pipe()
        env = dict(os.environ)
        env.setdefault("BLENDER_USER_RESOURCES", self.user_dir)   # the user's preferences and add-ons stay out
        try:
            self.proc = subprocess.Popen([python, "-I", str(WORKER), str(write_fd)], stdin=subprocess.PIPE,
                                         stdout=self.log, stderr=subprocess.STDOUT, pass_fds=(write_fd,), env=env,
                                         text=True, bufsize=1)
        except OSError as e:
            os.close(read_fd)
            os.close(write_fd)
            raise BlenderMissing(feature, f" ({where}: {python} cannot run: {e.strerror or e})") from None
        os.close(write_fd)
        self.answers = os.fdopen(read_fd, "r")
        hello = self._read(120.0)
        if hello is None or not hello.get("ok"):
            self.close()
            if hello is not None and hello.get("kind") == "no_bpy":
                raise BlenderMissing(feature, f" ({where}: {python} cannot import bpy)")
            raise BlenderError(f"Blender did not start ({where}: {python}): {self.log_tail()}")
        self.blender = hello.get("blender")

    def _read(self, timeout: float):
        result: list = []

        def read():
            result.append(self.answers.readline())

        t = threading.Thread(target=read, daemon=True)
        t.start()
        t.join(timeout)
        if t.is_alive():
            self.close()
            raise BlenderError(f"Blender did not answer within {timeout:.0f} s (stopped; MOTIONGEN_BLENDER_TIMEOUT raises the limit)")
        line = result[0] if result else ""
        return json.loads(line) if line.strip() else None

    def alive(self) -> bool:
        return self.proc.poll() is None

    def call(self, request: dict, timeout: float) -> dict:
        try:
            self.proc.stdin.write(json.dumps(request) + "\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise BlenderError(f"Blender stopped: {self.log_tail()}") from None
        answer = self._read(timeout)
        if answer is None:
            raise BlenderError(f"Blender stopped while working on {request.get('op')}: {self.log_tail()}")
        return answer

    def log_tail(self, n: int = 300) -> str:
        try:
            text = Path(self.log.name).read_text(errors="replace")
        except OSError:
            return ""
        lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
        return " | ".join(lines[-3:])[-n:]

    def close(self):
        try:
            if self.proc.stdin:
                self.proc.stdin.close()
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
        try:
            self.answers.close()
        except Exception:
            pass
        try:
            self.log.close()
            os.unlink(self.log.name)
        except OSError:
            pass
        shutil.rmtree(self.user_dir, ignore_errors=True)


_LOCK = threading.Lock()
_SERVER: _Server | None = None


def call(op: str, *, feature: str = "FBX", timeout: float | None = None, **args) -> dict:
    """Run one request on this process's Blender server (started on first use); its answer as a dict.

    Raises :class:`BlenderMissing` when no Python with bpy is found, :class:`BlenderError` when Blender
    fails; a request Blender refuses (a file it cannot read) raises :class:`BlenderError` with its one line."""
    global _SERVER
    with _LOCK:
        if _SERVER is None or not _SERVER.alive() or _SERVER.pid_owner != os.getpid():
            python, where = bpy_python(feature)
            _SERVER = _Server(python, where, feature)
        answer = _SERVER.call({"op": op, **args}, REQUEST_TIMEOUT_S if timeout is None else timeout)
    if not answer.get("ok"):
        if answer.get("kind") == "user":
            raise BlenderError(answer["error"])
        raise BlenderError(f"Blender failed on {op}: {answer.get('error')}", answer.get("traceback", ""))
    return answer


def version() -> str:
    """Blender's version string (starts the server)."""
    return call("ping")["blender"]


def stop() -> None:
    """Stop this process's Blender server (the next request starts a new one)."""
    global _SERVER
    with _LOCK:
        if _SERVER is not None and getattr(_SERVER, "pid_owner", None) == os.getpid():
            _SERVER.close()
        _SERVER = None


atexit.register(stop)


def setup_venv(venv: Path | None = None, python: str | None = None, *, echo=print) -> Path:
    """Create (or complete) the bpy environment: a venv of a Python 3.11 at ``venv`` (default
    :func:`default_venv`) with ``pip install bpy==BPY_VERSION``; returns its Python. Idempotent."""
    venv = Path(venv) if venv is not None else default_venv()
    exe = venv_python(venv)
    if exe.is_file() and _has_bpy(exe):
        echo(f"{venv}: bpy is installed")
        return exe
    if not exe.is_file():
        base = python or _find_python311()
        echo(f"creating {venv} with {base}")
        venv.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run([base, "-m", "venv", str(venv)], check=True)
    echo(f"installing bpy=={BPY_VERSION} into {venv} (about 350 MB)")
    subprocess.run([str(exe), "-m", "pip", "install", "-q", f"bpy=={BPY_VERSION}"], check=True)
    if not _has_bpy(exe):
        raise MotiongenError(f"{exe} still cannot import bpy after installing it")
    return exe


def _has_bpy(exe: Path) -> bool:
    return subprocess.run([str(exe), "-I", "-c", "import importlib.util,sys; sys.exit(importlib.util.find_spec('bpy') is None)"],
                          capture_output=True).returncode == 0


def _find_python311() -> str:
    want = "%d.%d" % BPY_PYTHON_VERSION
    if sys.version_info[:2] == BPY_PYTHON_VERSION:
        return sys.executable
    found = shutil.which(f"python{want}")
    if found:
        return found
    raise MotiongenError(f"bpy {BPY_VERSION} needs Python {want}, and no python{want} is on the PATH; install one "
                         "(e.g. apt-get install python3.11) or pass --python")


__all__ = ["BPY_VERSION", "ENV_PYTHON", "BlenderMissing", "BlenderError", "bpy_python", "call", "version", "stop",
           "setup_venv", "default_venv", "home"]

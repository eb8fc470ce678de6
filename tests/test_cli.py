"""The CLI: lazy imports, one-line errors, --help everywhere."""

import subprocess
import sys

import pytest
from click.testing import CliRunner

from motiongen.cli import COMMANDS, cli


def test_export_help_imports_neither_torch_nor_pxr():
    code = ("import sys\nfrom motiongen.cli import cli\n"
            "try:\n    cli.main(['export', '--help'], standalone_mode=False)\nexcept SystemExit:\n    pass\n"
            "bad = [m for m in ('torch', 'pxr', 'pygltflib', 'trimesh') if m in sys.modules]\n"
            "assert not bad, bad\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert "--format" in res.stdout


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_command_has_help(name):
    res = CliRunner().invoke(cli, [name, "--help"])
    assert res.exit_code == 0, res.output
    assert "Usage:" in res.output


def test_errors_are_one_line_with_exit_code_1(tmp_path):
    p = tmp_path / "broken.bvh"
    p.write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 x\n")
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", "convert", str(p), str(tmp_path / "o.glb")],
                         capture_output=True, text=True)
    assert res.returncode == 1
    lines = [line for line in res.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "broken.bvh:4" in lines[0], res.stderr
    assert not (tmp_path / "o.glb").exists()


def _main(args, capsys):
    from motiongen.cli import main

    with pytest.raises(SystemExit) as e:
        main(list(args))
    out, err = capsys.readouterr()
    return e.value.code, [line for line in err.splitlines() if line.strip()]


@pytest.mark.parametrize("args, expect", [
    (["export", "--format", "glbb"], "Did you mean 'glb'?"),
    (["export", "--formatt", "glb"], "did you mean '--format'?"),
    (["export", "--count", "-1"], "'--count'"),
    (["convert"], "Missing argument 'IN'"),
    (["sample", "genmm", "--seconds", "700"], "--seconds: seconds must be at most 600"),
    (["export", "--model", "nosuchmodel", "--count", "1"], "nosuchmodel"),
])
def test_bad_values_are_one_line_exit_1_with_suggestions(capsys, tmp_path, args, expect):
    code, lines = _main(args + (["--out", str(tmp_path / "o")] if args[0] == "export" else []), capsys)
    assert code == 1 and len(lines) == 1 and lines[0].startswith("error: ") and expect in lines[0], lines
    assert not (tmp_path / "o").exists()  # a rejected run leaves no output folder


def test_too_short_clip_fails_before_any_work_naming_the_option(capsys, tmp_path):
    code, lines = _main(["export", "--seconds", "0.01", "--out", str(tmp_path / "o"), "--quiet"], capsys)
    assert code == 1 and lines[0].startswith("error: --seconds:") and not (tmp_path / "o").exists()


def test_ctrl_c_says_how_to_resume(tmp_path):
    import os
    import signal
    import time

    proc = subprocess.Popen([sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--count", "400",
                             "--out", str(tmp_path / "o"), "--quiet"], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and not [p for p in (tmp_path / "o").glob("*.glb") if not p.name.startswith(".")]:
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and "rerun the same command to resume" in err, (proc.returncode, err[-500:])
    assert os.path.isdir(tmp_path / "o")


def test_the_readme_job_runs_from_the_clone_without_pythonpath(tmp_path):
    import os
    from pathlib import Path

    repo = Path(__file__).resolve().parents[1]
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    res = subprocess.run([sys.executable, "-m", "motiongen.cli", "run", "examples/job.yaml", "--check"], cwd=repo, env=env,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert "valid; 7 chunks, 200 assets" in res.stdout
    readme = (repo / "README.md").read_text()
    job = (repo / "examples" / "job.yaml").read_text()
    assert job.split("\n", 1)[1] in readme  # the file is the README's example, verbatim
    assert "../shared" not in readme


def test_cli_choices_are_the_registry():
    from motiongen.commands import convert, export, train
    from motiongen.registry import CHOICES, MODELS
    from motiongen.schemas.job import FORMATS, AssetGroup

    def choices(cmd, name):
        return list(next(p for p in cmd.command.params if p.name == name).type.choices)

    assert choices(export, "formats") == list(CHOICES) == list(FORMATS)
    assert choices(convert, "fmt") == list(CHOICES)
    assert choices(train, "model") == list(MODELS)
    assert AssetGroup.model_json_schema()["properties"]["formats"]["items"]["enum"] == list(CHOICES)

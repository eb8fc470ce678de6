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

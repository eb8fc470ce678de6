"""The gallery writer: what lands in the folder, without a browser (the page itself: test_gallery_browser)."""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from motiongen.errors import ValidationError
from motiongen.exporters.readback import read_asset
from motiongen.gallery import write_gallery
from motiongen.gallery.build import GALLERY_FOLDER, STATIC_FILES, read_data

from tests.gallery.conftest import MARKUP_NAME, MARKUP_NOTE

ROOT = Path(__file__).resolve().parents[2]


def script_json(path: Path, call: str):
    """The JSON argument(s) of a gallery script 'Call(...);'."""
    text = path.read_text()
    assert text.startswith(call + "(") and text.endswith(");\n"), text[:80]
    return json.loads("[" + text[len(call) + 1:-3] + "]")


def tiles_of(out: Path) -> list[dict]:
    return read_data(out)["tiles"]


def test_every_clip_is_a_tile_that_plays_its_own_file(batch):
    result = write_gallery(batch)
    assert result.page == batch / "index.html" and result.page.is_file()
    assert result.tiles == 7 and result.payloads_written == 7 and not result.problems
    for name in STATIC_FILES:
        assert (batch / GALLERY_FOLDER / name).is_file()
    tiles = tiles_of(batch)
    assert [t["group"] for t in tiles] == ["walks"] * 4 + ["runs"] * 2 + ["odd"]
    assert [t["seed"] for t in tiles] == [40, 41, 42, 43, 60, 61, 80]
    walk = tiles[0]
    assert walk["kinds"] == ["walk"] and walk["kind_requested"] and walk["model"] == "genmm"
    assert walk["play_format"] == "glb" and walk["frames"] == 60 and walk["seconds"] == 2.0
    assert walk["ik_max_mm"] > 0 and walk["skating"] is not None
    # a glb tile's payload is the exported file's own bytes
    key, payload = script_json(batch / GALLERY_FOLDER / walk["payload"], "MotiongenGallery.receive")
    assert key == walk["key"] and payload["type"] == "glb"
    assert base64.b64decode(payload["data"]) == (batch / walk["files"][0]["path"]).read_bytes()


def test_usd_and_bvh_clips_travel_as_their_read_back_joint_positions(batch):
    write_gallery(batch)
    run = tiles_of(batch)[4]
    assert run["kinds"] == ["run"] and [f["format"] for f in run["files"]] == ["usda", "bvh"]
    assert run["play_format"] == "usda"   # USD before BVH when a clip has no glb
    _, payload = script_json(batch / GALLERY_FOLDER / run["payload"], "MotiongenGallery.receive")
    assert payload["type"] == "positions"
    positions = np.frombuffer(base64.b64decode(payload["data"]), dtype="<f4").reshape(payload["frames"], payload["joints"], 3)
    back = read_asset(batch / run["files"][0]["path"])
    assert payload["names"] == list(back.names) and payload["parents"] == [int(p) for p in back.parents]
    np.testing.assert_allclose(positions, back.positions, atol=1e-6)


def test_text_from_the_manifest_stays_text(batch):
    write_gallery(batch)
    odd = tiles_of(batch)[6]
    assert odd["name"] == MARKUP_NAME.format(index=0)
    assert ["reviewer_note", MARKUP_NOTE] in odd["extra"]
    for path in (batch / GALLERY_FOLDER).rglob("*.js"):
        if path.name not in ("three.bundle.js", "gallery.js"):
            assert "<" not in path.read_text(), path   # JSON in scripts: '<' escaped, so no '</script>' ever
    page = (batch / "index.html").read_text()
    assert "onerror" not in page and "Content-Security-Policy" in page and "default-src 'none'" in page
    # the page and the viewer load nothing from outside the folder
    for text in (page, (batch / GALLERY_FOLDER / "gallery.js").read_text()):
        assert "http://" not in text and "https://" not in text


def test_rewriting_keeps_unchanged_clips_and_drops_gone_ones(batch):
    write_gallery(batch)
    again = write_gallery(batch)
    assert again.payloads_written == 0 and again.payloads_kept == 7
    # a clip leaves the manifest: its script goes too
    manifest = batch / "manifest.json"
    data = json.loads(manifest.read_text())
    data["assets"] = [r for r in data["assets"] if r["group"] != "odd"]
    manifest.write_text(json.dumps(data))
    third = write_gallery(batch)
    assert third.tiles == 6 and len(list((batch / GALLERY_FOLDER / "assets").glob("*.js"))) == 6


def test_a_file_changed_after_its_record_is_named_and_left_out(batch):
    data = json.loads((batch / "manifest.json").read_text())
    first = data["assets"][0]["path"]
    blob = bytearray((batch / first).read_bytes())
    blob[-1] ^= 0xFF   # same size, other bytes
    (batch / first).write_bytes(bytes(blob))
    result = write_gallery(batch)
    assert len(result.problems) == 1 and first in result.problems[0] and "differs from its manifest record" in result.problems[0]
    tiles = tiles_of(batch)
    assert "payload" not in tiles[0] and "differs" in tiles[0]["error"]


def test_a_folder_without_a_manifest_is_a_clear_error(tmp_path):
    with pytest.raises(ValidationError, match="no manifest.json"):
        write_gallery(tmp_path)
    with pytest.raises(ValidationError, match="no such folder"):
        write_gallery(tmp_path / "missing")


def test_the_cli_writes_the_page(batch):
    from click.testing import CliRunner

    from motiongen.cli import cli

    res = CliRunner().invoke(cli, ["gallery", str(batch), "--quiet", "--title", "review <1>"])
    assert res.exit_code == 0, res.output
    assert "7 clips" in res.output
    assert read_data(batch)["title"] == "review <1>"


def test_the_shipped_viewer_bundle_is_the_pinned_three_js(tmp_path):
    """motiongen/gallery/static/three.bundle.js is what `npm run build:gallery` makes from the pinned
    three.js (package.json); rebuilding it gives the same bytes."""
    esbuild = ROOT / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists() or shutil.which("node") is None:
        pytest.skip("node_modules not installed (make test installs them)")
    three = json.loads((ROOT / "node_modules" / "three" / "package.json").read_text())
    assert three["version"] == json.loads((ROOT / "package.json").read_text())["devDependencies"]["three"]
    out = tmp_path / "bundle.js"
    script = json.loads((ROOT / "package.json").read_text())["scripts"]["build:gallery"]
    args = script.split()[1:]
    args = [a if not a.startswith("--outfile=") else f"--outfile={out}" for a in args]
    subprocess.run([str(esbuild), *args], cwd=ROOT, check=True, capture_output=True)
    assert out.read_bytes() == (ROOT / "motiongen" / "gallery" / "static" / "three.bundle.js").read_bytes()


def test_the_viewer_uses_only_what_the_bundle_exports():
    """gallery.js reaches three.js through MotiongenThree.THREE, which holds only what
    tools/gallery-vendor.js names (so esbuild can leave the rest out): every THREE.X it uses is there."""
    import re

    used = set(re.findall(r"THREE\.([A-Za-z0-9_]+)", (ROOT / "motiongen" / "gallery" / "static" / "gallery.js").read_text()))
    entry = (ROOT / "tools" / "gallery-vendor.js").read_text()
    exported = set(re.findall(r"\b([A-Za-z0-9_]+)\b", entry[entry.index("const THREE = {"):entry.index("};")]))
    assert used and used <= exported, sorted(used - exported)


def test_two_runs_into_one_folder_keep_their_clips_apart(tmp_path):
    """Clips of two exports into one folder can share group, index and seed (a walk and a run, both
    clip 0 with seed 7): each is its own tile, with its own files."""
    import motiongen

    out = tmp_path / "out"
    for kind in ("walk", "run"):
        motiongen.run({"output": str(out), "assets": [{"kind": kind, "count": 1, "seconds": 1, "seed": 7,
                                                       "formats": ["glb", "bvh"], "name": kind + "/{seed}"}]})
    write_gallery(out)
    tiles = tiles_of(out)
    assert [t["kinds"] for t in tiles] == [["walk"], ["run"]] or [t["kinds"] for t in tiles] == [["run"], ["walk"]]
    assert sorted(f["path"] for t in tiles for f in t["files"]) == ["run/7.bvh", "run/7.glb", "walk/7.bvh", "walk/7.glb"]
    assert all({f["path"].split("/")[0] for f in t["files"]} == set(t["kinds"]) for t in tiles)

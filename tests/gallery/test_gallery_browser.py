"""The gallery page in a real headless Chromium (Debian's package; `make test` installs it), driven by
playwright-core (npm, no browser download) through tests/gallery/drive.mjs."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from motiongen.gallery import write_gallery
from motiongen.gallery.build import read_data

from tests.gallery.conftest import MARKUP_NAME

ROOT = Path(__file__).resolve().parents[2]
DRIVER = ROOT / "tests" / "gallery" / "drive.mjs"
CHROMIUM = Path("/usr/bin/chromium")


def drive(options: dict, timeout: float = 180) -> dict:
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium is not installed (make test installs it: apt-get install chromium)")
    if not (ROOT / "node_modules" / "playwright-core").is_dir() or shutil.which("node") is None:
        pytest.skip("node_modules not installed (make test installs them)")
    proc = subprocess.run(["node", str(DRIVER), json.dumps(options)], cwd=ROOT, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert "driver_error" not in result, result["driver_error"]
    return result


@pytest.fixture(scope="module")
def page(batch_template, tmp_path_factory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("gallery-page") / "out"
    shutil.copytree(batch_template, out)
    write_gallery(out)
    tiles = read_data(out)["tiles"]
    result = drive({"page": str(out / "index.html"), "mode": "check", "width": 1400, "height": 900,
                    "joints": {"id": 1, "times": [0.0, 0.5, 1.0, 59 / 30]},
                    "filters": [{"id": "kind", "value": "run"}, {"id": "group", "value": "walks"},
                                {"id": "max-ik", "value": "0"}, {"id": "search", "value": "41"},
                                {"id": "kind", "value": "walk"}, {"id": "model", "value": "genmm", "keep": True},
                                {"id": "sort", "value": "seed"}],
                    "reject": 2, "viewer": 0})
    return out, {"tiles": tiles, **result}


def test_the_page_loads_without_errors_and_from_nowhere_else(page):
    _, r = page
    assert r["console_errors"] == [] and r["page_errors"] == [] and r["status"]["errors"] == []
    assert r["outside_requests"] == []
    assert r["status"]["tiles"] == 7 and r["status"]["visible"] == 7 and r["status"]["drawnVisible"] == 7


def test_every_tile_plays(page):
    _, r = page
    first = {s["id"]: s for s in r["first"]}
    second = {s["id"]: s for s in r["second"]}
    assert sorted(first) == list(range(7))
    for i in range(7):
        assert first[i]["canvas"] and second[i]["canvas"]
        assert first[i]["nonblank"] > 1000 and second[i]["nonblank"] > 1000, (i, first[i], second[i])   # not blank
        # the character itself (bright neutral-grey pixels; the floor is dark and bluish) is there...
        assert first[i]["figure"] > 300 and second[i]["figure"] > 300, (i, first[i], second[i])
        # ...and moved: its pixels are elsewhere 0.5 s later (the clip is playing, not just the camera)
        assert first[i]["figureHash"] != second[i]["figureHash"], i


def test_three_js_joint_positions_agree_with_the_tools_fk(page):
    import motiongen
    from motiongen.core import kinematics

    _, r = page
    motion = motiongen.generate(count=4, seconds=2, seed=40, kind="walk")[1]   # tile 1: walks, clip 1
    fk = kinematics.positions(motion)
    for t, got in zip([0.0, 0.5, 1.0, 59 / 30], r["joints"]):
        assert got["names"] == list(motion.skeleton.names)
        err = np.abs(np.array(got["positions"]) - fk[round(t * 30)]).max()
        assert err < 1e-4, (t, err)


def test_filters_change_the_visible_tiles(page):
    _, r = page
    shown = [f["shown"] for f in r["filters"]]
    assert shown[0] == [4, 5]                      # kind run
    assert shown[1] == [0, 1, 2, 3]                # group walks
    assert shown[2] == []                          # IK max <= 0 mm: no clip is that exact
    assert shown[3] == [1]                         # search: seed 41
    assert shown[4] == [0, 1, 2, 3] and shown[5] == [0, 1, 2, 3]   # kind walk, and model genmm with it
    assert r["status_end"]["shown"] == 7           # every filter cleared: all seven again


def test_markup_in_names_and_metadata_is_shown_as_text(page):
    _, r = page
    assert r["tile_names"][6] == MARKUP_NAME.format(index=0)
    # every tile's info line starts with its seed, and the seed is inside the tile (long kinds are what gets cut)
    assert r["tile_lines"] and all(text.startswith("seed ") and fits for text, fits in r["tile_lines"]), r["tile_lines"]
    assert r["injected"] is False
    assert r["script_tags"] == ["gallery/three.bundle.js", "gallery/gallery.js", "gallery/data.js"]
    info = dict(r["viewer_info"])
    assert info["group"] == "walks" and info["seed"] == "40"


def test_a_rejected_tile_lands_in_the_downloaded_review(page):
    out, r = page
    assert r["download_name"] == "review.json"
    review = r["review"]
    assert review["format"] == "motiongen-review" and review["job_sha256"]
    assert [(c["group"], c["index"], c["seed"]) for c in review["rejected"]] == [("walks", 2, 42)]
    from motiongen.schemas.review import Review

    Review.model_validate(review)   # what --redo reads


def test_the_large_view_plays_pauses_and_scrubs(page):
    _, r = page
    a, b, c = r["viewer_a"], r["viewer_b"], r["viewer_c"]
    assert a["differs"] > 100
    assert b["time"].startswith("1.50 / 1.97 s")
    assert b["hash"] == c["hash"] and b["time"] == c["time"]    # paused: the picture holds
    assert a["hash"] != b["hash"]
    assert r["viewer_closed"] is True


def test_the_page_works_from_a_static_server_too(page):
    """The same folder served over http (python's http.server): it plays, with every request staying
    on that server."""
    import functools
    import http.server
    import threading

    out, _ = page
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(out))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        r = drive({"url": f"http://127.0.0.1:{server.server_address[1]}/index.html", "mode": "check", "width": 1400, "height": 900})
    finally:
        server.shutdown()
    assert r["console_errors"] == [] and r["page_errors"] == [] and r["outside_requests"] == []
    assert r["status"]["drawnVisible"] == 7
    assert all(a["figure"] > 300 and a["figureHash"] != b["figureHash"] for a, b in zip(r["first"], r["second"]))


def test_a_tile_with_nothing_to_play_says_why(batch):
    """A clip whose file changed after its record, and one whose file is gone: their tiles say so, as
    text, and the others still play."""
    data = json.loads((batch / "manifest.json").read_text())
    first, second = data["assets"][0]["path"], data["assets"][1]["path"]
    blob = bytearray((batch / first).read_bytes())
    blob[-1] ^= 0xFF
    (batch / first).write_bytes(bytes(blob))
    (batch / second).unlink()
    write_gallery(batch)
    r = drive({"page": str(batch / "index.html"), "mode": "check", "width": 1400, "height": 900})
    errors = dict(r["tile_errors"])
    assert sorted(errors) == [0, 1]
    assert "differs from its manifest record" in errors[0] and "no file of this clip" in errors[1]
    playing = {s["id"]: s for s in r["first"]}
    assert all(playing[i]["figure"] > 300 for i in range(2, 7))
    assert all(playing[i]["figure"] == 0 for i in (0, 1))   # nothing drawn where there is nothing to play

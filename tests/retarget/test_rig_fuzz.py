"""Hostile rigs (issue 22, item 6): a rig is untrusted input like a mocap file. Truncated or foreign
files, cycles, 100,000-deep hierarchies, a million joints, NaN or singular matrices, accessors past their
buffers, files outside the rig's folder: each is refused in one line naming the file, quickly, with
nothing written; a seeded fuzzer checks the same of mutants of small valid rigs (the long run:
benchmarks/rig_fuzz.py)."""

from __future__ import annotations

import json
import re
import struct
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from benchmarks import rig_fuzz as rf
from motiongen.errors import MotionFormatError, MotiongenError
from motiongen.retarget import load_rig, map_joints, retarget
from tests.retarget import rigs

ROOT = Path(__file__).resolve().parents[2]

#: failures the fuzzer finds whose cause is outside the rig loaders (see the xfail tests at the end)
KNOWN_OUTSIDE = rf.KNOWN_OUTSIDE


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    return rf.seed_rigs(tmp_path_factory.mktemp("seeds"))


@pytest.fixture(scope="module")
def motion():
    return rf.test_motion()


def refused(path: Path, match: str, seconds: float = 5.0) -> MotionFormatError:
    """load_rig(path) raises a one-line MotionFormatError naming the file once, matching ``match``, in time."""
    t0 = time.perf_counter()
    with pytest.raises(MotionFormatError) as info:
        load_rig(path)
    dt = time.perf_counter() - t0
    text = str(info.value)
    assert "\n" not in text, text
    assert re.match(re.escape(str(path)) + r"(:\d+)?: ", text) and text.count(str(path)) == 1, text
    assert info.value.path == str(path)
    assert re.search(match, text), text
    assert dt < seconds, f"{dt:.1f} s: {text}"
    return info.value


def glb(seeds, edit=None, blob_edit=None) -> bytes:
    doc, blob = rf.split_glb(seeds["gltf"])
    if edit:
        edit(doc)
    if blob_edit:
        blob = blob_edit(doc, blob)
    return rf.join_glb(doc, blob)


def write(tmp_path: Path, name: str, data: bytes | str) -> Path:
    p = tmp_path / name
    p.write_bytes(data.encode() if isinstance(data, str) else data)
    return p


# ---- glTF ------------------------------------------------------------------------------------------

def test_truncated_and_foreign_glb(seeds, tmp_path):
    data = seeds["gltf"]
    refused(write(tmp_path, "half.glb", data[:len(data) // 2]), r"declares \d+ bytes but the file has \d+ \(truncated")
    cut = bytearray(data[:len(data) - 100])
    cut[8:12] = struct.pack("<I", len(cut))   # the header agrees with the cut: the binary chunk is short
    refused(write(tmp_path, "cut.glb", bytes(cut)), "chunk 1 of the .glb declares .* past the end")
    refused(write(tmp_path, "empty.glb", b""), "truncated .glb: 0 bytes")
    refused(write(tmp_path, "png.glb", b"\x89PNG\r\n\x1a\n" + bytes(100)), "not a binary glTF")
    refused(write(tmp_path, "usd.gltf", seeds["usd"]), "JSON is malformed")
    refused(write(tmp_path, "list.gltf", "[1, 2]"), "must be an object")
    refused(write(tmp_path, "v1.gltf", '{"asset": {"version": "1.0"}}'), "only glTF 2.x")
    refused(write(tmp_path, "deep.gltf", "[" * 100_000 + "]" * 100_000), "malformed")


def test_accessors_and_views_past_their_buffers(seeds, tmp_path):
    def ibm_count(doc):
        doc["accessors"][doc["skins"][0]["inverseBindMatrices"]]["count"] += 10

    refused(write(tmp_path, "ibm.glb", glb(seeds, ibm_count)), r"accessors\[4\]: .* claims more data than its buffer holds")

    def view_long(doc):
        doc["bufferViews"][2]["byteLength"] += 10**6

    refused(write(tmp_path, "view.glb", glb(seeds, view_long)), r"bufferViews\[2\]: bytes .* run past the end of buffer 0")

    def buffer_long(doc):
        doc["buffers"][0]["byteLength"] += 4096

    refused(write(tmp_path, "buffer.glb", glb(seeds, buffer_long)), r"buffers\[0\]: byteLength is \d+ but .* holds \d+ bytes \(truncated")

    def misaligned(doc):
        doc["accessors"][0]["byteOffset"] = 2

    refused(write(tmp_path, "align.glb", glb(seeds, misaligned)), "not a multiple of its component size 4")

    def ibm_type(doc):
        doc["accessors"][doc["skins"][0]["inverseBindMatrices"]]["componentType"] = 5123

    refused(write(tmp_path, "ibmtype.glb", glb(seeds, ibm_type)), "inverse bind matrices must be MAT4 float")

    def joints_type(doc):
        doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"]]["type"] = "VEC3"

    refused(write(tmp_path, "jtype.glb", glb(seeds, joints_type)), "JOINTS_0 must be VEC4 unsigned byte or short")


def test_hierarchy_cycles_second_parents_depth_and_size(seeds, tmp_path):
    def cycle(doc):
        hips = doc["skins"][0]["joints"][0]
        leaf = next(j for j in doc["skins"][0]["joints"] if not doc["nodes"][j].get("children"))
        doc["nodes"][leaf]["children"] = [hips]
        doc["nodes"][0]["children"].remove(hips)

    refused(write(tmp_path, "cycle.glb", glb(seeds, cycle)), "the hierarchy has a cycle through node")

    def two_parents(doc):
        doc["nodes"][0]["children"].append(doc["skins"][0]["joints"][5])

    refused(write(tmp_path, "parents.glb", glb(seeds, two_parents)), "already a child of node .* one parent")

    def self_child(doc):
        doc["nodes"][3].setdefault("children", []).append(3)

    refused(write(tmp_path, "self.glb", glb(seeds, self_child)), "cannot be its own child")

    def chain(depth, in_skin):
        def edit(doc):
            first = len(doc["nodes"])
            doc["nodes"].extend({"name": f"d{i}", "children": [first + i + 1]} for i in range(depth))
            doc["nodes"][-1]["children"] = []
            doc["nodes"][doc["skins"][0]["joints"][-1]]["children"] = [first]
            if in_skin:
                doc["skins"][0]["joints"].extend(range(first, first + depth))
        return edit

    refused(write(tmp_path, "deep100k.glb", glb(seeds, chain(100_000, True))), "nodes: 100,0.. entries; a rig may have at most 100,000")
    refused(write(tmp_path, "deep600.glb", glb(seeds, chain(600, False))), r"hierarchy is \d+ deep at node \d+; a rig may be at most 512")

    def many(k):
        def edit(doc):
            first = len(doc["nodes"])
            doc["nodes"].extend({"name": f"x{i}"} for i in range(k))
            doc["nodes"][0]["children"].extend(range(first, first + k))
            doc["skins"][0]["joints"].extend(range(first, first + k))
        return edit

    refused(write(tmp_path, "million.glb", glb(seeds, many(1_000_000))), "nodes: 1,000,0.. entries", seconds=15.0)
    refused(write(tmp_path, "10001.glb", glb(seeds, many(10_001))), r"skins\[0\].joints: 10,0.. joints; a rig may have at most 10,000")

    def forest(doc):
        doc["skins"][0].pop("inverseBindMatrices")
        doc["skins"][0]["joints"].append(len(doc["nodes"]))
        doc["nodes"].append({"name": "floating"})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)

    refused(write(tmp_path, "forest.glb", glb(seeds, forest)), "the skin's joints form 2 trees")

    def index(doc):
        doc["nodes"][2].setdefault("children", []).append(10**6)

    refused(write(tmp_path, "index.glb", glb(seeds, index)), r"nodes\[2\].children\[.\]: nodes index 1000000 does not exist")


def test_bad_numbers_and_matrices(seeds, tmp_path):
    def trs(key, value):
        def edit(doc):
            doc["nodes"][doc["skins"][0]["joints"][3]][key] = value
        return edit

    # NaN in a node used to end in "cannot normalize a zero-length or non-finite quaternion", without the file
    refused(write(tmp_path, "nan.glb", glb(seeds, trs("translation", [float("nan"), 0, 0]))), "NaN is not a JSON number")
    p = write(tmp_path, "inf.gltf", json.dumps(rf.split_glb(seeds["gltf"])[0]).replace('"translation":', '"translation": [1e999, 0, 0], "x":', 1))
    refused(p, "overflows")
    refused(write(tmp_path, "rot0.glb", glb(seeds, trs("rotation", [0, 0, 0, 0]))), "expected a unit quaternion")
    refused(write(tmp_path, "scale0.glb", glb(seeds, trs("scale", [0, 0, 0]))), "rest world transform is singular")
    refused(write(tmp_path, "huge.glb", glb(seeds, trs("translation", [1e30, 0, 0]))), r"a value beyond ±1e\+09")
    refused(write(tmp_path, "short.glb", glb(seeds, trs("translation", [1, 2]))), "expected an array of 3 numbers")
    shear = [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    refused(write(tmp_path, "shear.glb", glb(seeds, lambda d: d["nodes"][5].update({"matrix": shear}) or
                                              [d["nodes"][5].pop(k, None) for k in ("translation", "rotation", "scale")])), "shears")

    def ibm(value):
        def edit(doc, blob):
            acc = doc["accessors"][doc["skins"][0]["inverseBindMatrices"]]
            start = doc["bufferViews"][acc["bufferView"]]["byteOffset"] + 16 * 4 * 2
            return blob[:start] + np.asarray(value, np.float32).tobytes() + blob[start + 64:]
        return edit

    refused(write(tmp_path, "ibm0.glb", glb(seeds, blob_edit=ibm(np.zeros(16)))), r"skins\[0\].inverseBindMatrices: .* joint 2 .* is not affine")
    refused(write(tmp_path, "ibms.glb", glb(seeds, blob_edit=ibm(np.diag([1, 1, 0, 1]).ravel()))), "joint 2 .* is singular")
    refused(write(tmp_path, "ibmnan.glb", glb(seeds, blob_edit=ibm(np.full(16, np.nan)))), "joint 2 .* is not finite")


def test_external_files_must_stay_in_the_rigs_folder(seeds, tmp_path):
    d = tmp_path / "rig"
    d.mkdir()
    doc, blob = rf.split_glb(seeds["gltf"])
    (tmp_path / "outside.bin").write_bytes(blob)
    (d / "body.bin").write_bytes(blob)
    (d / "link.bin").symlink_to(tmp_path / "outside.bin")
    for uri, match in [("../outside.bin", "points outside the file's folder"), ("/etc/passwd", "not a path relative"),
                       ("file:///etc/passwd", "not a path relative"), ("http://example.com/a.bin", "not a path relative"),
                       ("link.bin", "points outside"), ("sub/../../outside.bin", "points outside"), ("missing.bin", "is not a file")]:
        doc["buffers"][0]["uri"] = uri
        refused(write(d, "ext.gltf", json.dumps(doc)), r"buffers\[0\].uri: .*" + match)
    doc["buffers"][0]["uri"] = "body.bin"
    rig = load_rig(write(d, "ext.gltf", json.dumps(doc)))   # inside the folder: fine
    assert rig.num_joints == 24 and rig.doc.buffers[0].uri is None and rig.doc.binary_blob() == blob
    doc["images"] = [{"uri": "../outside.bin"}]
    refused(write(d, "img.gltf", json.dumps(doc)), r"images\[0\].uri: .* points outside")
    doc["images"] = [{"uri": "body.bin"}]
    refused(write(d, "img.gltf", json.dumps(doc)), r"images\[0\]: is not a PNG, JPEG")


def test_compressed_and_odd_documents(seeds, tmp_path):
    def require(name):
        return lambda d: d.update({"extensionsUsed": [name], "extensionsRequired": [name]})

    refused(write(tmp_path, "draco.glb", glb(seeds, require("KHR_draco_mesh_compression"))), "Draco-compressed .* decompress it first")
    refused(write(tmp_path, "meshopt.glb", glb(seeds, require("EXT_meshopt_compression"))), "meshopt-compressed")
    refused(write(tmp_path, "noskin.glb", glb(seeds, lambda d: d.pop("skins") and [n.pop("skin", None) for n in d["nodes"]])),
            "no skin")
    refused(write(tmp_path, "dupname.glb", glb(seeds, lambda d: d["nodes"][3].update(name=d["nodes"][2]["name"]))),
            "joint name .* repeats")
    refused(write(tmp_path, "newline.glb", glb(seeds, lambda d: d["nodes"][3].update(name="a\nb"))), "control characters")
    refused(write(tmp_path, "type.glb", glb(seeds, lambda d: d["accessors"][0].update(count="9"))), r"accessors\[0\].count: expected an integer")


def test_joints_given_by_matrices_and_several_buffers_load_and_write(seeds, tmp_path, motion):
    """Two documents a strict loader must still take: joints given as matrices (turned into TRS, since
    animated nodes may not have one) and a .gltf whose data is split over two external buffers (merged
    into one blob, as the writers need)."""
    from motiongen.exporters import export
    from motiongen.exporters.readback import read_gltf
    from motiongen.retarget.rig import trs_matrix

    doc, blob = rf.split_glb(seeds["gltf"])
    for j in doc["skins"][0]["joints"]:
        n = doc["nodes"][j]
        m = trs_matrix(np.array(n.pop("translation")), np.array(n.pop("rotation")), np.ones(3))
        n["matrix"] = m.T.reshape(-1).tolist()
    cut = doc["bufferViews"][2]["byteOffset"]
    (tmp_path / "a.bin").write_bytes(blob[:cut])
    (tmp_path / "b b.bin").write_bytes(blob[cut:])
    doc["buffers"] = [{"uri": "a.bin", "byteLength": cut}, {"uri": "b%20b.bin", "byteLength": len(blob) - cut}]
    for v in doc["bufferViews"][2:]:
        v["buffer"], v["byteOffset"] = 1, v["byteOffset"] - cut
    rig = load_rig(write(tmp_path, "split.gltf", json.dumps(doc)))
    plain = load_rig(write(tmp_path, "plain.glb", seeds["gltf"]))
    np.testing.assert_allclose(rig.rest_world(), plain.rest_world(), atol=1e-9)
    assert all(rig.doc.nodes[j].matrix is None for j in rig.joint_nodes)
    out = export(retarget(motion, rig, map_joints(rig)), tmp_path / "out.glb")
    ref = export(retarget(motion, plain, map_joints(plain)), tmp_path / "ref.glb")
    np.testing.assert_allclose(read_gltf(out).positions, read_gltf(ref).positions, atol=1e-5)


def test_the_fast_document_equals_pygltflibs(seeds, tmp_path):
    import pygltflib

    from motiongen.retarget.rig import gltf_document

    for data in (seeds["gltf"], glb(seeds, lambda d: d["nodes"][1].update(extras={"a": 1}, bogus=3))):
        doc = rf.split_glb(data)[0]
        assert gltf_document(doc).gltf_to_json() == pygltflib.GLTF2.from_json(json.dumps(doc), infer_missing=True).gltf_to_json()


def test_a_65_joint_glb_loads_fast(tmp_path):
    names = rigs.build(rigs.MIXAMO)[0]
    extra = [(f"mixamorig:Finger{i}", "mixamorig:LeftHand", (0.01 * i, 0.0, 0.0)) for i in range(65 - len(names))]
    path = rigs.write_gltf(rigs.RigSpec(**{**rigs.MIXAMO.__dict__, "extra": rigs.MIXAMO.extra + extra}), tmp_path / "big.glb")
    load_rig(path)   # the imports (pygltflib) out of the timing
    t0 = time.perf_counter()
    rig = load_rig(path)
    assert rig.num_joints == 65
    assert time.perf_counter() - t0 < 0.5


# ---- USD -------------------------------------------------------------------------------------------

def _usda(seeds, *edits) -> bytes:
    data = seeds["usd"]
    for old, new in edits:
        assert old in data, old
        data = data.replace(old, new, 1)
    return data


def test_usd_files_outside_the_folder_are_refused_before_composing(seeds, tmp_path):
    from pxr import Sdf

    d = tmp_path / "rig"
    d.mkdir()
    outside = tmp_path / "outside.usda"
    outside.write_text('#usda 1.0\ndef Xform "X" {}\n')
    (d / "inside.usda").write_text('#usda 1.0\ndef Xform "X" {}\n')
    head = b'    defaultPrim = "Character"\n'
    root = b'def SkelRoot "Character" (\n'
    cases = [
        ("sublayer", (head, head + b"    subLayers = [@../outside.usda@]\n")),
        ("reference", (root, root + b"    prepend references = @../outside.usda@</X>\n")),
        ("payload", (root, root + b"    prepend payload = @" + str(outside).encode() + b"@</X>\n")),
        ("url", (root, root + b"    prepend references = @http://example.com/x.usda@\n")),
        ("attribute", (b"    rel skel:skeleton = </Character/Skeleton>\n",
                       b"    rel skel:skeleton = </Character/Skeleton>\n    asset tex = @../../etc/passwd@\n")),
    ]
    for name, edit in cases:
        path = write(d, f"{name}.usda", _usda(seeds, edit))
        refused(path, "outside the rig's folder|URL")
        assert Sdf.Layer.Find(str(outside)) is None, f"{name}: the outside layer was opened"
    # a variant's reference, one level down: the referenced inside layer sublayers an outside one
    (d / "middle.usda").write_text('#usda 1.0\n(\n    subLayers = [@../outside.usda@]\n)\n')
    path = write(d, "nested.usda", _usda(seeds, (root, root + b"    prepend references = @middle.usda@\n")))
    refused(path, "middle.usda: the layer's sublayer, reference or payload @../outside.usda@ resolves outside")
    assert Sdf.Layer.Find(str(outside)) is None
    path = write(d, "missing.usda", _usda(seeds, (root, root + b"    prepend references = @nothere.usda@</X>\n")))
    refused(path, "no such file")
    path = write(d, "ok.usda", _usda(seeds, (root, root + b"    prepend references = @inside.usda@</X>\n")))
    assert load_rig(path).num_joints == 22


def test_usd_skeletons_that_break_the_rules(seeds, tmp_path):
    joints_line = next(ln for ln in seeds["usd"].split(b"\n") if b"token[] joints" in ln)
    items = joints_line.split(b"= [")[1].rstrip(b"]").split(b", ")
    repeat = joints_line.replace(items[-1], items[-1] + b", " + items[3])
    refused(write(tmp_path, "repeat.usda", _usda(seeds, (joints_line, repeat))), "one restTransform per joint|listed twice")
    swapped = joints_line.replace(items[0] + b", " + items[1], items[1] + b", " + items[0])
    refused(write(tmp_path, "order.usda", _usda(seeds, (joints_line, swapped))), "parents listed before children|no parent joint")
    rest = next(ln for ln in seeds["usd"].split(b"\n") if b"restTransforms" in ln)
    first = rest[rest.index(b"[( ") + 1:rest.index(b" ), ") + 2]
    refused(write(tmp_path, "rest0.usda", _usda(seeds, (first, b"( (0, 0, 0, 0), (0, 0, 0, 0), (0, 0, 0, 0), (0, 0, 0, 1) )"))),
            "restTransforms: the matrix of joint 'CC_Base_Hip' is singular")
    refused(write(tmp_path, "restnan.usda", _usda(seeds, (first, b"( (nan, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) )"))),
            "is not finite")
    bind = next(ln for ln in seeds["usd"].split(b"\n") if b"bindTransforms" in ln)
    first = bind[bind.index(b"[( ") + 1:bind.index(b" ), ") + 2]
    refused(write(tmp_path, "bind0.usda", _usda(seeds, (first, b"( (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, 0, 1) )"))),
            "bindTransforms: the matrix of joint 'CC_Base_Hip' is singular")
    refused(write(tmp_path, "noroot.usda", _usda(seeds, (b'def SkelRoot "Character"', b'def Xform "Character"'))), "not inside a SkelRoot")
    refused(write(tmp_path, "mpu.usda", _usda(seeds, (b"metersPerUnit = 1", b"metersPerUnit = 0"))), "metersPerUnit")
    refused(write(tmp_path, "trunc.usda", seeds["usd"][:len(seeds["usd"]) // 2]), "not a readable USD file")
    refused(write(tmp_path, "glb.usda", seeds["gltf"]), "not a readable USD file")
    refused(write(tmp_path, "trunc.usdc", seeds["usdc"][:len(seeds["usdc"]) // 2]), "not a readable USD file")
    refused(write(tmp_path, "cycle.usda", _usda(seeds, (b'def SkelRoot "Character" (\n',
                                                        b'def SkelRoot "Character" (\n    inherits = </Character/Skeleton>\n'))),
            "does not compose .* Cycle")
    many = b"uniform token[] joints = [" + b", ".join(b'"j%d"' % i if i == 0 else b'"j0/j%d"' % i for i in range(10_001)) + b"]"
    refused(write(tmp_path, "many.usda", _usda(seeds, (joints_line.strip(), many))), "10,001 joints; a rig needs 1 to 10,000")
    deep = b"uniform token[] joints = [" + b", ".join(b'"' + b"/".join(b"j%d" % k for k in range(i + 1)) + b'"' for i in range(600)) + b"]"
    refused(write(tmp_path, "deep.usda", _usda(seeds, (joints_line.strip(), deep))), r"is 513 deep; a rig may be at most 512")
    influences = next(ln for ln in seeds["usd"].split(b"\n") if b"primvars:skel:jointIndices = " in ln)
    refused(write(tmp_path, "infl.usda", _usda(seeds, (influences, influences.replace(b"[0, ", b"[9999, ", 1)))),
            "jointIndices name joint 9999")


# ---- BVH -------------------------------------------------------------------------------------------

def test_bvh_bombs_and_cuts(seeds, tmp_path):
    class Pick:   # a stand-in for random.Random that picks the first choice
        def choice(self, x):
            return x[0]

    refused(write(tmp_path, "many.bvh", rf.v_many_joints(seeds["bvh"], Pick())), r"10,0\d\d joints; a rig may have at most 10,000")
    deep = seeds["bvh"]
    refused(write(tmp_path, "deep600.bvh", rf.v_deep(deep, Pick())), r"is \d+ deep at joint 'd\d+'; a rig may be at most 512")

    class Deepest(Pick):
        def choice(self, x):
            return x[1]

    refused(write(tmp_path, "deep100k.bvh", rf.v_deep(deep, Deepest())), "100,0.. joints")
    refused(write(tmp_path, "trunc.bvh", seeds["bvh"][:len(seeds["bvh"]) // 3]), "")
    refused(write(tmp_path, "glb.bvh", seeds["gltf"]), "binary data")


# ---- the command line ------------------------------------------------------------------------------

def test_the_cli_prints_one_line_naming_the_rig_once_and_writes_nothing(seeds, tmp_path):
    doc, blob = rf.split_glb(seeds["gltf"])
    half = write(tmp_path, "half.glb", seeds["gltf"][:len(seeds["gltf"]) // 2])

    def ibm(d):
        d["accessors"][d["skins"][0]["inverseBindMatrices"]]["count"] += 1

    def cycle(d):
        d["nodes"][d["skins"][0]["joints"][-1]]["children"] = [d["skins"][0]["joints"][0]]
        d["nodes"][0]["children"] = []
        d["scenes"][0]["nodes"] = [len(d["nodes"]) - 1]

    cases = [(half, "truncated"), (write(tmp_path, "ibm.glb", glb(seeds, ibm)), "claims more data"),
             (write(tmp_path, "cycle.glb", glb(seeds, cycle)), "cycle"),
             (write(tmp_path, "nan.glb", glb(seeds, lambda d: d["nodes"][4].update(translation=[float("nan")] * 3))), "NaN"),
             (write(tmp_path, "out.usda", _usda(seeds, (b'def SkelRoot "Character" (\n',
                                                        b'def SkelRoot "Character" (\n    prepend references = @../x.usda@\n'))),
              "outside the rig's folder")]
    for rig, what in cases:
        out = tmp_path / f"out_{rig.stem}"
        run = subprocess.run([sys.executable, "-m", "motiongen.cli", "export", "--format", "glb", "--rig", str(rig), "--count", "1",
                              "--out", str(out)], capture_output=True, text=True, cwd=ROOT, timeout=300)
        lines = run.stderr.strip().splitlines()
        assert run.returncode == 1, run.stderr
        assert len(lines) == 1 and lines[0].startswith("error: ") and what in lines[0], run.stderr
        assert lines[0].count(str(rig)) == 1 and lines[0].count(rig.name) == 1, lines[0]
        assert not out.exists()


# ---- the fuzzer ------------------------------------------------------------------------------------

def _check(totals):
    print(totals.table())
    unknown = [(f, d) for f, d in totals.failures if not any(k in d for k in KNOWN_OUTSIDE)]
    assert not unknown, "\n".join(f"{f}: {d}" for f, d in unknown[:20])
    for fmt in totals.tried:
        assert totals.ok[fmt] > 0 and totals.refused[fmt] > 0, totals.table()


def test_fuzzed_rigs_load_and_write_or_are_refused_in_one_line(seeds, motion, tmp_path):
    """About 200 mutants (80 glb, 60 usda, 60 BVH), in this process: each loads, maps, retargets, is
    written in two formats and reads back cleanly, or is refused with one line naming the file, within
    the time limit and leaving nothing behind; the written glbs pass the Khronos validator (where
    installed) unless their rig had the same error."""
    totals = rf.Totals()
    for fmt, n, seed in (("gltf", 80, 1), ("usd", 60, 2), ("bvh", 60, 3)):
        rf.fuzz_in_process(seeds, motion, n, tmp_path / fmt, seed=seed, formats=(fmt,), totals=totals)
    print(f"glTF-Validator: {rf.validate_glbs(totals, tmp_path)} glbs")
    assert sum(totals.tried.values()) == 200
    _check(totals)


@pytest.mark.slow
def test_fuzzed_rigs_long_run(seeds, motion, tmp_path):
    """1,000 mutants per format (and of the binary USD file), each in a worker process (hangs and
    crashes in native code are caught)."""
    totals = rf.fuzz_isolated(seeds, motion, 1000, tmp_path / "cases", seed=7, formats=rf.FORMATS + rf.EXTRA_FORMATS,
                              timeout=60.0, limit=rf.SLOW_S, keep=False)
    rf.validate_glbs(totals, tmp_path)
    _check(totals)


def test_a_rig_whose_toe_sits_on_its_foot_is_retargeted_or_refused_naming_it(seeds, motion, tmp_path):
    text = seeds["bvh"].decode()
    start = text.index("JOINT ball_l")
    offset = text.index("OFFSET", start)
    end = text.index("\n", offset)
    path = write(tmp_path, "flat_toe.bvh", text[:offset] + "OFFSET 0 0 0" + text[end:])
    rig = load_rig(path)
    mapping = map_joints(rig)
    assert "LeftToeBase" not in mapping.joints and "RightToeBase" in mapping.joints   # retargeted as toeless on the left
    assert np.all(np.isfinite(retarget(motion, rig, mapping).rotations))


def test_a_rig_whose_knee_sits_on_its_hip_is_refused_naming_it(seeds, tmp_path):
    text = seeds["bvh"].decode()
    start = text.index("JOINT calf_l")
    offset = text.index("OFFSET", start)
    end = text.index("\n", offset)
    path = write(tmp_path, "no_thigh.bvh", text[:offset] + "OFFSET 0 0 0" + text[end:])
    with pytest.raises(MotiongenError, match=r"no_thigh\.bvh: the left thigh .* has no length"):
        map_joints(load_rig(path))


def test_a_usd_point_weighted_twice_to_one_joint_crosses_into_a_valid_glb(seeds, motion, tmp_path):
    from motiongen.exporters import export
    from motiongen.retarget.body import rig_body_mesh

    data = seeds["usd"].replace(b"primvars:skel:jointWeights = [0.75, 0.25, 0, 0", b"primvars:skel:jointWeights = [0.75, 0.25, 0.5, 0")
    rig = load_rig(write(tmp_path, "twice.usda", data))
    export(retarget(motion, rig, map_joints(rig)), tmp_path / "twice.glb")
    body = rig_body_mesh(rig)
    for j, w in zip(body.joint_indices, body.joint_weights):
        used = j[w > 0]
        assert len(set(used.tolist())) == len(used), (j, w)

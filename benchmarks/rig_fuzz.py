"""Mutation fuzzing of the rig loaders (issue 22, item 6 "Hostile rigs"); prints the totals per format.

A rig is untrusted input. Each mutant of a small valid rig (``tests/retarget/rigs.py``: Mixamo as
.glb, CC as .usda, Unreal as .bvh) must either load, map, retarget and be written — in the rig's own
format and in another one (the rig's body crossing formats) — and read back cleanly (the joints, every
frame, finite positions), or be refused with a MotiongenError whose message is one line naming the
file; within the time limit, leaving no file behind. Anything else is a failure: another exception
(a crash), a message on several lines or without the file, a hang, a dying worker, an output that
does not read back, a file left over.

Mutations: glb bytes (truncation — in the JSON, in the binary chunk, in half —, flipped bytes, header
and chunk lengths), the JSON (keys deleted, values replaced by NaN/inf/huge/negative/wrong types,
counts, offsets and indices changed, nodes duplicated, cycles and second parents in children, TRS
NaN/zero/huge, joints given sheared, singular or NaN matrices, buffers and images pointing outside the
folder, at absolute paths, at URLs, in missing or broken data URIs, compressed-geometry extensions),
the binary data (inverse bind matrices NaN, zero or huge; positions NaN; joint indices past the skin;
negative weights; triangle indices past the vertices); usda text (truncation, flipped bytes, lines
deleted or repeated, numbers replaced, composition arcs and asset paths leaving the folder or making
cycles, joint lists repeated, reordered or shortened, singular or NaN rest and bind matrices, joint
influences out of range, units and up axis); BVH text (the mocap reader fuzzer's mutations plus joint
count and depth bombs, zero and huge offsets).

Run: .venv/bin/python benchmarks/rig_fuzz.py [--mutants 1000] [--seed 0] [--formats gltf,usd,bvh]
Each mutant runs in a worker process (a hang over --timeout seconds or a dying worker is a failure).
"""

from __future__ import annotations

import argparse
import copy
import json
import random
import re
import shutil
import struct
import sys
import tempfile
import time
import traceback
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

FORMATS = ("gltf", "usd", "bvh")
#: also fuzzed on request (--formats): the CC rig as a binary crate file (byte-level mutations only)
EXTRA_FORMATS = ("usdc",)
EXT = {"gltf": ".glb", "usd": ".usda", "bvh": ".bvh", "usdc": ".usdc"}
#: the formats each rig format is written to: its own, and one the body (or skeleton) crosses into
OUTPUTS = {"gltf": (".glb", ".usda"), "usd": (".usda", ".glb"), "bvh": (".bvh", ".glb"), "usdc": (".usda", ".glb")}
#: seconds a mutant may take (load, map, retarget, two writes, two read-backs) before it counts as slow
SLOW_S = 10.0
#: failures whose cause lies outside the rig loaders (reported apart; see tests/retarget/test_rig_fuzz.py):
#: retarget() on a rig whose mapped foot and toe coincide (motiongen/retarget/solve.py, _aim_feet), and
#: a USD point with two influences on one joint carried into glTF as a duplicate joint
#: (motiongen/retarget/body.py, _top_influences)
KNOWN_OUTSIDE: tuple[str, ...] = ()   # none left (the zero-length toe and the doubled USD influence were fixed)


# ---- seeds ------------------------------------------------------------------------------------------

def seed_rigs(folder: Path) -> dict[str, bytes]:
    """The small valid rigs the mutants come from: {format: file bytes}."""
    from tests.retarget import rigs

    from pxr import Sdf

    folder.mkdir(parents=True, exist_ok=True)
    usda = rigs.write_usd(rigs.CC, folder / "seed.usda")
    Sdf.Layer.FindOrOpen(str(usda)).Export(str(folder / "seed.usdc"))
    return {"gltf": rigs.write_gltf(rigs.MIXAMO, folder / "seed.glb").read_bytes(), "usd": usda.read_bytes(),
            "bvh": rigs.write_bvh(rigs.UNREAL, folder / "seed.bvh").read_bytes(), "usdc": (folder / "seed.usdc").read_bytes()}


def test_motion():
    """One second of generated motion on the export skeleton."""
    from motiongen.clips import build_request, make_clips
    from motiongen.schemas.job import AssetGroup

    return make_clips(build_request(AssetGroup(seconds=1)), [0])[0].motion


# ---- glb mutations ----------------------------------------------------------------------------------

def split_glb(data: bytes) -> tuple[dict, bytes]:
    n = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + n])
    m = struct.unpack_from("<I", data, 20 + n)[0]
    return doc, data[28 + n:28 + n + m]


def join_glb(doc: dict, blob: bytes) -> bytes:
    text = json.dumps(doc, separators=(",", ":")).encode()   # NaN and Infinity written as such (not JSON)
    text += b" " * (-len(text) % 4)
    blob = blob + b"\0" * (-len(blob) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(blob), b"BIN\x00") + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


HOSTILE = [float("nan"), float("inf"), float("-inf"), 1e308, -1e308, -1, 0, 1, 2**31, 2**63, 10**30, 1e-30, 0.5, -0.0,
           "x", "", None, [], {}, True, [1, 2], {"a": 1}]


def _paths(node, prefix=()):
    """Every (container, key) pair in a JSON tree."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield node, k
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield node, i
            yield from _paths(v, prefix + (i,))


def _joints(doc) -> list[int]:
    return list(doc["skins"][0]["joints"])


def _accessor(doc, rng, which=None) -> dict:
    prim = doc["meshes"][0]["primitives"][0]
    roles = {"POSITION": prim["attributes"]["POSITION"], "JOINTS_0": prim["attributes"]["JOINTS_0"],
             "WEIGHTS_0": prim["attributes"]["WEIGHTS_0"], "indices": prim["indices"],
             "ibm": doc["skins"][0]["inverseBindMatrices"]}
    return doc["accessors"][roles[which or rng.choice(list(roles))]]


def g_truncate(data, rng):
    return data[:rng.randrange(0, len(data))]


def g_half(data, rng):
    return data[:len(data) // 2]


def g_truncate_bin(data, rng):
    n = struct.unpack_from("<I", data, 12)[0]
    cut = rng.randrange(28 + n, len(data))
    out = bytearray(data[:cut])
    if rng.random() < 0.5:   # a header that agrees with the cut file: only the chunk is short
        out[8:12] = struct.pack("<I", len(out))
    return bytes(out)


def g_flip(data, rng):
    b = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        b[rng.randrange(len(b))] = rng.randrange(256)
    return bytes(b)


def g_flip_json(data, rng):
    n = struct.unpack_from("<I", data, 12)[0]
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        b[20 + rng.randrange(n)] = rng.choice(b'{}[]:,"0123456789-.eE ntfx\\')
    return bytes(b)


def g_header(data, rng):
    b = bytearray(data)
    field_ = rng.choice(["magic", "version", "length", "json_len", "bin_len", "bin_type"])
    n = struct.unpack_from("<I", data, 12)[0]
    off = {"magic": 0, "version": 4, "length": 8, "json_len": 12, "bin_len": 20 + n, "bin_type": 24 + n}[field_]
    if field_ in ("magic", "bin_type"):
        b[off:off + 4] = rng.choice([b"glTX", b"JSON", b"BIN\x00", b"\0\0\0\0"])
    else:
        v = struct.unpack_from("<I", data, off)[0]
        b[off:off + 4] = struct.pack("<I", rng.choice([0, 1, 3, v - 4, v + 4, v * 2, 2**32 - 1]) % 2**32)
    return bytes(b)


def g_garbage(data, rng):
    return rng.choice([b"", b"glTF", bytes(rng.randrange(256) for _ in range(rng.randint(1, 3000))),
                       b"glTF\x02\0\0\0" + bytes(rng.randrange(256) for _ in range(200)), b"{}", b'{"asset":{"version":"2.0"}}'])


def _json_mutation(fn):
    def mutate(data, rng):
        doc, blob = split_glb(data)
        blob = fn(doc, blob, rng)
        return join_glb(doc, blob if blob is not None else split_glb(data)[1])
    mutate.__name__ = fn.__name__
    return mutate


@_json_mutation
def j_delete(doc, blob, rng):
    container, key = rng.choice(list(_paths(doc)))
    del container[key]


@_json_mutation
def j_set(doc, blob, rng):
    container, key = rng.choice(list(_paths(doc)))
    container[key] = copy.deepcopy(rng.choice(HOSTILE))


@_json_mutation
def j_count(doc, blob, rng):
    acc = _accessor(doc, rng) if rng.random() < 0.8 else rng.choice(doc["accessors"])
    acc["count"] = max(0, rng.choice([acc["count"] + 1, acc["count"] - 1, acc["count"] * 2, acc["count"] + 1000, 10**9, 0, -1]))


@_json_mutation
def j_offset(doc, blob, rng):
    target = rng.choice(doc["accessors"] + doc["bufferViews"] + doc["buffers"])
    key = rng.choice([k for k in ("byteOffset", "byteLength", "byteStride") if k != "byteStride" or "buffer" in target])
    target[key] = rng.choice([1, 2, 3, 4, 12, 1000, 2**31, -4, (target.get(key) or 0) + 4, (target.get(key) or 0) - 4,
                              (target.get(key) or 0) * 2, 64, 252, 256])


@_json_mutation
def j_index(doc, blob, rng):
    refs = []
    for n in doc["nodes"]:
        for i in range(len(n.get("children", []))):
            refs.append((n["children"], i, "nodes"))
        for k, arr in (("mesh", "meshes"), ("skin", "skins")):
            if k in n:
                refs.append((n, k, arr))
    skin = doc["skins"][0]
    refs += [(skin["joints"], i, "nodes") for i in range(len(skin["joints"]))]
    refs += [(skin, "inverseBindMatrices", "accessors"), (skin, "skeleton", "nodes"), (doc, "scene", "scenes")]
    refs += [(doc["scenes"][0]["nodes"], 0, "nodes")]
    prim = doc["meshes"][0]["primitives"][0]
    refs += [(prim["attributes"], k, "accessors") for k in prim["attributes"]] + [(prim, "indices", "accessors"), (prim, "material", "materials")]
    refs += [(a, "bufferView", "bufferViews") for a in doc["accessors"]] + [(v, "buffer", "buffers") for v in doc["bufferViews"]]
    container, key, arr = rng.choice(refs)
    n = len(doc.get(arr, []))
    container[key] = rng.choice([n, n + 1, -1, 10**9, rng.randrange(max(n, 1)), 0, 1.0, "0", None])


@_json_mutation
def j_duplicate_node(doc, blob, rng):
    k = rng.choice(_joints(doc))
    doc["nodes"].append(copy.deepcopy(doc["nodes"][k]))
    new = len(doc["nodes"]) - 1
    how = rng.choice(["skin", "child", "scene", "name"])
    if how == "skin":
        doc["skins"][0]["joints"].append(rng.choice([new, k]))
    elif how == "child":
        rng.choice(doc["nodes"])["children"] = [*rng.choice(doc["nodes"]).get("children", []), new]
    elif how == "scene":
        doc["scenes"][0]["nodes"].append(new)
    else:
        doc["skins"][0]["joints"].append(new)
        doc["nodes"][new]["children"] = []


@_json_mutation
def j_cycle(doc, blob, rng):
    nodes = doc["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
    j = rng.choice(_joints(doc))
    chain = [j]
    while chain[-1] in parent:
        chain.append(parent[chain[-1]])
    kind = rng.choice(["ancestor", "self", "second parent", "root"])
    if kind == "ancestor":
        nodes[j].setdefault("children", []).append(rng.choice(chain))
    elif kind == "self":
        nodes[j].setdefault("children", []).append(j)
    elif kind == "second parent":
        other = rng.choice([n for n in range(len(nodes)) if n != j])
        nodes[other].setdefault("children", []).append(j)
    else:   # the root joint under one of its descendants
        nodes[rng.choice(_joints(doc))].setdefault("children", []).append(chain[-1])


@_json_mutation
def j_trs(doc, blob, rng):
    nodes = doc["nodes"]
    n = nodes[rng.choice(_joints(doc) + [0])]
    key = rng.choice(["translation", "rotation", "scale"])
    v = list(n.get(key, [0, 0, 0, 1] if key == "rotation" else [1, 1, 1] if key == "scale" else [0, 0, 0]))
    how = rng.choice(["nan", "inf", "zero", "huge", "tiny", "len", "denorm"])
    if how == "len":
        v = v + [0.0] if rng.random() < 0.5 else v[:-1]
    elif how == "zero":
        v = [0.0] * len(v)
    else:
        v[rng.randrange(len(v))] = {"nan": float("nan"), "inf": float("inf"), "huge": 1e30, "tiny": 1e-30, "denorm": 5e-324}[how]
    n[key] = v


@_json_mutation
def j_matrix(doc, blob, rng):
    n = doc["nodes"][rng.choice(_joints(doc) + [0])]
    import numpy as np

    from motiongen.retarget.rig import trs_matrix

    m = trs_matrix(np.array(n.get("translation", [0, 0, 0])), np.array(n.get("rotation", [0, 0, 0, 1])),
                   np.array(n.get("scale", [1, 1, 1])))
    how = rng.choice(["plain", "shear", "singular", "nan", "projective", "with trs"])
    if how == "shear":
        m[0, 1] += 0.5
    elif how == "singular":
        m[:3, 0] = 0.0
    elif how == "nan":
        m[1, 1] = float("nan")
    elif how == "projective":
        m[3, 0] = 0.3
    if how != "with trs":
        for k in ("translation", "rotation", "scale"):
            n.pop(k, None)
    n["matrix"] = m.T.reshape(-1).tolist()


@_json_mutation
def j_uri(doc, blob, rng):
    import base64

    where = rng.choice(["buffer", "image"])
    uri = rng.choice(["../outside.bin", "../../../../etc/passwd", "/etc/passwd", "file:///etc/passwd", "http://example.com/x.bin",
                      "inside.bin", "sub/../inside.bin", "sub/../../outside.bin", "missing.bin", "in%73ide.bin", "data:broken",
                      "data:application/octet-stream;base64,@@@@", "data:application/gltf-buffer;base64,"
                      + base64.b64encode(blob).decode(), "", "C:\\windows\\x.bin", "link_out.bin"])
    if where == "buffer":
        doc["buffers"][0]["uri"] = uri
        return blob if rng.random() < 0.5 else b""
    doc.setdefault("images", []).append({"uri": uri})
    doc.setdefault("textures", []).append({"source": len(doc["images"]) - 1})
    doc["materials"][0].setdefault("pbrMetallicRoughness", {})["baseColorTexture"] = {"index": len(doc["textures"]) - 1}


@_json_mutation
def j_extension(doc, blob, rng):
    name = rng.choice(["KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization", "KHR_unknown_thing",
                       "KHR_materials_emissive_strength"])
    doc.setdefault("extensionsUsed", []).append(name)
    if rng.random() < 0.8:
        doc.setdefault("extensionsRequired", []).append(name)


@_json_mutation
def j_types(doc, blob, rng):
    acc = _accessor(doc, rng)
    key = rng.choice(["type", "componentType", "normalized"])
    acc[key] = {"type": rng.choice(["SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4", "VEC5"]),
                "componentType": rng.choice([5120, 5121, 5122, 5123, 5125, 5126, 5124, 0]),
                "normalized": rng.choice([True, False, 1])}[key]


@_json_mutation
def j_names(doc, blob, rng):
    joints = _joints(doc)
    n = doc["nodes"][rng.choice(joints)]
    n["name"] = rng.choice([doc["nodes"][rng.choice(joints)].get("name", ""), "", "a b", "x\ny", "{", "ü" * 3, "a" * 5000, 7])


@_json_mutation
def j_many_joints(doc, blob, rng):
    k = rng.choice([10_001, 2_000, 200_000])
    first = len(doc["nodes"])
    doc["nodes"].extend({"name": f"extra{i}"} for i in range(k))
    doc["nodes"][0].setdefault("children", []).extend(range(first, first + k))
    doc["skins"][0]["joints"].extend(range(first, first + k))


@_json_mutation
def j_deep(doc, blob, rng):
    depth = rng.choice([600, 100_000, 300])
    first = len(doc["nodes"])
    doc["nodes"].extend({"name": f"deep{i}", "children": [first + i + 1]} for i in range(depth))
    doc["nodes"][-1]["children"] = []
    doc["nodes"][rng.choice(_joints(doc))].setdefault("children", []).append(first)
    if rng.random() < 0.5:
        doc["skins"][0]["joints"].extend(range(first, first + depth))


def _bin_numbers(which_values):
    def fn(doc, blob, rng):
        import numpy as np

        which, values = which_values(rng)
        acc = _accessor(doc, rng, which)
        view = doc["bufferViews"][acc["bufferView"]]
        dtype = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}[acc["componentType"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc["type"]]
        arr = np.frombuffer(blob, dtype, count=acc["count"] * width, offset=start).copy()
        how = rng.choice(values)
        if how == "zero matrix":
            k = rng.randrange(acc["count"])
            arr[k * 16:(k + 1) * 16] = 0
        elif how == "zero column":
            k = rng.randrange(acc["count"])
            arr[k * 16:k * 16 + 4] = 0
        else:
            for _ in range(rng.randint(1, 3)):
                arr[rng.randrange(arr.size)] = how
        return blob[:start] + arr.tobytes() + blob[start + arr.nbytes:]
    return fn


b_ibm = _json_mutation(_bin_numbers(lambda rng: ("ibm", [float("nan"), float("inf"), 0.0, 1e30, 1e-30, "zero matrix", "zero column"])))
b_ibm.__name__ = "b_ibm"
b_position = _json_mutation(_bin_numbers(lambda rng: ("POSITION", [float("nan"), float("inf"), 1e30, -1e38])))
b_position.__name__ = "b_position"
b_joints = _json_mutation(_bin_numbers(lambda rng: ("JOINTS_0", [23, 24, 25, 255, 65535, 1000])))
b_joints.__name__ = "b_joints"
b_weights = _json_mutation(_bin_numbers(lambda rng: ("WEIGHTS_0", [-1.0, float("nan"), float("inf"), 1e30, 0.0])))
b_weights.__name__ = "b_weights"
b_indices = _json_mutation(_bin_numbers(lambda rng: ("indices", [184, 185, 2**32 - 1, 100000])))
b_indices.__name__ = "b_indices"

GLTF_MUTATIONS = [g_truncate, g_half, g_truncate_bin, g_flip, g_flip_json, g_header, g_garbage,
                  j_delete, j_delete, j_set, j_set, j_set, j_count, j_offset, j_offset, j_index, j_index, j_duplicate_node,
                  j_cycle, j_cycle, j_trs, j_trs, j_matrix, j_uri, j_uri, j_extension, j_types, j_names, j_many_joints, j_deep,
                  b_ibm, b_ibm, b_position, b_joints, b_weights, b_indices]


# ---- usda mutations ---------------------------------------------------------------------------------

_NUMBER = re.compile(rb"-?\d+(\.\d+)?(e[-+]?\d+)?", re.IGNORECASE)


def t_truncate(data, rng):
    return data[:rng.randrange(0, len(data))]


def t_flip(data, rng):
    """Random bytes anywhere in a text rig, as :func:`g_flip` does to a glb."""
    return g_flip(data, rng)


def t_flip_syntax(data, rng):
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        b[rng.randrange(len(b))] = rng.choice(b'()[]{}<>@"=,/ \n0-.')
    return bytes(b)


def t_delete_line(data, rng):
    ls = data.split(b"\n")
    del ls[rng.randrange(len(ls))]
    return b"\n".join(ls)


def t_duplicate_line(data, rng):
    ls = data.split(b"\n")
    i = rng.randrange(len(ls))
    ls.insert(i, ls[i])
    return b"\n".join(ls)


def t_number(data, rng, choices=(b"1e308", b"-1e308", b"nan", b"inf", b"-inf", b"0", b"1e-320", b"abc", b"", b"-1", b"99999999999",
                                 b"2147483648")):
    ms = list(_NUMBER.finditer(data))
    out = data
    for m in sorted(rng.sample(ms, min(len(ms), rng.randint(1, 3))), key=lambda m: -m.start()):
        out = out[:m.start()] + rng.choice(choices) + out[m.end():]
    return out


def t_garbage(data, rng):
    return rng.choice([b"", b"#usda 1.0\n", b"PXR-USDC" + bytes(rng.randrange(256) for _ in range(300)),
                       bytes(rng.randrange(256) for _ in range(rng.randint(1, 3000))), b"#usda 1.0\ndef Skeleton \"S\" {}\n"])


def _insert_after(data: bytes, anchor: bytes, text: bytes) -> bytes:
    i = data.find(anchor)
    return data if i < 0 else data[:i + len(anchor)] + text + data[i + len(anchor):]


_ASSETS = [b"../outside.usda", b"/etc/passwd", b"../../../../etc/hosts", b"http://example.com/x.usda", b"inside.usda",
           b"./sub/../inside.usda", b"missing.usda", b"`\"${X}.usda\"`", b"notes.txt", b"SELF", b"link_out.usda", b"loop_a.usda"]


def u_arc(data, rng):
    asset = rng.choice(_ASSETS)
    kind = rng.choice(["sublayer", "reference", "payload", "variant reference", "inherit"])
    if kind == "sublayer":
        return _insert_after(data, b"    defaultPrim = \"Character\"\n", b"    subLayers = [@" + asset + b"@]\n")
    if kind == "inherit":
        return _insert_after(data, b"def SkelRoot \"Character\" (\n", b"    inherits = </Character/Skeleton>\n")
    arc = {"reference": b"    prepend references = @" + asset + b"@\n", "payload": b"    prepend payload = @" + asset + b"@\n",
           "variant reference": b"    variantSets = \"v\"\n    variants = { string v = \"a\" }\n"}[kind]
    out = _insert_after(data, b"def SkelRoot \"Character\" (\n", arc)
    if kind == "variant reference":
        out = _insert_after(out, b"    rel skel:skeleton = </Character/Skeleton>\n",
                            b"    variantSet \"v\" = {\n        \"a\" (prepend references = @" + asset + b"@) {\n        }\n    }\n")
    return out


def u_asset_attr(data, rng):
    asset = rng.choice(_ASSETS)
    line = rng.choice([b"    asset tex = @" + asset + b"@\n", b"    asset[] texs = [@inside.usda@, @" + asset + b"@]\n",
                       b"    asset tex.timeSamples = { 0: @" + asset + b"@ }\n"])
    if rng.random() < 0.3:
        line = (b"    def \"Clip\" (\n        clips = { dictionary default = { asset[] assetPaths = [@" + asset
                + b"@] asset manifestAssetPath = @inside.usda@ string primPath = \"/X\" } }\n    ) {}\n")
    return _insert_after(data, b"    rel skel:skeleton = </Character/Skeleton>\n", line)


def _array_line(data: bytes, name: bytes) -> tuple[int, int] | None:
    m = re.search(rb"\n[^\n]*\b" + re.escape(name) + rb" = [^\n]*", data)
    return (m.start() + 1, m.end()) if m else None


def u_joints(data, rng):
    span = _array_line(data, b"token[] joints")
    if span is None:
        return data
    line = data[span[0]:span[1]]
    head, _, body = line.partition(b"= [")
    items = body.rstrip(b"]").split(b", ")
    how = rng.choice(["repeat", "drop", "swap", "empty", "slashes", "space", "reverse", "orphan", "type", "add"])
    if how == "repeat":
        items.insert(rng.randrange(len(items)), rng.choice(items))
    elif how == "drop":
        del items[rng.randrange(len(items))]
    elif how == "swap":
        i, j = rng.sample(range(len(items)), 2)
        items[i], items[j] = items[j], items[i]
    elif how == "empty":
        items[rng.randrange(len(items))] = b'""'
    elif how == "slashes":
        items[rng.randrange(len(items))] = rng.choice([b'"A//B"', b'"/CC_Base_Hip"', b'"CC_Base_Hip/"'])
    elif how == "space":
        items[rng.randrange(len(items))] = b'"CC Base Hip"'
    elif how == "reverse":
        items.reverse()
    elif how == "orphan":
        items[rng.randrange(1, len(items))] = b'"Nobody/Child"'
    elif how == "type":
        head = head.replace(b"token[]", rng.choice([b"int[]", b"string[]", b"token"]))
        if b"int" in head:
            items = [str(i).encode() for i in range(len(items))]
    else:
        items.append(items[-1][:-1] + b'/Extra"')
    return data[:span[0]] + head + b"= [" + b", ".join(items) + b"]" + data[span[1]:]


_MATRIX = re.compile(rb"\( \([^()]*\), \([^()]*\), \([^()]*\), \([^()]*\) \)")


def u_matrix(data, rng):
    name = rng.choice([b"matrix4d[] restTransforms", b"matrix4d[] bindTransforms"])
    span = _array_line(data, name)
    if span is None:
        return data
    line = data[span[0]:span[1]]
    ms = list(_MATRIX.finditer(line))
    m = rng.choice(ms)
    how = rng.choice(["zero", "nan", "projective", "drop", "huge", "shear", "scale0"])
    new = {"zero": b"( (0, 0, 0, 0), (0, 0, 0, 0), (0, 0, 0, 0), (0, 0, 0, 1) )",
           "nan": b"( (nan, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) )",
           "projective": b"( (1, 0, 0, 0.5), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) )",
           "drop": b"", "huge": b"( (1e300, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) )",
           "shear": b"( (1, 0.7, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) )",
           "scale0": b"( (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, 0, 1) )"}[how]
    line = line[:m.start()] + new + line[m.end():]
    if how == "drop":
        line = line.replace(b", , ", b", ").replace(b"[, ", b"[").replace(b", ]", b"]")
    return data[:span[0]] + line + data[span[1]:]


def u_influences(data, rng):
    which = rng.choice([b"int[] primvars:skel:jointIndices", b"float[] primvars:skel:jointWeights", b"int[] faceVertexIndices",
                        b"int[] faceVertexCounts", b"point3f[] points"])
    span = _array_line(data, which)
    if span is None:
        return data
    line = data[span[0]:span[1]]
    ms = list(_NUMBER.finditer(line, line.find(b"=")))
    how = rng.choice([b"9999", b"-1", b"nan", b"inf", b"23", b"100000", b"-5"])
    m = rng.choice(ms)
    line = line[:m.start()] + how + line[m.end():]
    if rng.random() < 0.2:   # one value fewer
        line = line.replace(b", " + how, b"", 1)
    if rng.random() < 0.15:
        line = line.replace(b"elementSize = 4", rng.choice([b"elementSize = 3", b"elementSize = 0", b"elementSize = 400"]))
    return data[:span[0]] + line + data[span[1]:]


def u_stage(data, rng):
    how = rng.choice(["up", "mpu", "xform", "skelroot", "no skeleton", "two skeletons", "time samples"])
    if how == "up":
        return data.replace(b'upAxis = "Y"', rng.choice([b'upAxis = "X"', b'upAxis = "Z"', b'upAxis = ""', b"upAxis = 3"]))
    if how == "mpu":
        return data.replace(b"metersPerUnit = 1", rng.choice([b"metersPerUnit = 0", b"metersPerUnit = -1", b"metersPerUnit = nan",
                                                               b"metersPerUnit = 1e300", b"metersPerUnit = 0.01"]))
    if how == "xform":
        op = rng.choice([b"double3 xformOp:scale = (0, 0, 0)", b"double3 xformOp:translate = (nan, 0, 0)",
                         b"double3 xformOp:scale = (1e300, 1, 1)", b"double3 xformOp:scale = (100, 100, 100)"])
        name = op.split(b" ")[1]
        return _insert_after(data, b'    def Skeleton "Skeleton"\n    {\n',
                             b"        " + op + b"\n        uniform token[] xformOpOrder = [\"" + name + b"\"]\n")
    if how == "skelroot":
        return data.replace(b'def SkelRoot "Character"', b'def Xform "Character"')
    if how == "no skeleton":
        return data.replace(b'def Skeleton "Skeleton"', b'def Xform "Skeleton"')
    if how == "two skeletons":
        return data + b'\ndef Skeleton "Other"\n{\n    uniform token[] joints = ["a", "a/b"]\n}\n'
    return data.replace(b"uniform matrix4d[] restTransforms = ", b"matrix4d[] restTransforms.timeSamples = { 0: ", 1).replace(
        b"\n        uniform token[] joints", b" }\n        uniform token[] joints", 1)


USD_MUTATIONS = [t_truncate, t_flip, t_flip_syntax, t_delete_line, t_duplicate_line, t_number, t_number, t_garbage,
                 u_arc, u_arc, u_arc, u_asset_attr, u_asset_attr, u_joints, u_joints, u_matrix, u_matrix, u_influences,
                 u_influences, u_stage, u_stage]


# ---- BVH mutations ----------------------------------------------------------------------------------

def v_many_joints(data, rng):
    k = rng.choice([10_001, 50_000, 300])
    block = b"".join(b"\tJOINT extra%d\n\t{\n\t\tOFFSET 0 1 0\n\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n\t\tEnd Site\n\t\t{\n"
                     b"\t\t\tOFFSET 0 1 0\n\t\t}\n\t}\n" % i for i in range(k))
    head, sep, motion = data.partition(b"MOTION")
    last = head.rstrip().rfind(b"}")
    head = head[:last] + block + head[last:]
    frames = motion.split(b"\n")
    body = [ln + b" 0 0 0" * k if ln.strip() and not ln.startswith((b"Frames", b"Frame Time")) else ln for ln in frames]
    return head + sep + b"\n".join(body)


def v_deep(data, rng):
    depth = rng.choice([600, 100_000, 400])
    opening = b"".join(b"JOINT d%d {\nOFFSET 0 0.1 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n" % i for i in range(depth))
    closing = b"End Site {\nOFFSET 0 0.1 0\n}\n" + b"}\n" * depth
    head, sep, motion = data.partition(b"MOTION")
    last = head.rstrip().rfind(b"}")
    head = head[:last] + opening + closing + head[last:]
    body = [ln + b" 0 0 0" * depth if ln.strip() and not ln.startswith((b"Frames", b"Frame Time")) else ln for ln in motion.split(b"\n")]
    return head + sep + b"\n".join(body)


def v_offsets(data, rng):
    how = rng.choice([b"0.000000 0.000000 0.000000", b"1e9 0 0", b"999999999 999999999 999999999", b"1e-300 0 0"])
    ms = list(re.finditer(rb"OFFSET [^\n]*", data))
    picks = ms if rng.random() < 0.3 else rng.sample(ms, min(3, len(ms)))
    for m in sorted(picks, key=lambda m: -m.start()):
        data = data[:m.start()] + b"OFFSET " + how + data[m.end():]
    return data


def bvh_mutations():
    from benchmarks.baselines import fuzz as reader_fuzz

    base = [lambda d, r, f=f: f(d, r) for f in reader_fuzz.MUTATIONS]
    for f, g in zip(base, reader_fuzz.MUTATIONS):
        f.__name__ = g.__name__
    return base + [v_many_joints, v_deep, v_offsets, v_offsets]


def c_zero_run(data, rng):
    i = rng.randrange(len(data))
    return data[:i] + b"\0" * rng.randint(1, 64) + data[i + 64:]


def c_huge_number(data, rng):
    b = bytearray(data)
    i = rng.randrange(len(b) - 8)
    b[i:i + 8] = struct.pack("<Q", rng.choice([2**63 - 1, 2**32, 2**40, 0xFFFFFFFFFFFFFFFF]))
    return bytes(b)


USDC_MUTATIONS = [t_truncate, t_flip, t_flip, c_zero_run, c_huge_number]


def mutations(fmt: str) -> list:
    return {"gltf": GLTF_MUTATIONS, "usd": USD_MUTATIONS, "bvh": bvh_mutations(), "usdc": USDC_MUTATIONS}[fmt]


# ---- one mutant -------------------------------------------------------------------------------------

def prepare_folder(work: Path, seeds: dict[str, bytes]) -> None:
    """Files beside and outside the mutants' folders that the mutations name: an outside layer and
    buffer (which must be refused), a valid inside layer and buffer, a symlink leading outside, two
    layers that reference each other."""
    work.mkdir(parents=True, exist_ok=True)
    (work / "outside.usda").write_text('#usda 1.0\ndef Xform "X" {}\n')
    (work / "outside.bin").write_bytes(split_glb(seeds["gltf"])[1])


def case_folder(work: Path, k: int, seeds: dict[str, bytes]) -> Path:
    d = work / f"case{k}"
    d.mkdir()
    (d / "inside.usda").write_text('#usda 1.0\ndef Xform "X" {}\n')
    (d / "loop_a.usda").write_text('#usda 1.0\n(\n    subLayers = [@loop_b.usda@]\n)\n')
    (d / "loop_b.usda").write_text('#usda 1.0\n(\n    subLayers = [@loop_a.usda@]\n)\n')
    (d / "notes.txt").write_text("not a layer\n")
    (d / "inside.bin").write_bytes(split_glb(seeds["gltf"])[1])
    (d / "link_out.usda").symlink_to(work / "outside.usda")
    (d / "link_out.bin").symlink_to(work / "outside.bin")
    return d


@dataclass
class Outcome:
    kind: str           # "ok", "refused" or "failure"
    detail: str
    seconds: float
    glb: bytes | None = None      # the glb a loaded mutant wrote (for the Khronos validator, run on many at once)
    source: bytes | None = None   # the mutant itself when it is a glb (its own errors are not the writer's)


def run_case(fmt: str, name: str, data: bytes, folder: Path, motion, rig_name: str) -> Outcome:
    """Load, map, retarget, write (two formats) and read back one mutant in ``folder``; see the module doc."""
    from motiongen.errors import MotiongenError
    from motiongen.exporters import export
    from motiongen.retarget import load_rig, map_joints, retarget

    rig_path = folder / rig_name
    rig_path.write_bytes(data.replace(b"@SELF@", b"@" + rig_name.encode() + b"@"))
    before = set(folder.iterdir())
    out = folder / "out"
    t0 = time.perf_counter()
    written = []
    try:
        try:
            rig = load_rig(rig_path)
            mapping = map_joints(rig)
            anim = retarget(motion, rig, mapping)
            for ext in OUTPUTS[fmt]:
                out.mkdir(exist_ok=True)
                written.append(export(anim, out / f"asset{ext}"))
        except MotiongenError as e:
            dt = time.perf_counter() - t0
            text = str(e)
            leftovers = sorted(p.name for p in set(folder.iterdir()) - before) + (
                sorted(p.name for p in out.iterdir()) if out.exists() else [])
            if "\n" in text:
                return Outcome("failure", f"{name}: a message on several lines: {text[:300]!r}", dt)
            if rig_name not in text:
                return Outcome("failure", f"{name}: the message does not name the file: {type(e).__name__}: {text[:300]}", dt)
            if leftovers:
                return Outcome("failure", f"{name}: refused ({text[:120]}) but left {leftovers}", dt)
            return Outcome("refused", f"{name}: {type(e).__name__}: {text}", dt)
        problem = check_outputs(rig, anim, written, rig_path)
        dt = time.perf_counter() - t0
        if problem:
            return Outcome("failure", f"{name}: written but {problem}", dt)
        extra = sorted(p.name for p in out.iterdir() if p not in written)
        if extra:
            return Outcome("failure", f"{name}: files left in the output folder: {extra}", dt)
        glb = next((p.read_bytes() for p in written if p.suffix == ".glb"), None)
        return Outcome("ok", name, dt, glb, data if fmt == "gltf" else None)
    except Exception as e:  # noqa: BLE001 - what the fuzzer looks for
        tb = traceback.extract_tb(e.__traceback__)[-1]
        return Outcome("failure", f"{name}: {type(e).__name__}: {str(e)[:200]} (at {Path(tb.filename).name}:{tb.lineno})",
                       time.perf_counter() - t0)


def check_outputs(rig, anim, written: list[Path], source: Path) -> str | None:
    """None when every written file reads back with the rig's joint count, every frame and finite
    positions, and the usdchecker validators find nothing in a USD file that they do not find in the
    rig itself (a rig's own flaws, such as a missing defaultPrim, go into its asset: they are not the
    writer's)."""
    import numpy as np

    from motiongen.exporters.readback import read_bvh, read_gltf, read_usd
    from motiongen.pipeline.validate import validate_usd

    for p in written:
        reader = {".glb": read_gltf, ".usda": read_usd, ".bvh": read_bvh}[p.suffix]
        try:
            back = reader(p)
        except Exception as e:  # noqa: BLE001
            return f"{p.name} does not read back: {type(e).__name__}: {str(e)[:200]}"
        if len(back.names) != rig.num_joints:
            return f"{p.name} has {len(back.names)} joints, the rig {rig.num_joints}"
        if back.positions.shape[0] != anim.num_frames:
            return f"{p.name} has {back.positions.shape[0]} frames, the animation {anim.num_frames}"
        if not np.isfinite(back.positions).all():
            return f"{p.name} reads back with non-finite joint positions"
        if p.suffix == ".usda":
            try:
                own = {i.split(":", 1)[0] for i in validate_usd(source)} if source.suffix in (".usda", ".usdc") else set()
            except Exception:  # noqa: BLE001 - the validators cannot read the rig itself: every issue counts
                own = set()
            try:
                issues = [i for i in validate_usd(p) if i.split(":", 1)[0] not in own]
            except Exception as e:  # noqa: BLE001
                return f"{p.name}: usdchecker cannot read it: {type(e).__name__}: {str(e)[:200]}"
            if issues:
                return f"{p.name}: usdchecker: {issues[0][:200]}"
    return None


#: glTF-Validator codes that are warnings (the report's messages mix errors and warnings)
_WARNINGS = {"NODE_SKINNED_MESH_NON_ROOT", "NODE_SKINNED_MESH_LOCAL_TRANSFORMS", "UNUSED_OBJECT", "DATA_URI_GLB",
             "BUFFER_GLB_CHUNK_TOO_BIG", "NODE_EMPTY", "UNSUPPORTED_EXTENSION", "IMAGE_UNRECOGNIZED_FORMAT"}


def _warnings_only(messages: list[str], report: dict) -> bool:
    return all(m.split(" ", 1)[0] in _WARNINGS for m in messages)


def validate_glbs(totals: "Totals", work: Path, batch: int = 200) -> int:
    """Runs the Khronos glTF-Validator on the glbs the loaded mutants wrote; each file with errors that
    its mutant (a glb rig) does not have itself is a failure. Returns how many were validated (0 when
    the validator is not installed)."""
    from motiongen.pipeline.validate import gltf_validator_dir, validate_gltf

    if gltf_validator_dir(Path(__file__).resolve().parents[1]) is None or not totals.glbs:
        return 0
    folder = work / "glb"
    folder.mkdir(parents=True, exist_ok=True)
    for start in range(0, len(totals.glbs), batch):
        chunk = totals.glbs[start:start + batch]
        paths, sources = [], []
        for k, (fmt, name, data, source) in enumerate(chunk):
            paths.append(folder / f"{start + k}.glb")
            paths[-1].write_bytes(data)
            sources.append(None if source is None else folder / f"{start + k}-source.glb")
            if source is not None:
                sources[-1].write_bytes(source)
        report = validate_gltf(paths + [p for p in sources if p], gltf_validator_dir(Path(__file__).resolve().parents[1]))
        for p, src, (fmt, name, _, _) in zip(paths, sources, chunk):
            codes = lambda r: {m.split(" ", 1)[0] for m in r["messages"] if r["errors"]}   # noqa: E731
            own = codes(report[str(src)]) if src else set()
            new = [m for m in report[str(p)]["messages"] if m.split(" ", 1)[0] not in own]
            if report[str(p)]["errors"] and new and not _warnings_only(new, report[str(p)]):
                totals.failures.append((fmt, f"{name}: the written glb has glTF-Validator errors its rig does not have: "
                                              f"{'; '.join(new[:2])[:300]}"))
                totals.ok[fmt] -= 1
    shutil.rmtree(folder, ignore_errors=True)
    return len(totals.glbs)


# ---- many mutants -----------------------------------------------------------------------------------

@dataclass
class Totals:
    tried: Counter = field(default_factory=Counter)
    ok: Counter = field(default_factory=Counter)
    refused: Counter = field(default_factory=Counter)
    failures: list = field(default_factory=list)    # (format, detail)
    slowest: dict = field(default_factory=dict)     # format -> (seconds, detail)
    reasons: dict = field(default_factory=dict)     # format -> Counter of refusal reasons (file name removed)
    glbs: list = field(default_factory=list)        # (format, mutation, bytes) of the glbs loaded mutants wrote

    def add(self, fmt: str, outcome: Outcome, limit: float = SLOW_S) -> None:
        self.tried[fmt] += 1
        if outcome.kind == "failure":
            self.failures.append((fmt, outcome.detail))
        elif outcome.seconds > limit:
            self.failures.append((fmt, f"slow: {outcome.seconds:.1f} s: {outcome.detail[:200]}"))
        elif outcome.kind == "ok":
            self.ok[fmt] += 1
            if outcome.glb is not None:
                self.glbs.append((fmt, outcome.detail, outcome.glb, outcome.source))
        else:
            self.refused[fmt] += 1
            reason = re.sub(r"\S*rig\d+\.\w+", "<rig>", outcome.detail.split(": ", 1)[1])
            self.reasons.setdefault(fmt, Counter())[re.sub(r"\d+", "N", reason)[:110]] += 1
        if outcome.seconds > self.slowest.get(fmt, (-1.0, ""))[0]:
            self.slowest[fmt] = (outcome.seconds, outcome.detail[:160])

    def table(self) -> str:
        rows = [f"{'format':<6} {'tried':>6} {'loaded ok':>9} {'refused':>8} {'failures':>8} {'(outside)':>9}  slowest"]
        for fmt in self.tried:
            fails = [d for f, d in self.failures if f == fmt]
            outside = sum(1 for d in fails if any(k in d for k in KNOWN_OUTSIDE))
            s, d = self.slowest.get(fmt, (0.0, ""))
            rows.append(f"{fmt:<6} {self.tried[fmt]:>6} {self.ok[fmt]:>9} {self.refused[fmt]:>8} {len(fails):>8} {outside:>9}  "
                        f"{s:.2f} s ({d[:90]})")
        return "\n".join(rows)


def mutants(fmt: str, base: bytes, n: int, rng: random.Random):
    """``n`` mutants of ``base``: (mutation name, bytes); a mutation that raises on this input is retried."""
    ops = mutations(fmt)
    made = 0
    while made < n:
        op = rng.choice(ops)
        try:
            data = op(base, rng)
        except Exception:  # noqa: BLE001 - the mutation does not apply to this input (e.g. nothing to replace)
            continue
        made += 1
        yield op.__name__, data


def fuzz_in_process(seeds: dict[str, bytes], motion, n: int, work: Path, *, seed: int = 0, formats=FORMATS,
                    totals: Totals | None = None, limit: float = SLOW_S) -> Totals:
    """``n`` mutants per format, each in its own folder under ``work``, in this process."""
    rng = random.Random(seed)
    totals = totals or Totals()
    prepare_folder(work, seeds)
    k = 0
    for fmt in formats:
        for name, data in mutants(fmt, seeds[fmt], n, rng):
            folder = case_folder(work, k, seeds)
            totals.add(fmt, run_case(fmt, name, data, folder, motion, f"rig{k}{EXT[fmt]}"), limit)
            shutil.rmtree(folder, ignore_errors=True)
            k += 1
    return totals


_MOTION = None


def _worker_case(args):
    fmt, name, data, folder, rig_name = args
    return run_case(fmt, name, data, Path(folder), _MOTION, rig_name)


def fuzz_isolated(seeds, motion, n: int, work: Path, *, seed: int, formats, timeout: float, limit: float, keep: bool) -> Totals:
    """As :func:`fuzz_in_process`, each mutant in a worker process: a mutant past ``timeout`` seconds (a
    hang) or one that kills its worker (a crash in native code) is a failure, and the worker is replaced."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor
    from concurrent.futures import TimeoutError as FutureTimeout
    from concurrent.futures.process import BrokenProcessPool

    global _MOTION
    _MOTION = motion
    ctx = mp.get_context("fork")
    pool = ProcessPoolExecutor(1, mp_context=ctx)
    rng = random.Random(seed)
    totals = Totals()
    prepare_folder(work, seeds)
    k = 0
    for fmt in formats:
        t0 = time.perf_counter()
        for name, data in mutants(fmt, seeds[fmt], n, rng):
            folder = case_folder(work, k, seeds)
            rig_name = f"rig{k}{EXT[fmt]}"
            future = pool.submit(_worker_case, (fmt, name, data, str(folder), rig_name))
            try:
                outcome = future.result(timeout=timeout)
            except FutureTimeout:
                outcome = Outcome("failure", f"{name}: hang: no result after {timeout:g} s", timeout)
                for p in list(pool._processes.values()):
                    p.kill()
                pool.shutdown(wait=True, cancel_futures=True)
                pool = ProcessPoolExecutor(1, mp_context=ctx)
            except BrokenProcessPool:
                outcome = Outcome("failure", f"{name}: the worker died (a crash in native code?)", 0.0)
                pool = ProcessPoolExecutor(1, mp_context=ctx)
            totals.add(fmt, outcome, limit)
            if outcome.kind == "failure" and keep:
                (work / "failures").mkdir(exist_ok=True)
                shutil.copy(folder / rig_name, work / "failures" / rig_name)
            shutil.rmtree(folder, ignore_errors=True)
            k += 1
        print(f"  {fmt}: {n} mutants in {time.perf_counter() - t0:.1f} s", flush=True)
    pool.shutdown()
    return totals


def main():
    from benchmarks._common import machine

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mutants", type=int, default=1000, help="mutants per format")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--formats", default=",".join(FORMATS))
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds before a mutant counts as a hang")
    ap.add_argument("--slow", type=float, default=SLOW_S, help="seconds before a mutant counts as slow")
    ap.add_argument("--keep", help="folder to keep the failing mutants in (default: none kept)")
    args = ap.parse_args()
    formats = tuple(f for f in args.formats.split(",") if f)
    print(f"machine: {machine()}")
    with tempfile.TemporaryDirectory(prefix="rig-fuzz-") as tmp:
        work = Path(args.keep) if args.keep else Path(tmp)
        seeds = seed_rigs(Path(tmp) / "seeds")
        motion = test_motion()
        t0 = time.perf_counter()
        totals = fuzz_isolated(seeds, motion, args.mutants, work / "cases", seed=args.seed, formats=formats,
                               timeout=args.timeout, limit=args.slow, keep=bool(args.keep))
        validated = validate_glbs(totals, work)
        dt = time.perf_counter() - t0
    print(f"glTF-Validator: {validated} written glbs checked" if validated else "glTF-Validator not installed: written glbs "
          "not validated")
    print(f"{sum(totals.tried.values())} mutants in {dt:.1f} s (seed {args.seed}; a failure: a crash, traceback, wrong "
          f"exception type, message on several lines or without the file, hang over {args.timeout:g} s, slower than "
          f"{args.slow:g} s, bad output or file left behind; '(outside)': of them, those whose cause is outside the "
          "loaders, KNOWN_OUTSIDE)")
    print(totals.table())
    for fmt, reasons in totals.reasons.items():
        print(f"{fmt}: most common refusals:")
        for reason, count in reasons.most_common(8):
            print(f"  {count:5d}  {reason}")
    for fmt, detail in totals.failures[:30]:
        outside = " (outside the loaders)" if any(k in detail for k in KNOWN_OUTSIDE) else ""
        print(f"  FAILURE{outside} {fmt}: {detail[:400]}")
    return 1 if totals.failures else 0


if __name__ == "__main__":
    sys.exit(main())

"""glTF specifics: Khronos validator (0 errors, 0 warnings), document layout, skinning via the IBMs."""

from __future__ import annotations

import json

import numpy as np
import pytest
from tests.exporters.exporter_fixtures import gltf_validator_missing, random_motion, validate_gltf

import pygltflib  # a required dependency: a missing one fails, never skips

from motiongen.core import Motion, Skeleton, global_transforms  # noqa: E402
from motiongen.exporters import export  # noqa: E402
from motiongen.exporters.mesh import body_mesh, skinned_vertices  # noqa: E402
from motiongen.exporters.readback import gltf_accessor, gltf_skinned_points, read_gltf  # noqa: E402


def _many_joint_motion(n: int = 300) -> Motion:
    """A chain-of-chains skeleton with more than 256 joints (JOINTS_0 as UNSIGNED_SHORT)."""
    parents = [-1] + [0 if j % 10 == 1 else j - 1 for j in range(1, n)]
    offsets = np.zeros((n, 3))
    for j in range(1, n):
        offsets[j] = [0.02 * np.cos(j), 0.05, 0.02 * np.sin(j)] if j % 10 != 1 else [0.1 * np.cos(j), 0.0, 0.1 * np.sin(j)]
    sk = Skeleton(tuple(f"j{j}" for j in range(n)), np.array(parents), offsets)
    return random_motion(sk, frames=3, large=False)


@pytest.fixture(scope="module")
def validated(tmp_path_factory, skeletons):
    """Every glTF variant, written once and validated in one node run."""
    reason = gltf_validator_missing()
    if reason:
        pytest.skip(reason)
    d = tmp_path_factory.mktemp("gltf")
    paths = []
    for name in ("small", "export23", "cmu31"):
        for tr in (False, True):
            m = random_motion(skeletons[name], frames=8, seed=1, translations=tr)
            for ext in (".glb", ".gltf"):
                paths.append(export(m, d / f"{name}-{tr}{ext}"))
                paths.append(export(m, d / f"{name}-{tr}-bare{ext}", mesh=None))
    paths.append(export(random_motion(skeletons["small"], frames=1), d / "one-frame.glb"))
    paths.append(export(_many_joint_motion(), d / "many-joints.glb"))
    return validate_gltf(paths)


def test_khronos_validator_reports_no_errors_and_no_warnings(validated):
    assert len(validated) == 26
    bad = {p: r["messages"] for p, r in validated.items() if r["errors"] or r["warnings"]}
    assert bad == {}


def test_khronos_validator_does_catch_problems(tmp_path, skeletons):
    """The validator run is live: un-normalised weights are reported as an error."""
    if gltf_validator_missing():
        pytest.skip(gltf_validator_missing())

    def break_weights(gltf):
        acc = gltf.accessors[gltf.meshes[0].primitives[0].attributes.WEIGHTS_0]
        view = gltf.bufferViews[acc.bufferView]
        blob = bytearray(gltf.binary_blob())
        w = np.frombuffer(bytes(blob[view.byteOffset:view.byteOffset + view.byteLength]), np.float32) * 2
        blob[view.byteOffset:view.byteOffset + view.byteLength] = w.tobytes()
        gltf.set_binary_blob(bytes(blob))

    path = export(random_motion(skeletons["small"], frames=2), tmp_path / "bad.glb", on_document=break_weights)
    report = validate_gltf([path])[str(path)]
    assert report["errors"] + report["warnings"] > 0


def test_document_layout(tmp_path, skeletons):
    motion = random_motion(skeletons["export23"], frames=10, fps=30.0, name="walk")
    path = export(motion, tmp_path / "walk.gltf", metadata={"seed": 7})
    raw = json.loads(path.read_text())
    assert raw["buffers"][0]["uri"].startswith("data:application/octet-stream;base64,")
    gltf = pygltflib.GLTF2.load(str(path))
    J = motion.skeleton.num_joints
    assert gltf.asset.version == "2.0" and gltf.asset.generator.startswith("motiongen")
    assert gltf.asset.extras["seed"] == 7 and gltf.asset.extras["fps"] == 30.0
    assert [n.name for n in gltf.nodes[:J]] == list(motion.skeleton.names)
    np.testing.assert_allclose([gltf.nodes[j].translation for j in range(J)], motion.skeleton.offsets, atol=1e-12)
    skin = gltf.skins[0]
    assert skin.joints == list(range(J)) and skin.skeleton == 0
    ibm = gltf_accessor(gltf, skin.inverseBindMatrices, path).reshape(J, 4, 4).transpose(0, 2, 1)
    np.testing.assert_allclose(ibm[:, :3, 3], -motion.skeleton.rest_positions(), atol=1e-6)  # translation column
    np.testing.assert_allclose(ibm[:, 3], np.tile([0, 0, 0, 1], (J, 1)))
    mesh_node = gltf.nodes[J]
    assert mesh_node.skin == 0 and mesh_node.mesh == 0 and mesh_node.translation is None
    assert gltf.scenes[gltf.scene].nodes == [0, J]
    prim = gltf.meshes[0].primitives[0]
    assert gltf.accessors[prim.attributes.JOINTS_0].componentType == 5121
    assert gltf.accessors[prim.attributes.POSITION].min is not None
    w = gltf_accessor(gltf, prim.attributes.WEIGHTS_0, path)
    np.testing.assert_allclose(w.sum(axis=1), 1.0, atol=1e-6)

    anim = gltf.animations[0]
    assert anim.name == "walk"
    paths = [(c.target.node, c.target.path) for c in anim.channels]
    assert (0, "translation") in paths and all((j, "rotation") in paths for j in range(J))
    assert sum(p == "translation" for _, p in paths) == 1  # only the root moves without joint_translations
    inputs = {anim.samplers[c.sampler].input for c in anim.channels}
    assert len(inputs) == 1
    acc = gltf.accessors[inputs.pop()]
    np.testing.assert_allclose(gltf_accessor(gltf, gltf.accessors.index(acc), path)[:, 0], np.arange(10) / 30.0, atol=1e-7)
    assert acc.min == [0.0] and acc.max[0] == pytest.approx(9 / 30.0)
    assert all(s.interpolation == "LINEAR" for s in anim.samplers)


def test_bare_skeleton_has_no_skin(tmp_path, skeletons):
    motion = random_motion(skeletons["small"], frames=3)
    gltf = pygltflib.GLTF2.load(str(export(motion, tmp_path / "bare.glb", mesh=None)))
    assert not gltf.skins and not gltf.meshes and len(gltf.nodes) == motion.skeleton.num_joints


@pytest.mark.parametrize("ext", [".glb", ".gltf"])
def test_skinning_through_the_inverse_bind_matrices(tmp_path, skeletons, ext):
    """Skinning with the file's IBMs and node FK equals our blend skinning: catches IBMs that are
    not inverted or not column-major."""
    motion = random_motion(skeletons["cmu31"], frames=3, seed=9)
    path = export(motion, tmp_path / f"skin{ext}")
    g_rot, g_pos = global_transforms(motion)
    body = body_mesh(motion.skeleton)
    for i in range(motion.num_frames):
        expected = skinned_vertices(body, motion.skeleton, g_rot[i], g_pos[i])
        assert np.abs(gltf_skinned_points(path, i) - expected).max() < 1e-4


def test_many_joints_use_unsigned_short(tmp_path):
    motion = _many_joint_motion()
    path = export(motion, tmp_path / "many.glb")
    gltf = pygltflib.GLTF2.load(str(path))
    assert gltf.accessors[gltf.meshes[0].primitives[0].attributes.JOINTS_0].componentType == 5123
    from motiongen.core import positions

    assert np.abs(read_gltf(path).positions - positions(motion)).max() < 1e-4


@pytest.mark.parametrize("case", ["mesh", "no mesh", "joint translations", "loop", "unnamed"])
def test_the_fast_glb_path_writes_pygltflibs_bytes(skeletons, tmp_path, case):
    """Without an on_document hook a .glb is assembled from the static part (nodes, body mesh, skin)
    serialised once per skeleton and mesh; it must equal, byte for byte, what pygltflib writes from the
    whole document (a pass-through hook takes that path)."""
    import motiongen

    if case == "loop":
        motion = motiongen.generate(count=1, seconds=2, seed=2, kind="walk", loop=True)[0]
    else:
        motion = random_motion(skeletons["small"], frames=9, seed=5, translations=case == "joint translations",
                               name="" if case == "unnamed" else "clip")
    mesh = None if case == "no mesh" else "default"
    meta = {"seed": 1, "nothing": None, "empty": [], "nested": {"a": [], "b": "<x>"}}
    for _ in range(2):   # the second time from the cache
        fast = export(motion, tmp_path / "fast.glb", mesh=mesh, metadata=meta, overwrite=True)
        slow = export(motion, tmp_path / "slow.glb", mesh=mesh, metadata=meta, overwrite=True, on_document=lambda doc: doc)
        assert fast.read_bytes() == slow.read_bytes()


def test_a_plain_glb_export_takes_the_fast_path(skeletons, tmp_path, monkeypatch):
    """The byte comparison above would pass if the fast path were never taken: a plain .glb export
    must be written from :func:`motiongen.exporters.gltf.fast_bytes` (assembled by ``assemble_glb``),
    while an on_document hook or a .gltf takes the document path."""
    from motiongen.exporters import gltf

    calls = []

    def spy(*args, **kwargs):
        data = real(*args, **kwargs)
        calls.append(data)
        return data

    real = gltf.assemble_glb
    monkeypatch.setattr(gltf, "assemble_glb", spy)
    motion = random_motion(skeletons["small"], frames=4, seed=3)
    path = export(motion, tmp_path / "plain.glb")
    assert len(calls) == 1 and calls[0] == path.read_bytes()
    export(motion, tmp_path / "hooked.glb", on_document=lambda doc: doc)
    export(motion, tmp_path / "plain.gltf")
    assert len(calls) == 1

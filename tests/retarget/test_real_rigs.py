"""Retargeting on rigs and takes that motiongen did not write (tests/data/rigs: public characters, other studios'
mocap, Blender's own metarig): every humanoid maps, feet stay on the floor by the rig's own skinned mesh, and any
humanoid take goes onto a character with its own directions."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.clips import build_request, make_clips, rig_target
from motiongen.errors import ValidationError
from motiongen.retarget import load_rig, map_joints
from motiongen.retarget.quality import rig_quality
from motiongen.retarget.solve import retarget_many
from motiongen.schemas.job import AssetGroup

RIGS = Path(__file__).resolve().parents[1] / "data" / "rigs"
BVH_TAKES = sorted(RIGS.glob("*.bvh"))
CHARACTERS = {"quaternius_superhero.glb": None, "blender_rigify_basic.glb": None, "cesiumman.glb": "cesiumman.map.yaml",
              "blender_tpose_cm.usdc": None}


@pytest.mark.parametrize("path", BVH_TAKES, ids=lambda p: p.stem)
def test_every_bvh_convention_maps(path):
    """Seven conventions: Biovision classic and MotionBuilder, CMU variants, Mixamo names with a line for a rest
    pose, Z-up files (Meta FAIR, MakeHuman in decimetres, Blender's exporter): no false refusal."""
    rig = load_rig(path)
    mapping = map_joints(rig)
    assert {"Hips", "Head", "LeftFoot", "RightHand"} <= set(mapping.joints)
    P = rig.rest_positions()
    jm = mapping.joints
    assert P[jm["Head"], 1] > P[jm["Hips"], 1] > P[jm["LeftFoot"], 1]   # standing on +Y after the rig's own axes are read


@pytest.mark.parametrize("name", CHARACTERS)
def test_real_characters_map_and_a_quadruped_is_refused(name):
    mapping = map_joints(load_rig(RIGS / name), None if CHARACTERS[name] is None else RIGS / CHARACTERS[name])
    assert len(mapping.joints) >= 19
    with pytest.raises(ValidationError, match="not humanoid"):
        map_joints(load_rig(RIGS / "fox.glb"))     # biped names (LeftUpperArm, LeftHand) on four legs


@pytest.fixture(scope="module")
def clips():
    out = []
    for kind, seed in (("walk", 3), ("run", 4), ("jump", 3), ("boxing", 4)):
        out += [(kind, c) for c in make_clips(build_request(AssetGroup(kind=[kind], seconds=3)), [seed])]
    return out


@pytest.mark.parametrize("name", ["quaternius_superhero.glb", "blender_rigify_basic.glb"])
def test_feet_on_a_real_characters_mesh(name, clips):
    """Measured with the rig's own skinning: no vertex more than 1 cm under the floor on 98 % of frames nor 2 cm on
    any; the foot's pitch follows the source's from each one's own flat foot; the ball does not slide more than the
    source's; limbs keep the source's directions; the toes bend at push-off (they were fixed at one angle)."""
    from motiongen.retarget.body import rig_body_mesh

    target = rig_target(RIGS / name)
    rig, mapping = target.rig, target.mapping
    body = rig_body_mesh(rig)
    anims = retarget_many([(c.motion, c.contacts) for _, c in clips], rig, mapping)
    toe = mapping.joints["LeftToeBase"]
    bends = []
    for (kind, clip), anim in zip(clips, anims):
        q = rig_quality(clip.motion, anim, mapping, clip.contacts, body)
        assert q["mesh_below_1cm_share"] <= 0.02 and q["mesh_lowest_m"] >= -0.02, (kind, q)
        assert q["angle_median_deg"] <= 2.0 and q["angle_max_deg"] <= 10.0, (kind, q)
        assert q["foot_pitch_median_deg"] <= 5.0 and q["foot_pitch_max_deg"] <= 20.0, (kind, q)
        assert q["skating_rig_mps"] <= 1.1 * q["skating_source_mps"] + 0.01, (kind, q)
        bends.append(np.degrees(2 * np.arccos(np.clip(np.abs(np.sum(anim.rotations[:, toe] * rig.rest_q[toe], -1)), 0, 1))))
    bends = np.concatenate(bends)
    assert bends.max() > 15.0 and np.median(bends) < 1.0   # bent at push-off, at rest otherwise


def test_any_humanoid_take_onto_a_character(tmp_path):
    """convert of every BVH convention onto a real character: the character's limbs take the take's own directions
    (its forward kinematics), median within 3 degrees."""
    from motiongen.retarget.solve import retarget
    from motiongen.clips.takes import source_motion, take_positions

    target = rig_target(RIGS / "quaternius_superhero.glb")
    pairs = [(s + a, s + b) for s in ("Left", "Right") for a, b in (("UpLeg", "Leg"), ("Leg", "Foot"), ("Arm", "ForeArm"),
                                                                     ("ForeArm", "Hand"))]
    for path in BVH_TAKES:
        motion, _ = source_motion(path)
        _, take_map, P, _ = take_positions(path)
        Q = retarget(motion, target.rig, target.mapping).positions()
        angles = []
        for a, b in pairs:
            s = P[:, take_map.joints[b]] - P[:, take_map.joints[a]]
            r = Q[:, target.mapping.joints[b]] - Q[:, target.mapping.joints[a]]
            angles.append(np.degrees(np.arccos(np.clip(np.sum(s * r, -1) / np.linalg.norm(s, axis=-1) / np.linalg.norm(r, axis=-1), -1, 1))))
        assert np.median(np.concatenate(angles)) <= 3.0, path.name
    res = CliRunner().invoke(cli, ["convert", str(RIGS / "assimp_boxing_toes.bvh"), str(tmp_path / "boxer.glb"),
                                   "--rig", str(RIGS / "quaternius_superhero.glb")])
    assert res.exit_code == 0, res.output
    assert "source assimp_boxing_toes.bvh: mapped by names" in res.output and "LeftArm=LeftShoulder" in res.output
    assert load_rig(tmp_path / "boxer.glb").names == target.rig.names

"""Helpers of the FBX tests: what an FBX file states (Blender's own fbx2json.py, a plain binary-FBX parser
that needs no bpy session), joint positions compared after one fitted uniform scale, limb directions."""

from __future__ import annotations

import json
import shutil
import subprocess
from collections import Counter
from pathlib import Path

import numpy as np

from motiongen.blender import bpy_python


def run_cli(args, capsys) -> tuple[int, str, str]:
    """Run the console entry point in-process; returns (exit code, stdout, stderr)."""
    import pytest

    from motiongen.cli import main

    with pytest.raises(SystemExit) as e:
        main([str(a) for a in args])
    out, err = capsys.readouterr()
    return e.value.code, out, err


def _fbx2json_script() -> str:
    python, _ = bpy_python()
    code = "import os, bpy, io_scene_fbx; print(os.path.join(os.path.dirname(io_scene_fbx.__file__), 'fbx2json.py'))"
    return subprocess.run([python, "-I", "-c", code], capture_output=True, text=True, check=True).stdout.strip().splitlines()[-1]


def fbx_facts(path: Path, workdir: Path) -> dict:
    """GlobalSettings (axes, units, time mode), object counts by class and type, the takes, user properties."""
    copy = Path(workdir) / (Path(path).stem + "_facts.fbx")
    shutil.copyfile(path, copy)
    python, _ = bpy_python()
    subprocess.run([python, "-I", _fbx2json_script(), str(copy)], capture_output=True, check=True)
    doc = json.loads(copy.with_suffix(".json").read_text())
    top = {c[0]: c for c in doc}
    settings = {p[1][0]: p[1][-1] for p in next(c for c in top["GlobalSettings"][3] if c[0] == "Properties70")[3]}
    counts = Counter((o[0], o[1][2] if len(o[1]) > 2 else "") for o in top["Objects"][3])
    models, user = {}, {}
    for o in top["Objects"][3]:
        if o[0] == "Model":
            name = o[1][1].rsplit("::", 1)[0]   # fbx2json writes "Name::Class"
            models[name] = o[1][2]
            props = [c for c in o[3] if c[0] == "Properties70"]
            for p in props[0][3] if props else []:
                if "U" in str(p[1][3]):
                    user.setdefault(name, {})[p[1][0]] = p[1][-1]
    stacks = [o[1][1].rsplit("::", 1)[0] for o in top["Objects"][3] if o[0] == "AnimationStack"]
    return {"settings": settings, "counts": counts, "models": models, "user": user, "stacks": stacks}


def fitted_error(P: np.ndarray, Q: np.ndarray) -> tuple[float, float]:
    """(the uniform scale k that best maps P onto Q, the largest |k P - Q|)."""
    k = float((P * Q).sum() / (P * P).sum())
    return k, float(np.abs(k * P - Q).max())


def figure_height(P: np.ndarray) -> float:
    """Height of the figure at frame 0 (highest joint minus lowest)."""
    return float(P[0, :, 1].max() - P[0, :, 1].min())


def limb_angles(P: np.ndarray, Q: np.ndarray, names_p, names_q, limbs) -> np.ndarray:
    """(T, L) degrees between the limb directions of two positions arrays (joints by name)."""
    ip = {n: i for i, n in enumerate(names_p)}
    iq = {n: i for i, n in enumerate(names_q)}

    def dirs(X, idx):
        d = np.stack([X[:, idx[b]] - X[:, idx[a]] for a, b in limbs], 1)
        return d / np.linalg.norm(d, axis=-1, keepdims=True)

    c = (dirs(P, ip) * dirs(Q, iq)).sum(-1)
    return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))


#: the Unreal-named limbs of the Quaternius character
UE_LIMBS = (("upperarm_l", "lowerarm_l"), ("lowerarm_l", "hand_l"), ("upperarm_r", "lowerarm_r"), ("lowerarm_r", "hand_r"),
            ("thigh_l", "calf_l"), ("calf_l", "foot_l"), ("foot_l", "ball_l"), ("thigh_r", "calf_r"), ("calf_r", "foot_r"),
            ("foot_r", "ball_r"), ("clavicle_l", "upperarm_l"), ("clavicle_r", "upperarm_r"), ("pelvis", "spine_02"),
            ("spine_02", "neck_01"), ("neck_01", "Head"))

"""Checking written assets with the official validators.

* USD: the validators of usd-core's ``pxr.UsdValidation`` registry that ``usdchecker`` runs (core,
  UsdGeom, UsdSkel, UsdUtils and the usdz package rules). The pip wheel ships no ``usdchecker``
  binary; this is the same framework.
* glTF: the Khronos glTF-Validator (npm package ``gltf-validator``, installed by ``make test`` into
  ``node_modules``), run with node.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

USD_VALIDATOR_KEYWORDS = {"UsdCoreValidators", "UsdGeomValidators", "UsdSkelValidators", "UsdUtilsValidators", "UsdzValidators"}

_NODE_SCRIPT = r"""
const v = require(process.argv[1]);
const fs = require('fs');
const paths = JSON.parse(fs.readFileSync(0, 'utf8'));
(async () => {
  const out = {};
  for (const p of paths) {
    const r = await v.validateBytes(new Uint8Array(fs.readFileSync(p)), {maxIssues: 100});
    out[p] = {errors: r.issues.numErrors, warnings: r.issues.numWarnings,
              messages: r.issues.messages.filter(m => m.severity <= 1).map(m => `${m.code} ${m.pointer || ''}: ${m.message}`)};
  }
  process.stdout.write(JSON.stringify(out));
})().catch(e => { console.error(String(e)); process.exit(2); });
"""


def gltf_validator_dir(start: Path | None = None) -> Path | None:
    """The installed ``node_modules/gltf-validator`` (searched upward from ``start`` and the CWD), or None."""
    if shutil.which("node") is None:
        return None
    roots = [Path(start or Path.cwd()).resolve(), Path(__file__).resolve()]
    for root in roots:
        for folder in [root, *root.parents]:
            cand = folder / "node_modules" / "gltf-validator"
            if (cand / "package.json").is_file():
                return cand
    return None


def validate_gltf(paths: list[Path], validator: Path | None = None) -> dict[str, dict]:
    """Khronos validator report per file: {path: {errors, warnings, messages}}; one node process."""
    validator = validator or gltf_validator_dir()
    if validator is None:
        raise FileNotFoundError("the Khronos glTF-Validator is not installed (needs node and `npm install gltf-validator`)")
    proc = subprocess.run(["node", "-e", _NODE_SCRIPT, str(validator)], input=json.dumps([str(p) for p in paths]),
                          capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"glTF validator failed: {proc.stderr.strip()}")
    return json.loads(proc.stdout)


def validate_usd(path: Path) -> list[str]:
    """Errors and warnings that the usdchecker validators report for a USD file (empty when clean)."""
    from pxr import Usd, UsdValidation

    registry = UsdValidation.ValidationRegistry()
    names = [md.name for md in registry.GetAllValidatorMetadata() if USD_VALIDATOR_KEYWORDS & set(md.GetKeywords())]
    if len(names) < 10:  # an empty registry would make every file look clean
        raise RuntimeError(f"expected the standard usdchecker validators in pxr.UsdValidation, found {names}")
    validators = registry.GetOrLoadValidatorsByName(names)
    stage = Usd.Stage.Open(str(path))
    issues = UsdValidation.ValidationContext(validators).Validate(stage)
    bad = (UsdValidation.ValidationErrorType.Error, UsdValidation.ValidationErrorType.Warn)
    return [f"{e.GetName()}: {e.GetMessage()}" for e in issues if e.GetType() in bad]

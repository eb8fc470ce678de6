"""Every way a clip is made and written gives the bytes recorded in tests/data/golden.json.

The set (``tests/golden_cases.py``): plain, kind, sequence, prompt, loop, in-place, the three models,
every format, glTF/USD/BVH rigs, a job whole, in shards and with workers, the Python API, ``sample``,
``ik`` and ``convert``. A change meant to alter outputs rerecords them with
``.venv/bin/python -m tests.golden_cases --record`` and says so."""

import json

import pytest

from tests.golden_cases import FINGERPRINT_KEY, GOLDEN, math_fingerprint, run_cases


def test_every_output_has_its_recorded_bytes(tmp_path):
    recorded = json.loads(GOLDEN.read_text())
    if recorded.pop(FINGERPRINT_KEY) != math_fingerprint():
        pytest.skip("golden bytes were recorded on a CPU whose floating-point libraries compute other bits "
                    "(tests/golden_cases.py math_fingerprint); this machine's determinism is tested by test_genmm_determinism")
    made = run_cases(tmp_path)
    assert sorted(made) == sorted(recorded), "the set of outputs changed"
    differ = sorted(k for k in recorded if made[k] != recorded[k])
    assert not differ, f"{len(differ)} of {len(recorded)} outputs changed bytes: {differ[:20]}"

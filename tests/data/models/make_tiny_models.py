"""Rebuild ``vrnn-tiny.pt``, the tiny trained VRNN the pipeline tests run (so no test trains one).

    .venv/bin/python -m tests.data.models.make_tiny_models

One epoch on the synthetic dataset of ``tests/models/_tiny_models.py`` (window 16, batch 8, one
thread): a real checkpoint of the real training loop, small and fast to sample.
"""

import shutil
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> Path:
    from motiongen.models import train
    from tests.models._tiny_models import write_dataset

    with tempfile.TemporaryDirectory() as tmp:
        data = write_dataset(Path(tmp) / "data.npz")
        train("vrnn", data=data, out=Path(tmp) / "vrnn-tiny", epochs=1, overrides=("window=16", "batch_size=8"), progress=False,
              threads=1, log=lambda *a, **k: None)
        shutil.copyfile(Path(tmp) / "vrnn-tiny" / "model.pt", HERE / "vrnn-tiny.pt")
    return HERE / "vrnn-tiny.pt"


if __name__ == "__main__":
    print(main())

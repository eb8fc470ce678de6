"""Take indexes the text tests match prompts against: a small take list written here (a user's own
subset.tsv), the shipped genmm bank's 200 takes, and the full shared subset.tsv (260 takes) when present."""

from pathlib import Path

import pytest

from motiongen.text import TakeIndex

SHARED_SUBSET = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "cmu" / "subset.tsv"
PROMPTS = Path(__file__).resolve().parent / "prompts.yaml"

#: a user's own take list: (id, tags, description, seconds), descriptions as CMU writes them
SMALL_TAKES = [
    ("t_walk1", "walk", "walk", 40.0),
    ("t_walk2", "walk", "walk, veer left", 12.0),
    ("t_sneak", "walk", "walk stealthily", 8.0),
    ("t_run1", "run", "run/jog", 35.0),
    ("t_run2", "run", "Run Left", 6.0),
    ("t_jump", "jump", "jump", 20.0),
    ("t_hop", "jump", "jump up and down, hop on one foot", 17.0),
    ("t_climb", "everyday", "climb 3 steps", 10.0),
    ("t_wave", "everyday", "direct traffic, wave, point", 31.0),
    ("t_box", "boxing", "boxing", 45.0),
    ("t_sit", "everyday", "sit on high stool, stand up", 18.0),
    ("t_kick", "sports", "soccer - kick ball", 5.0),
    ("t_scoop", "everyday", "bend over, scoop up, rise, lift arm", 18.6),
    ("t_zombie", "pantomime", "zombie walk", 9.0),
]


def write_tsv(path: Path, rows) -> Path:
    lines = ["motion_id\ttags\tdescription\tseconds"] + [f"{i}\t{t}\t{d}\t{s}" for i, t, d, s in rows]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


@pytest.fixture(scope="session")
def small_index(tmp_path_factory) -> TakeIndex:
    return TakeIndex.from_tsv(write_tsv(tmp_path_factory.mktemp("takes") / "takes.tsv", SMALL_TAKES))


@pytest.fixture(scope="session")
def bank():
    from motiongen.models import load

    return load("genmm")


@pytest.fixture(scope="session")
def bank_index(bank) -> TakeIndex:
    return TakeIndex.from_generator(bank)


@pytest.fixture(scope="session")
def subset_index() -> TakeIndex:
    if not SHARED_SUBSET.is_file():
        pytest.skip(f"full shared CMU data not present at {SHARED_SUBSET}")
    return TakeIndex.from_tsv(SHARED_SUBSET)

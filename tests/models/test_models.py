"""WGAN-GP and VRNN: shapes per the report, determinism, checkpoints, resume, long clips, CLI."""

from __future__ import annotations

import os
import pickle
import zipfile

import numpy as np
import pytest
import torch
from click.testing import CliRunner

from motiongen.cli import cli
from motiongen.core.motion import PositionBatch
from motiongen.errors import CheckpointError, ValidationError
from motiongen.mocap.canonical import default_feature_skeleton
from motiongen.models import load, train, weights_path
from motiongen.models.vrnn import VRNN, VRNNConfig
from motiongen.models.wgan_gp import WGANGP, WGANGPConfig
from tests.models._tiny_models import VRNN_TINY, WGAN_TINY, overrides

MODELS = {"wgan-gp": WGAN_TINY, "vrnn": VRNN_TINY}


def _count(m: torch.nn.Module) -> int:
    return sum(p.numel() for p in m.parameters())


# ---- architecture ------------------------------------------------------------------------------

def test_wgan_gp_layers_follow_the_report():
    cfg = WGANGPConfig()
    net = WGANGP(cfg)
    G, D = net.generator, net.critic
    print(f"\nwgan-gp parameters: generator {_count(G):,}, critic {_count(D):,}")
    assert G.fc.weight.shape == (15 * 128, 512)
    (u1, up1), (u2, up2) = G.ups  # x4 nearest + conv k15 (64), x2 nearest + conv k15 (58)
    assert isinstance(u1, torch.nn.Upsample) and u1.scale_factor == 4 and up1.weight.shape == (64, 128, 15)
    assert isinstance(u2, torch.nn.Upsample) and u2.scale_factor == 2 and up2.weight.shape == (58, 64, 15)
    t1, t2 = WGANGP(cfg.replace(upsample="transpose")).generator.ups
    assert isinstance(t1, torch.nn.ConvTranspose1d) and t1.weight.shape == (128, 64, 15) and t1.stride == (4,)
    assert isinstance(t2, torch.nn.ConvTranspose1d) and t2.weight.shape == (64, 58, 15) and t2.stride == (2,)
    assert t1(torch.zeros(1, 128, 15)).shape == (1, 64, 60) and t2(torch.zeros(1, 64, 60)).shape == (1, 58, 120)
    assert isinstance(G.norms[0], torch.nn.BatchNorm1d) and G.norms[0].num_features == 64
    c1, c2 = D.convs[0], D.convs[3]
    assert c1.weight.shape == (64, 58, 15) and c1.stride == (2,)
    assert c2.weight.shape == (128, 64, 15) and c2.stride == (4,)
    assert [type(m).__name__ for m in D.convs] == ["Conv1d", "LeakyReLU", "Dropout"] * 2
    assert D.convs[1].negative_slope == 0.2 and D.convs[2].p == 0.25
    assert D.fc.weight.shape == (1, 15 * 128)
    z = torch.rand(3, 512) * 2 - 1
    h = G.act(G.fc(z)).view(3, 128, 15)
    assert G.ups[0](h).shape == (3, 64, 60)
    x = G.eval()(z)
    assert x.shape == (3, 120, 58) and x.abs().max() <= cfg.output_scale
    assert D.convs[:3](x.transpose(1, 2)).shape == (3, 64, 60)
    assert D.convs(x.transpose(1, 2)).shape == (3, 128, 15)
    assert D(x).shape == (3,)


def test_vrnn_layers_follow_the_report():
    net = VRNN(VRNNConfig())
    print(f"\nvrnn parameters: {_count(net):,} " + ", ".join(f"{n} {_count(m):,}" for n, m in net.named_children()))
    f1, f2 = net.features[0], net.features[2]
    assert f1.weight.shape == (56, 58) and f2.weight.shape == (32, 56)
    assert [type(m).__name__ for m in net.features] == ["Linear", "ReLU", "Linear", "ReLU"]
    assert net.prior.mu.weight.shape == (8, 32) and net.prior.sigma.weight.shape == (8, 32)
    assert net.encoder.mu.weight.shape == (8, 64) and net.encoder.sigma.weight.shape == (8, 64)
    psi, g1, g2 = net.decoder[0], net.decoder[2], net.decoder[4]
    assert psi.weight.shape == (32, 8 + 32) and g1.weight.shape == (56, 32) and g2.weight.shape == (58, 56)
    assert [type(m).__name__ for m in net.decoder] == ["Linear", "ReLU", "Linear", "ReLU", "Linear"]
    assert isinstance(net.rnn, torch.nn.LSTMCell) and net.rnn.weight_ih.shape == (4 * 32, 32 + 8)
    assert net.rnn.hidden_size == 32
    out = net(torch.randn(2, 5, 58))
    assert out["x_hat"].shape == (2, 5, 58) and out["kl"].shape == (2, 5) and torch.all(out["kl"] >= -1e-5)
    mu, sd = net.prior(torch.zeros(1, 32))
    assert torch.all((sd > 0) & (sd <= 1 + 1e-4))
    assert VRNN(VRNNConfig(decoder_h=False)).decoder[0].weight.shape == (32, 8)


# ---- tiny trained models -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def runs(dataset_file, tmp_path_factory):
    """Per model: a 4-epoch run and a 2-epoch run resumed to 4."""
    out = {}
    for name, cfg in MODELS.items():
        base = tmp_path_factory.mktemp(name)
        full, split = base / "full", base / "split"
        kw = dict(data=dataset_file, seed=3, device="cpu", checkpoint_every=2, progress=False, log=lambda m: None)
        before = torch.get_rng_state()
        train(name, out=full, epochs=4, overrides=overrides(cfg), **kw)
        assert torch.equal(before, torch.get_rng_state()), "training must not change the global RNG"
        train(name, out=split, epochs=2, overrides=overrides(cfg), **kw)
        train(name, out=split, epochs=4, resume=True, **kw)
        out[name] = (full, split)
    return out


@pytest.mark.parametrize("name", list(MODELS))
def test_resume_equals_uninterrupted_run(runs, name):
    full, split = runs[name]
    a = torch.load(full / "checkpoint.pt", weights_only=True)
    b = torch.load(split / "checkpoint.pt", weights_only=True)
    assert a["training"]["epoch"] == b["training"]["epoch"] == 4
    assert a["state_dict"].keys() == b["state_dict"].keys()
    for k in a["state_dict"]:
        assert torch.equal(a["state_dict"][k], b["state_dict"][k]), k
    assert [r["train_" + ("wdist" if name == "wgan-gp" else "loss")] for r in a["training"]["metrics"]] == \
           [r["train_" + ("wdist" if name == "wgan-gp" else "loss")] for r in b["training"]["metrics"]]
    rows = (split / "metrics.csv").read_text().strip().splitlines()
    assert len(rows) == 5 and rows[0].startswith("epoch,")
    assert (split / "loss.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", list(MODELS))
def test_sampling_is_deterministic_per_seed(runs, name):
    gen = load(runs[name][0] / "model.pt")
    before = torch.get_rng_state()
    a = gen.sample(3, 1.0, seed=5)
    assert torch.equal(before, torch.get_rng_state()), "sampling must not touch the global RNG"
    b = gen.sample(3, 1.0, seed=5)
    assert isinstance(a, PositionBatch) and a.positions.shape == (3, 30, 19, 3) and a.fps == 30.0
    assert np.array_equal(a.positions, b.positions)
    assert a.seeds.tolist() == [5, 6, 7]
    assert not np.allclose(a.positions[0], a.positions[1]), "different seeds must differ"
    one = gen.sample(1, 1.0, seed=6)
    assert np.allclose(one.positions[0], a.positions[1], atol=1e-5), "clip i is reproducible from seeds[i]"
    assert np.allclose(gen.sample_seeds([7, 5], 1.0).positions, a.positions[[2, 0]], atol=1e-5)
    # every clip starts at the origin facing +Z
    hips = a.positions[:, 0, 0]
    assert np.allclose(hips[:, [0, 2]], 0.0)
    assert a.skeleton == default_feature_skeleton()
    assert a.generator == name and a.meta["generator"] == name and len(a.meta["checkpoint_sha256"]) == 64
    with pytest.raises(ValidationError):
        gen.sample(0, 1.0, seed=0)
    with pytest.raises(ValidationError):
        gen.sample(1, -1.0, seed=0)


@pytest.mark.parametrize("name", list(MODELS))
def test_checkpoint_round_trip_and_weights_only(runs, name, tmp_path):
    path = runs[name][0] / "model.pt"
    raw = torch.load(path, weights_only=True)
    assert raw["format"] == "motiongen-checkpoint" and raw["format_version"] == 1 and raw["generator"] == name
    assert {"config", "skeleton", "layout", "normalizer", "state_dict", "meta"} <= raw.keys()
    assert "training" not in raw
    gen = load(path)
    again = load(gen.save(tmp_path / "copy.pt"))
    assert again.config == gen.config
    for k, v in gen.net.state_dict().items():
        assert torch.equal(v, again.net.state_dict()[k])
    assert np.array_equal(gen.sample(2, 0.5, 1).positions, again.sample(2, 0.5, 1).positions)
    assert torch.load(runs[name][0] / "checkpoint.pt", weights_only=True)["training"]["rng"]["torch"].dtype == torch.uint8


class _Evil:
    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


@pytest.mark.filterwarnings("ignore:Detected pickle protocol")
def test_bad_checkpoints_raise_checkpoint_error(runs, tmp_path):
    good = (runs["vrnn"][0] / "model.pt").read_bytes()
    cases = {}
    cases["missing"] = tmp_path / "nope.pt"
    (tmp_path / "random.pt").write_bytes(os.urandom(2048))
    cases["random bytes"] = tmp_path / "random.pt"
    (tmp_path / "trunc.pt").write_bytes(good[: len(good) // 2])
    cases["truncated"] = tmp_path / "trunc.pt"
    torch.save({"weights": torch.zeros(3)}, tmp_path / "foreign.pt")
    cases["foreign"] = tmp_path / "foreign.pt"
    marker = tmp_path / "pwned"
    torch.save({"format": "motiongen-checkpoint", "x": _Evil(marker)}, tmp_path / "evil.pt")
    cases["torch pickle with code"] = tmp_path / "evil.pt"
    (tmp_path / "evil.pkl").write_bytes(pickle.dumps(_Evil(marker)))
    cases["plain pickle with code"] = tmp_path / "evil.pkl"
    raw = torch.load(runs["vrnn"][0] / "model.pt", weights_only=True)
    torch.save({**raw, "format_version": 99}, tmp_path / "future.pt")
    cases["future version"] = tmp_path / "future.pt"
    torch.save({**raw, "state_dict": {k: v[..., :1] for k, v in raw["state_dict"].items()}}, tmp_path / "shapes.pt")
    cases["wrong shapes"] = tmp_path / "shapes.pt"
    torch.save({**raw, "generator": "diffusion"}, tmp_path / "unknown.pt")
    cases["unknown generator"] = tmp_path / "unknown.pt"
    with zipfile.ZipFile(tmp_path / "zip.pt", "w") as z:
        z.writestr("archive/data.pkl", b"garbage")
    cases["zip without a torch archive"] = tmp_path / "zip.pt"
    for what, path in cases.items():
        with pytest.raises(CheckpointError) as e:
            load(path)
        assert str(path) in str(e.value) or path.name in str(e.value), what
    assert not marker.exists(), "loading a checkpoint must never run pickled code"
    with pytest.raises(CheckpointError, match="refused"):
        load(tmp_path / "evil.pt")


# ---- lengths ---------------------------------------------------------------------------------------

def test_vrnn_samples_any_length(runs):
    gen = load(runs["vrnn"][0] / "model.pt")
    for seconds, frames in ((0.1, 3), (1.0, 30), (12.5, 375)):
        b = gen.sample(2, seconds, seed=0)
        assert b.positions.shape == (2, frames, 19, 3) and np.all(np.isfinite(b.positions))
    short, long = gen.sample(1, 1.0, seed=4), gen.sample(1, 12.5, seed=4)
    assert np.allclose(short.positions[0], long.positions[0, :30], atol=1e-5), "a longer clip extends the shorter one"


def test_wgan_long_clip_chains_windows(runs):
    gen = load(runs["wgan-gp"][0] / "model.pt")
    W, O = gen.config.window, gen.config.chain_overlap
    long = gen.sample_normalized(2, 100, seed=1)
    assert long.shape == (2, 100, 58) and torch.isfinite(long).all()
    first = gen.sample_normalized(2, W, seed=1)
    assert torch.allclose(long[:, :W - O], first[:, :W - O], atol=1e-6)
    b = gen.sample(2, 4.0, seed=1)  # 120 frames = 5+ tiny windows
    assert b.positions.shape == (2, 120, 19, 3) and np.all(np.isfinite(b.positions))
    short = gen.sample(2, 0.5, seed=1)
    assert short.positions.shape == (2, 15, 19, 3)


# ---- manifold operations ------------------------------------------------------------------------------

def test_wgan_encode_reconstruct_interpolate(runs, dataset_file):
    from motiongen.represent.dataset import Dataset

    gen = load(runs["wgan-gp"][0] / "model.pt")
    W = gen.config.window
    x = Dataset(dataset_file).windows("w120", "val")[:2, :W]
    z = gen.encode(x)
    assert z.shape == (2, 16) and np.all(np.abs(z) <= 1.0)
    target = gen.normalize(torch.as_tensor(x, dtype=torch.float32))
    rec = gen.reconstruct(x)
    assert rec.positions.shape == (2, W, 19, 3)
    with torch.no_grad():
        fit = ((gen._G(torch.as_tensor(z, dtype=torch.float32)) - target) ** 2).mean().item()
        blind = ((gen._G(torch.rand(2, 16) * 2 - 1) - target) ** 2).mean().item()
    assert fit < blind, "latent optimisation must fit better than a random latent"
    pos = gen.decode(z).positions  # positions input encodes the same way
    assert gen.encode(pos[0]).shape == (1, 16)
    it = gen.interpolate(z[0], z[1], 4)
    assert it.positions.shape == (4, W, 19, 3)
    assert np.allclose(it.positions[0], gen.decode(z[0]).positions[0], atol=1e-5)
    assert gen.interpolate(x[0], x[1], 3).positions.shape == (3, W, 19, 3)
    ends = gen.interpolate_seeds(3, 7, 5, W / 30)
    assert np.allclose(ends.positions[0], gen.sample(1, W / 30, 3).positions[0], atol=1e-5)
    assert np.allclose(ends.positions[-1], gen.sample(1, W / 30, 7).positions[0], atol=1e-5)
    with pytest.raises(ValidationError):
        gen.encode(np.zeros((2, W + 1, 58)))


def test_vrnn_encode_reconstruct_interpolate(runs, dataset_file):
    from motiongen.represent.dataset import Dataset

    gen = load(runs["vrnn"][0] / "model.pt")
    x = Dataset(dataset_file).windows("w128", "test")[:2, :40]
    z = gen.encode(x)
    assert z.shape == (2, 40, 8)
    rec = gen.reconstruct(x)
    assert rec.positions.shape == (2, 40, 19, 3) and np.all(np.isfinite(rec.positions))
    assert np.allclose(gen.decode(z).positions.shape, (2, 40, 19, 3))
    it = gen.interpolate(x[0], x[1], 5)
    assert it.positions.shape == (5, 40, 19, 3)
    assert np.allclose(it.positions[0], gen.decode(z[0]).positions[0], atol=1e-5)
    ends = gen.interpolate_seeds(2, 9, 3, 2.0)
    assert np.allclose(ends.positions[0], gen.sample(1, 2.0, 2).positions[0], atol=1e-5)
    assert np.allclose(ends.positions[-1], gen.sample(1, 2.0, 9).positions[0], atol=1e-5)
    with pytest.raises(ValidationError):
        gen.interpolate(x[0], x[1, :30], 3)


# ---- CLI -------------------------------------------------------------------------------------------------

def test_cli_train_and_sample(dataset_file, tmp_path):
    run = tmp_path / "run"
    args = ["train", "vrnn", "--data", str(dataset_file), "--out", str(run), "--epochs", "1", "--device", "cpu",
            "--no-progress", "--threads", "1"]
    for o in overrides(VRNN_TINY):
        args += ["--config-override", o]
    r = CliRunner().invoke(cli, args)
    assert r.exit_code == 0, r.output
    assert (run / "model.pt").is_file() and (run / "checkpoint.pt").is_file() and (run / "metrics.csv").is_file()
    r = CliRunner().invoke(cli, args)  # same folder without --resume
    assert r.exit_code != 0
    out, png = tmp_path / "s.npz", tmp_path / "grid.png"
    r = CliRunner().invoke(cli, ["sample", str(run / "model.pt"), "--n", "3", "--seconds", "1", "--seed", "2",
                                 "--out", str(out), "--preview", str(png)])
    assert r.exit_code == 0, r.output
    with np.load(out, allow_pickle=False) as f:
        assert f["positions"].shape == (3, 30, 19, 3) and f["seeds"].tolist() == [2, 3, 4]
        assert f["joint_names"].tolist()[0] == "Hips" and f["parents"].shape == (19,) and float(f["fps"]) == 30.0
    assert png.read_bytes()[:4] == b"\x89PNG"
    r = CliRunner().invoke(cli, ["sample", str(run / "model.pt"), "--interpolate", "1", "4", "--steps", "3",
                                 "--seconds", "1", "--out", str(out)])
    assert r.exit_code == 0, r.output
    with np.load(out, allow_pickle=False) as f:
        assert f["positions"].shape == (3, 30, 19, 3) and f["alphas"].tolist() == [0.0, 0.5, 1.0]


def test_config_overrides_are_typed():
    cfg = WGANGPConfig().with_overrides(["lr=3e-4", "critic_channels=[32,64]", "upsample=nearest", "n_critic=3"])
    assert cfg.lr == 3e-4 and cfg.critic_channels == (32, 64) and cfg.upsample == "nearest" and cfg.n_critic == 3
    with pytest.raises(ValidationError):
        WGANGPConfig().with_overrides(["nonsense=1"])
    with pytest.raises(ValidationError):
        WGANGPConfig().with_overrides(["window=100"])
    assert VRNNConfig.from_dict(VRNNConfig().to_dict()) == VRNNConfig()


# ---- shipped weights ------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["wgan-gp", "vrnn"])
def test_shipped_weights_load_and_sample(name):
    path = weights_path(name)
    assert path.is_file(), f"shipped weights {path} missing"
    assert path.stat().st_size < 20 * 2**20
    gen = load(name)
    assert gen.name == name
    b = gen.sample(4, 4.0, seed=0)
    assert b.positions.shape == (4, 120, 19, 3) and np.all(np.isfinite(b.positions))


REPEAT_SCRIPT = """
import hashlib
from motiongen.models import load
g = load("wgan-gp")
print(" ".join(hashlib.sha256(g.sample(12, 4.0, seed=3).positions.tobytes()).hexdigest()[:16] for _ in range(6)))
"""


def test_sampling_repeats_bit_for_bit_with_one_or_two_threads():
    """oneDNN convolutions once gave run-to-run differences with 2 threads; sampling avoids them."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    seen = set()
    for threads in (2, 1):
        env = dict(os.environ, OMP_NUM_THREADS=str(threads), PYTHONPATH=str(root))
        out = subprocess.run([sys.executable, "-c", REPEAT_SCRIPT], env=env, capture_output=True, text=True, check=True)
        seen |= set(out.stdout.split())
    assert len(seen) == 1, seen

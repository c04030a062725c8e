"""Noise and bias apart (noise_bias.py): the estimator recovers a known noise and a known bias
from synthetic images, its error is exactly the decomposition's, and a real sweep with seeds
gets its table (with the identity holding on the simulator's images)."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from blursim import noise_bias
from blursim.dataset import Dataset

REPO = Path(__file__).resolve().parents[2]


def test_a_known_noise_and_bias_are_recovered() -> None:
    rng = np.random.default_rng(7)
    truth = rng.uniform(0.0, 1.0, (64, 64, 3))
    sigma, bias, k = 0.05, 0.02, 40
    images = [truth + bias + sigma * rng.standard_normal(truth.shape) for _ in range(k)]
    r = noise_bias.estimate(images, [truth])
    assert r.noise == pytest.approx(sigma, rel=0.02)
    assert r.bias == pytest.approx(bias, rel=0.05)
    assert r.reference_noise == 0.0
    stack = np.stack(images)
    raw = float(((stack.mean(axis=0) - truth) ** 2).mean())
    assert r.rmse**2 == pytest.approx(raw + r.noise**2 * (k - 1) / k, rel=1e-12)
    # A noisy reference: its own noise is measured and taken out of the bias.
    refs = [truth + 0.03 * rng.standard_normal(truth.shape) for _ in range(4)]
    r2 = noise_bias.estimate(images, refs)
    assert r2.reference_noise == pytest.approx(0.03, rel=0.03)
    assert r2.bias == pytest.approx(bias, rel=0.1)


def test_no_bias_is_told_from_noise() -> None:
    rng = np.random.default_rng(3)
    truth = rng.uniform(0.0, 1.0, (48, 48, 3))
    images = [truth + 0.1 * rng.standard_normal(truth.shape) for _ in range(8)]
    r = noise_bias.estimate(images, [truth])
    assert r.noise == pytest.approx(0.1, rel=0.03)
    # The mean of 8 seeds still has noise 0.1/sqrt(8) = 0.035: none of it is called bias.
    assert r.bias < 0.005
    with pytest.raises(ValueError, match="two or more seeds"):
        noise_bias.estimate(images[:1], [truth])


def test_a_seeded_sweep_gets_its_noise_and_bias(tiny_sweep: Callable[[str], Dataset]) -> None:
    ds = tiny_sweep(
        "set: {frame.width: 48, frame.height: 27, frame.spp: 4}\n"
        f"scenes: [{REPO / 'traces' / 'scenes' / 'tests' / 'motion_only.yaml'}]\n"
        "seeds: 3\n"
        "zip:\n  - {shading.mode: [supersample, ds, aas], cache.capacity_quads: [null, 1024, 64]}\n"
    )
    t = noise_bias.table(ds)
    assert list(t["label"]) == ["DS 1k", "AAS 64"]
    assert (t["seeds"] == 3).all() and (t["references"] == 3).all()
    for _, r in t.iterrows():
        assert r["noise.rms"] > 0  # motion blur at 4 spp: every seed differs
        assert r["reference.noise.rms"] > 0
        if r["bias.rms"] > 0:  # not clamped: the error is the sum of the parts
            k, j = r["seeds"], r["references"]
            total = r["bias.rms"] ** 2 + r["noise.rms"] ** 2 + r["reference.noise.rms"] ** 2 / j
            assert r["error.rmse"] ** 2 == pytest.approx(total, rel=1e-9), k
        assert math.isfinite(r["error.rmse"])

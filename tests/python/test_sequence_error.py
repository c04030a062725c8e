"""The image error of a sequence run against a reference sequence: every frame against the
reference's same frame, combined over all frames' pixels (RMSE = sqrt(mean of the frames'
squared RMSEs), PSNR from that MSE), checked against `blursim image compare` of each frame;
and a run with another number of frames than its reference is refused."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from blursim import runner
from blursim.image_error import frame_images, point_error

REPO = Path(__file__).resolve().parents[2]
SEQUENCE = REPO / "traces" / "scenes" / "tests" / "sequence.yaml"
STILL = REPO / "traces" / "scenes" / "tests" / "motion_only.yaml"
QUICK = REPO / "configs" / "quick.yaml"


def _run(scene: Path, mode: str, out: Path) -> Path:
    runner.run(
        QUICK,
        {"scene": str(scene), "shading.mode": mode, "frame.width": 48, "frame.height": 27},
        out,
    )
    return out


def test_a_sequence_is_compared_frame_by_frame(tmp_path: Path, real_env: Path) -> None:
    ds = _run(SEQUENCE, "ds", tmp_path / "ds")
    ref = _run(SEQUENCE, "supersample", tmp_path / "ref")
    assert [p.name for p in frame_images(ds)] == [
        "image.exr",
        "image_1.exr",
        "image_2.exr",
        "image_3.exr",
    ]
    metrics = point_error(ds, ref, tmp_path / "errors")
    per_frame = [
        runner.compare_images(a, b)["rmse"]
        for a, b in zip(frame_images(ds), frame_images(ref), strict=True)
    ]
    assert len(set(per_frame)) > 1  # the frames differ
    mse = sum(r * r for r in per_frame) / len(per_frame)
    assert metrics.rmse == pytest.approx(math.sqrt(mse), rel=1e-12)
    assert metrics.psnr == pytest.approx(10 * math.log10(1 / mse), rel=1e-12)
    assert not metrics.identical
    # The one-frame case quotes the simulator's own numbers.
    one = point_error(
        _run(STILL, "ds", tmp_path / "one"),
        _run(STILL, "supersample", tmp_path / "one_ref"),
        tmp_path / "errors",
    )
    direct = runner.compare_images(
        tmp_path / "one" / "image.exr", tmp_path / "one_ref" / "image.exr"
    )
    assert one.rmse == direct["rmse"]
    assert one.psnr == direct["psnr"]


def test_a_reference_of_other_frames_is_refused(tmp_path: Path, real_env: Path) -> None:
    ds = _run(SEQUENCE, "ds", tmp_path / "ds")
    still = _run(STILL, "supersample", tmp_path / "still")
    with pytest.raises(ValueError, match="4 frame image"):
        point_error(ds, still, tmp_path / "errors")

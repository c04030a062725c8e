#!/usr/bin/env python3
"""The timed model's price and value (issue "cycle-level timing"), printed, not asserted.

Runs `blursim run` on each benchmark scene with DS and a 1,024-quad cache and with AAS and a
64-quad cache, once with timing.mode=functional and once with timing.mode=cycle, at one size,
one after the other (so the ratios compare runs made under the same machine load), and prints:
simulated cycles, frame time, the bottleneck unit and its busy share, simulated cycles and kernel
events per wall second, the cycle : functional wall-time ratio (the price of fidelity) and
cycles.total against cycles.estimate, the analytic bound of functional mode (its value).

    scripts/bench_timing.py                        # 1280x720, 16 spp: the scenes' own size
    scripts/bench_timing.py --size 640x360 --json out/bench_timing.json
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STAGES = ["input_assembler", "setup", "rasterizer", "depth", "mapper", "shader_array", "rop"]
MODES = {
    "DS 1k": ["shading.mode=ds", "cache.capacity_quads=1024"],
    "AAS 64": ["shading.mode=aas", "cache.capacity_quads=64"],
}


def stat(stats: dict, dotted: str):
    node = stats["stats"]
    for part in dotted.split("."):
        node = node[part]
    return node


def run(binary: Path, scene: str, sets: list[str], out: Path) -> dict:
    cmd = [
        str(binary),
        "run",
        str(ROOT / "configs/ds_1k.yaml"),
        "-q",
        "--out",
        str(out),
        "--set",
        f"scene={ROOT / 'traces/scenes' / (scene + '.yaml')}",
    ]
    for s in sets:
        cmd += ["--set", s]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"bench_timing: {' '.join(cmd)} failed ({done.returncode}):\n{done.stderr}")
    return json.loads((out / "stats.json").read_text(encoding="utf-8"))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", default="1280x720", help="WxH (default 1280x720)")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--scenes", default="courtyard,subd,arena")
    ap.add_argument("--binary", type=Path, default=ROOT / "build/release/bin/blursim")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    args = ap.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))
    size = [f"frame.width={width}", f"frame.height={height}", f"frame.spp={args.spp}"]
    rows = []
    with tempfile.TemporaryDirectory(prefix="blursim-bench-timing-") as tmp:
        for scene in args.scenes.split(","):
            for mode, sets in MODES.items():
                walls = {}
                for timing in ("functional", "cycle"):
                    print(f"  {scene}, {mode}, {timing} ...", file=sys.stderr, flush=True)
                    s = run(
                        args.binary,
                        scene,
                        size + sets + [f"timing.mode={timing}"],
                        Path(tmp) / f"{scene}-{mode}-{timing}".replace(" ", ""),
                    )
                    walls[timing] = stat(s, "sim.wall_seconds")
                    if timing == "cycle":
                        cycle = s
                total = stat(cycle, "cycles.total")
                estimate = stat(cycle, "cycles.estimate")
                rows.append(
                    {
                        "scene": scene,
                        "mode": mode,
                        "cycles": total,
                        "frame_time_ms": stat(cycle, "frame_time_ms"),
                        "bottleneck": STAGES[int(stat(cycle, "cycles.bottleneck"))],
                        "bottleneck_busy": stat(cycle, "cycles.bottleneck_share"),
                        "cycles_per_second": stat(cycle, "sim.cycles_per_second"),
                        "events_per_second": stat(cycle, "sim.events") / walls["cycle"],
                        "wall_functional_s": walls["functional"],
                        "wall_cycle_s": walls["cycle"],
                        "wall_ratio": walls["cycle"] / walls["functional"],
                        "estimate": estimate,
                        "total_over_estimate": total / estimate,
                        "sample_tests": stat(cycle, "raster.sample_tests"),
                        "quads_shaded": stat(cycle, "shading.quads_shaded"),
                    }
                )
    print(f"\n{width}x{height}, {args.spp} spp, timing.* defaults (`blursim info`)\n")
    print(
        "| scene | mode | cycles | frame ms | bottleneck (busy) | Mcycles/s | Mevents/s "
        "| wall functional | wall cycle | cycle/functional | total/estimate |"
    )
    print("| --- | --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        print(
            f"| {r['scene']} | {r['mode']} | {r['cycles']:,} | {r['frame_time_ms']:.3f} "
            f"| {r['bottleneck']} ({100 * r['bottleneck_busy']:.0f}%) "
            f"| {r['cycles_per_second'] / 1e6:.3f} | {r['events_per_second'] / 1e6:.2f} "
            f"| {r['wall_functional_s']:.2f} s | {r['wall_cycle_s']:.2f} s "
            f"| {r['wall_ratio']:.3f} | {r['total_over_estimate']:.4f} |"
        )
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(rows, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

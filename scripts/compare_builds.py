#!/usr/bin/env python3
"""Are two builds of blursim the same simulator? Runs both binaries on one matrix of runs and
compares what each run wrote: every statistic of stats.json (but the wall-clock, memory and
provenance ones), and image.exr, shading_heatmap.exr, sample_counts.exr, cache_trace.csv and
timeline.json byte for byte. A refactoring or an optimisation must print no difference.

    scripts/compare_builds.py OLD_BINARY NEW_BINARY            # the golden set and the three
                                                                # benchmark scenes in every mode
    scripts/compare_builds.py OLD NEW --size 1280x720 --spp 16 --keep out/compare

The matrix: the golden cases of tests/golden (quick, motion_only, defocus_only, aas_motion,
cycle_motion) and courtyard, subd and arena in supersample, DS 1k, DS 64 and AAS 64, each
functional and cycle-level (cycle-level runs also write a timeline), with every output file on.
Exit 0 when everything matches, 1 when something differs (each difference is printed).
"""

from __future__ import annotations

import argparse
import filecmp
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Statistics that measure the simulator's host, not the simulated GPU.
VOLATILE_STATS = {
    "sim.wall_seconds",
    "sim.peak_rss_bytes",
    "sim.samples_per_second",
    "sim.cycles_per_second",
    "sim.threads",
}
OUTPUT_FILES = [
    "image.exr",
    "shading_heatmap.exr",
    "sample_counts.exr",
    "cache_trace.csv",
    "timeline.json",
]
MODES = {
    "supersample": ["shading.mode=supersample"],
    "ds1k": ["shading.mode=ds", "cache.capacity_quads=1024"],
    "ds64": ["shading.mode=ds", "cache.capacity_quads=64"],
    "aas64": ["shading.mode=aas", "cache.capacity_quads=64"],
}
OUTPUTS = ["output.heatmap=true", "output.sample_count_map=true", "output.cache_trace=true"]


def matrix(size: str, spp: int) -> list[tuple[str, str, list[str]]]:
    """(name, config, --set values) of every run."""
    width, height = size.split("x")
    runs = [("golden-quick", "configs/quick.yaml", [])]
    small = ["frame.width=96", "frame.height=64", "frame.spp=4"]
    golden = {
        "motion_only": ("motion_only", []),
        "defocus_only": ("defocus_only", []),
        "aas_motion": ("motion_only", ["shading.mode=aas", "cache.capacity_quads=64"]),
        "cycle_motion": ("motion_only", ["timing.mode=cycle"]),
    }
    for case, (scene, sets) in golden.items():
        scene_set = f"scene={ROOT / 'traces/scenes/tests' / (scene + '.yaml')}"
        runs.append((f"golden-{case}", "configs/quick.yaml", [scene_set, *small, *sets]))
    for scene in ("courtyard", "subd", "arena"):
        for mode, sets in MODES.items():
            for timing in ("functional", "cycle"):
                extra = [f"timing.mode={timing}"]
                if timing == "cycle":
                    extra.append("timing.timeline=true")
                runs.append(
                    (
                        f"{scene}-{mode}-{timing}",
                        "configs/base.yaml",
                        [
                            f"scene={ROOT / 'traces/scenes' / (scene + '.yaml')}",
                            f"frame.width={width}",
                            f"frame.height={height}",
                            f"frame.spp={spp}",
                            *sets,
                            *extra,
                        ],
                    )
                )
    return [(name, config, sets + OUTPUTS) for name, config, sets in runs]


def run(binary: Path, config: str, sets: list[str], out: Path) -> None:
    cmd = [str(binary), "run", str(ROOT / config), "-q", "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}\nexited {done.returncode}: {done.stderr.strip()}")


def flat_stats(path: Path) -> dict[str, object]:
    """stats.json's `stats` tree as dotted keys."""
    out: dict[str, object] = {}

    def walk(node: object, prefix: str) -> None:
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, f"{prefix}.{k}" if prefix else k)
        else:
            out[prefix] = node

    walk(json.loads(path.read_text())["stats"], "")
    return out


def compare(old: Path, new: Path, ignored: set[str]) -> list[str]:
    problems = []
    a, b = flat_stats(old / "stats.json"), flat_stats(new / "stats.json")
    for key in sorted(set(a) | set(b)):
        if key in VOLATILE_STATS or key in ignored:
            continue
        if key not in a or key not in b:
            problems.append(f"{key}: only in the {'new' if key in b else 'old'} build")
        elif a[key] != b[key] and not (a[key] != a[key] and b[key] != b[key]):  # NaN == NaN
            problems.append(f"{key}: {a[key]} -> {b[key]}")
    for name in OUTPUT_FILES:
        fa, fb = old / name, new / name
        if fa.exists() != fb.exists():
            problems.append(f"{name}: written by the {'new' if fb.exists() else 'old'} build only")
        elif fa.exists() and not filecmp.cmp(fa, fb, shallow=False):
            problems.append(f"{name}: the files differ")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--size", default="320x180", help="benchmark scenes' size (WxH)")
    parser.add_argument("--spp", type=int, default=16)
    parser.add_argument("--keep", type=Path, help="keep the run folders here")
    parser.add_argument("--only", help="run only the cases whose name contains this")
    parser.add_argument(
        "--ignore-stat",
        action="append",
        default=[],
        metavar="KEY",
        help="a statistic the change removes or adds on purpose (may be repeated)",
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = args.keep or Path(tmp)
        differing = 0
        runs = [r for r in matrix(args.size, args.spp) if not args.only or args.only in r[0]]
        for i, (name, config, sets) in enumerate(runs, 1):
            run(args.old.resolve(), config, sets, root / "old" / name)
            run(args.new.resolve(), config, sets, root / "new" / name)
            problems = compare(root / "old" / name, root / "new" / name, set(args.ignore_stat))
            print(
                f"[{i}/{len(runs)}] {name}: {'identical' if not problems else 'DIFFERENT'}",
                flush=True,
            )
            for p in problems:
                print(f"    {p}")
            differing += bool(problems)
        print(f"{len(runs) - differing} identical, {differing} different")
        return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())

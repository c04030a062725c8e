#!/usr/bin/env python3
"""End-to-end speed of the simulator, printed, not asserted (the speed issue's yardstick).

For each benchmark scene (courtyard, subd, arena) at one size, in DS with a 1,024-quad cache, AAS
with a 64-quad cache and supersampled shading (functional mode), DS 1k in binned rendering (bins
of 16 rows: one bin's samples held at a time) and DS 1k in cycle mode, runs `blursim run` and
prints, from the run's own statistics: visibility samples per second (frame.samples /
sim.wall_seconds), sample tests per second (raster.sample_tests / sim.wall_seconds), STE
(raster.ste), the tests the simulator itself ran and its STE (sim.host_sample_tests,
sim.host_ste: the modelled tests less those it proves outside), peak resident bytes per
visibility sample (peak_rss_bytes / frame.samples) and, in cycle mode, simulated cycles per
second and the run's wall time over that of the same binary's DS 1k run in functional mode
(cycle : functional, when both modes run). `--threads N` runs every point on N host threads
(default: the simulator's, all cores); `--threads 1` is how a sweep's points run when there are
at least as many points as cores.

With --baseline BINARY (a build of the commit a change started from) every run is made with
both binaries, one after the other, so that both rows see the same machine load, and the
new : old ratios are printed beside them (binned DS 1k against the baseline's immediate mode,
which a baseline without raster.bin_rows can run too). The traces are built once, by the new binary.
With a build tree's bench_coverage beside the binary, the 5D kernel's tests per second and its
share of the measured vector FMA limit are printed too.

    scripts/bench_speed.py                                    # 1280x720, 16 spp
    scripts/bench_speed.py --baseline /path/old/blursim --size 640x360 --json out/speed.json
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENES = ["courtyard", "subd", "arena"]
MODES = {
    "DS 1k": ["shading.mode=ds", "cache.capacity_quads=1024"],
    "AAS 64": ["shading.mode=aas", "cache.capacity_quads=64"],
    "supersample": ["shading.mode=supersample"],
    "DS 1k bins16": ["shading.mode=ds", "cache.capacity_quads=1024", "raster.bin_rows=16"],
    "DS 1k cycle": ["shading.mode=ds", "cache.capacity_quads=1024", "timing.mode=cycle"],
}
# What the baseline runs for a mode, when not the mode itself: immediate mode for binned.
BASELINE_MODES = {"DS 1k bins16": "DS 1k"}


def stat(stats: dict, dotted: str) -> float:
    node = stats["stats"]
    for part in dotted.split("."):
        node = node[part]
    return float(node)


def blursim(binary: Path, args: list[str]) -> None:
    done = subprocess.run([str(binary), *args], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(
            f"bench_speed: {binary} {' '.join(args)} failed ({done.returncode}):\n{done.stderr}"
        )


def measure(
    binary: Path, trace: Path, sets: list[str], out: Path, threads: int | None = None
) -> dict:
    args = ["run", str(ROOT / "configs/ds_1k.yaml"), "-q", "--out", str(out)]
    if threads is not None:
        args += ["--threads", str(threads)]
    for s in [f"scene={trace}", *sets]:
        args += ["--set", s]
    blursim(binary, args)
    stats = json.loads((out / "stats.json").read_text(encoding="utf-8"))
    wall = stat(stats, "sim.wall_seconds")
    samples = stat(stats, "frame.samples")
    row = {
        "wall_s": wall,
        "samples_per_s": samples / wall,
        "tests_per_s": stat(stats, "raster.sample_tests") / wall,
        "ste": stat(stats, "raster.ste"),
        "peak_bytes_per_sample": stats["provenance"]["peak_rss_bytes"] / samples,
    }
    # Builds before host culling ran every modelled test: there the two counts are one.
    host = stats["stats"].get("sim", {}).get("host_sample_tests")
    row["host_tests_per_s"] = (
        float(host) if host is not None else stat(stats, "raster.sample_tests")
    ) / wall
    row["host_ste"] = float(stats["stats"]["sim"].get("host_ste", row["ste"]))
    if "timing.mode=cycle" in sets:
        row["cycles_per_s"] = stat(stats, "cycles.total") / wall
    return row


def kernel_row(binary: Path) -> dict | None:
    """The 5D path of bench_coverage, if the build tree next to the binary has it: the scalar
    test (`scalar`) and, where the build has it, the batch test the rasterizer runs, on the
    widest instruction set the CPU has (`batch`)."""
    bench = binary.resolve().parent.parent / "bench" / "bench_coverage"
    if not bench.is_file():
        return None
    done = subprocess.run(
        [str(bench), "--benchmark_filter=path:3", "--benchmark_format=json"],
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        return None
    row = {}
    for b in json.loads(done.stdout)["benchmarks"]:
        if b.get("error_occurred"):
            continue  # an instruction set this CPU lacks
        kind = "batch" if b["name"].startswith("BM_CoverageBatch") else "scalar"
        row[kind] = {  # the batch rows come narrowest first: the widest is kept
            "label": b.get("label", ""),
            "tests_per_s": b["items_per_second"],
            "fma_limit_per_s": b.get("fma_limit_per_s", 0.0),
            "of_fma_limit": b.get("of_fma_limit", 0.0),
        }
    return row or None


COLUMNS = [
    ("samples_per_s", "vis samples/s", 1e-6, "M"),
    ("tests_per_s", "tests/s", 1e-6, "M"),
    ("ste", "STE", 1.0, ""),
    ("host_tests_per_s", "host tests/s", 1e-6, "M"),
    ("host_ste", "host STE", 1.0, ""),
    ("peak_bytes_per_sample", "peak B/sample", 1.0, ""),
    ("cycles_per_s", "cycles/s", 1e-6, "M"),
    ("cycle_over_functional", "cycle:functional", 1.0, ""),
]


def add_cycle_ratios(rows: list[dict]) -> None:
    """cycle_over_functional of each DS 1k cycle row: its wall time over the wall time of the
    same scene's and binary's DS 1k row, where that ran."""
    for r in rows:
        if r["mode"] != "DS 1k cycle":
            continue
        functional = [
            x
            for x in rows
            if (x["scene"], x["binary"], x["mode"]) == (r["scene"], r["binary"], "DS 1k")
        ]
        if functional and functional[0]["wall_s"] > 0:
            r["cycle_over_functional"] = r["wall_s"] / functional[0]["wall_s"]


def fmt(row: dict, key: str, scale: float, unit: str) -> str:
    return f"{row[key] * scale:.3g}{unit}" if key in row else "-"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--binary", type=Path, default=ROOT / "build/release/bin/blursim")
    ap.add_argument("--baseline", type=Path, help="an older blursim binary to compare against")
    ap.add_argument("--size", default="1280x720", help="WxH (default 1280x720)")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument(
        "--modes", default=",".join(MODES), help="comma-separated, of: " + ", ".join(MODES)
    )
    ap.add_argument("--threads", type=int, help="host threads per run (default: all cores)")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    a = ap.parse_args()
    width, height = a.size.split("x")
    frame = [f"frame.width={width}", f"frame.height={height}", f"frame.spp={a.spp}"]
    modes = [m for m in a.modes.split(",") if m]
    unknown = [m for m in modes if m not in MODES]
    if unknown:
        sys.exit(f"bench_speed: unknown mode(s) {unknown}; known: {', '.join(MODES)}")
    binaries = {"new": a.binary} | ({"old": a.baseline} if a.baseline else {})
    for name, b in binaries.items():
        if not b.is_file():
            sys.exit(f"bench_speed: the {name} binary {b} does not exist; build it first")

    rows = []
    with tempfile.TemporaryDirectory(prefix="blursim-bench-speed-") as tmp:
        work = Path(tmp)
        for scene in a.scenes.split(","):
            trace = work / f"{scene}.trace"
            blursim(
                a.binary,
                [
                    "trace",
                    "build",
                    str(ROOT / "traces/scenes" / f"{scene}.yaml"),
                    "--out",
                    str(trace),
                ],
            )
            for mode in modes:
                for name, b in binaries.items():
                    r = measure(
                        b,
                        trace,
                        frame + MODES[BASELINE_MODES.get(mode, mode) if name == "old" else mode],
                        work / f"{scene}-{mode}-{name}".replace(" ", "_"),
                        a.threads,
                    )
                    rows.append({"scene": scene, "mode": mode, "binary": name, **r})
                    print(
                        f"  {scene:10s} {mode:12s} {name}: "
                        f"{r['samples_per_s'] / 1e6:.2f} M samples/s",
                        file=sys.stderr,
                    )

    add_cycle_ratios(rows)
    header = ["scene", "mode", "binary"] + [title for _, title, _, _ in COLUMNS]
    table = []
    for r in rows:
        table.append(
            [r["scene"], r["mode"], r["binary"]] + [fmt(r, k, s, u) for k, title, s, u in COLUMNS]
        )
        if r["binary"] == "old":
            new = next(
                x
                for x in rows
                if x["scene"] == r["scene"] and x["mode"] == r["mode"] and x["binary"] == "new"
            )
            table.append(
                [r["scene"], r["mode"], "new:old"]
                + [f"{new[k] / r[k]:.2f}x" if k in r and r[k] else "-" for k, _, _, _ in COLUMNS]
            )
    widths = [max(len(str(x)) for x in col) for col in zip(header, *table, strict=True)]
    threads = f", {a.threads} host thread(s) a run" if a.threads else ""
    print(f"blursim speed at {a.size}, {a.spp} spp{threads} (wall = the run's sim.wall_seconds)")
    for line in [header, *table]:
        print("  ".join(str(x).ljust(w) for x, w in zip(line, widths, strict=True)))

    kernels = {name: kernel_row(b) for name, b in binaries.items()}
    for name, k in kernels.items():
        for kind, r in (k or {}).items():
            print(
                f"5D kernel ({name}, bench_coverage {kind}, {r['label']}): "
                f"{r['tests_per_s'] / 1e6:.1f} M tests/s, {r['of_fma_limit']:.3f} of the measured "
                f"FMA limit ({r['fma_limit_per_s'] / 1e6:.0f} M tests/s)"
            )
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(
            json.dumps(
                {
                    "size": a.size,
                    "spp": a.spp,
                    "threads": a.threads,
                    "runs": rows,
                    "kernel": kernels,
                },
                indent=1,
            )
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())

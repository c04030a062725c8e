#!/usr/bin/env bash
# The main job: set up everything, then run what blursim does end to end on the bundled scenes.
# Outputs go to out/ (git-ignored): traces in out/traces, runs in out/runs/<config>/<scene>.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
"$root/scripts/setup.sh" --preset release
bin="$root/build/release/bin/blursim"
out="$root/out"
mkdir -p "$out/traces"

echo "== blursim $("$bin" version)"
"$bin" info --json > "$out/info.json"
echo "== $(grep -c '"path"' "$out/info.json") configuration keys and statistics documented in out/info.json (blursim info)"

echo "== checking the bundled configs"
for config in configs/*.yaml; do
  "$bin" config check "$config" > /dev/null
  echo "   ok  $config"
done

echo "== building the bundled scenes"
for scene in traces/scenes/courtyard.yaml traces/scenes/subd.yaml traces/scenes/arena.yaml; do
  name=$(basename "$scene" .yaml)
  "$bin" trace build "$scene" --out "$out/traces/$name.btrace"
  "$bin" trace info "$out/traces/$name.btrace"
done

echo "== rendering the benchmark scenes with DS and a 1,024-quad cache (configs/ds_1k.yaml)"
for name in courtyard subd arena; do
  "$bin" run configs/ds_1k.yaml --set "scene=$out/traces/$name.btrace" --set output.heatmap=true \
    --out "$out/runs/ds_1k/$name"
done
"$root/.venv/bin/python" - "$out/runs/ds_1k" <<'PY'
import sys
from pathlib import Path
from blursim import stats

print(f"{'scene':<10} {'shaded quads':>13} {'shading rate':>13} {'cache hit rate':>15} {'STE':>7} {'wall s':>7}")
for run in sorted(Path(sys.argv[1]).iterdir()):
    s = stats.load(run)
    print(f"{run.name:<10} {s['shading.quads_shaded']:>13,} {s['shading.rate']:>13.3f} "
          f"{s['cache.hit_rate']:>15.3f} {s['raster.ste']:>7.3f} {s['sim.wall_seconds']:>7.1f}")
PY
echo "== images and per-pixel shading heat maps: $out/runs/ds_1k/<scene>/"

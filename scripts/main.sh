#!/usr/bin/env bash
# The main job: set up everything, then run what blursim does end to end on the bundled scenes.
# Outputs go to out/ (git-ignored).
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

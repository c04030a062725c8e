#!/usr/bin/env bash
# The main job: set up everything, then run what blursim does end to end on the bundled scenes.
# Outputs go to out/ (git-ignored): traces in out/traces, the paper study in out/studies/.
set -euo pipefail
full=0
for arg in "$@"; do
  case "$arg" in
    --full) full=1 ;;
    -h|--help) echo "usage: scripts/main.sh [--full]   (--full: the paper study at 1280x720, 16 spp)"; exit 0 ;;
    *) echo "scripts/main.sh: unknown argument '$arg' (try --help)" >&2; exit 2 ;;
  esac
done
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
for scene in traces/scenes/{courtyard,subd,arena,citadel,subd11,arena_blur}.yaml; do
  name=$(basename "$scene" .yaml)
  "$bin" trace build "$scene" --out "$out/traces/$name.btrace"
  "$bin" trace info "$out/traces/$name.btrace"
done

echo "== the paper study (configs/studies/paper.yaml): DS with a 1,024-quad cache against AAS with 64"
if [[ $full == 1 ]]; then
  study_out="$out/studies/paper"
  "$root/.venv/bin/python" -m blursim study configs/studies/paper.yaml --out "$study_out"
else
  echo "   (640x360, 16 spp; ./scripts/main.sh --full runs it at 1280x720)"
  study_out="$out/studies/paper-quick"
  "$root/.venv/bin/python" -m blursim study configs/studies/paper.yaml --variant quick \
    --out "$study_out"
fi
echo
cat "$study_out/headline.md"
echo
echo "== report: $study_out/report.html (figures in $study_out/figures/, runs in $study_out/points/)"

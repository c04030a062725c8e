#!/usr/bin/env bash
# One idempotent set-up: Debian packages, the Python virtual environment, configure and build.
# A second run only checks what is there and rebuilds what changed.
#   scripts/setup.sh [--preset release|debug|asan|clang-release|fuzz] [--no-python]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

preset=release
python=1
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset=$2; shift 2 ;;
    --no-python) python=0; shift ;;
    *) echo "setup.sh: unknown option '$1' (known: --preset NAME, --no-python)" >&2; exit 2 ;;
  esac
done

# clang (clang++; Debian 12: clang 14) and libclang-rt-14-dev (libFuzzer, the sanitizers): the
# clang-release and fuzz presets.
apt_packages=(
  build-essential cmake ninja-build pkg-config git ccache clang-format clang-tidy
  clang libclang-rt-14-dev
  libglm-dev libopenexr-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libyaml-cpp-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libzstd-dev zlib1g-dev
  python3 python3-venv python3-pip
)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [ "$python" = 1 ]; then
  # Reinstall the analysis package only when its declared dependencies change.
  stamp=.venv/.blursim-deps
  want=$(sha256sum analysis/pyproject.toml | cut -d' ' -f1)
  if [ ! -x .venv/bin/python ]; then
    echo "setup: creating the Python virtual environment .venv"
    python3 -m venv .venv
  fi
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "setup: installing the analysis package (editable) and its test dependencies"
    .venv/bin/python -m pip install -q --upgrade pip
    .venv/bin/python -m pip install -q -e "analysis[test]"
    echo "$want" > "$stamp"
  fi
fi

if [ ! -f "build/$preset/CMakeCache.txt" ]; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset"

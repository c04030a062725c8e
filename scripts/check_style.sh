#!/usr/bin/env bash
# The style checks of scripts/test.sh and CI: clang-format (check only) and clang-tidy on our
# C++ (.clang-format, .clang-tidy at the root), ruff on our Python (ruff.toml). Needs a configured
# build tree for clang-tidy's compile commands (default build/release) and the .venv.
#   scripts/check_style.sh [--build-dir DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=build/release
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    *) echo "check_style.sh: unknown option '$1' (known: --build-dir DIR)" >&2; exit 2 ;;
  esac
done

status=0
mapfile -t cxx < <(git ls-files '*.cpp' '*.hpp' '*.inl')
mapfile -t sources < <(git ls-files 'models/*.cpp' 'sim/*.cpp' 'traces/*.cpp')

echo "style: clang-format on ${#cxx[@]} files"
clang-format --dry-run --Werror "${cxx[@]}" || status=1

echo "style: clang-tidy on ${#sources[@]} sources"
# -Wno-restrict in the compile commands is GCC's; clang-tidy's front end does not know it. The
# findings go to $build_dir/clang-tidy.log too.
printf '%s\n' "${sources[@]}" |
  xargs -P "$(nproc)" -n 4 clang-tidy -p "$build_dir" --quiet --warnings-as-errors='*' \
    --extra-arg=-Wno-unknown-warning-option 2>/dev/null | tee "$build_dir/clang-tidy.log" ||
  status=1

echo "style: ruff"
.venv/bin/ruff check analysis tests/python tests/fuzz scripts || status=1
.venv/bin/ruff format --check analysis tests/python tests/fuzz scripts || status=1

if [ $status -ne 0 ]; then
  echo "style: FAILED (clang-format -i FILE fixes formatting; ruff format fixes Python)" >&2
fi
exit $status

#!/usr/bin/env bash
# Builds everything and runs every test: the style checks (scripts/check_style.sh), the
# GoogleTest suites under CTest, then pytest. Exits non-zero if anything fails or if either runner
# found no test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
"$root/scripts/setup.sh" --preset release
"$root/scripts/check_style.sh" --build-dir build/release
ctest --preset release -j "$(nproc)"
set +e
BLURSIM_BIN="$root/build/release/bin/blursim" .venv/bin/python -m pytest -q tests/python
rc=$?
set -e
if [ $rc -eq 5 ]; then
  echo "test.sh: pytest collected no tests" >&2
  exit 1
fi
exit $rc

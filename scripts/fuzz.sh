#!/usr/bin/env bash
# Builds the libFuzzer harnesses (the `fuzz` preset: clang, ASan + UBSan), replays their seed
# corpora and regression inputs (ctest --preset fuzz), then fuzzes every target in turn, one
# process at a time, and prints per target: executions, coverage (libFuzzer's cov: and ft:), the
# corpus size and the findings (crash-, leak-, timeout- and oom- files). Exits non-zero on any
# finding. The sweep and study files (Python) are fuzzed last, by atheris (target spec_yaml,
# tests/fuzz/fuzz_spec_yaml.py; some 2,500 inputs a second with libyaml reading the YAML).
#   scripts/fuzz.sh [--smoke | --seconds N | --runs N] [--target NAME ...]
#     --smoke       about 30 s per target, from a fixed random seed (CI): a finding CI reports is
#                   found again by the same command here (given the time to reach it)
#     --seconds N   N seconds per target (default 600: the campaign), from a random seed
#     --runs N      N executions per target (the campaign's 10^6), however long they take
#     --target NAME only this target (repeatable): fuzz_trace, fuzz_config, fuzz_scene,
#                   fuzz_gltf, fuzz_exr, spec_yaml
# The working corpora grow in build/fuzz/corpus/<target> (seeded from tests/fuzz/corpus) and
# findings land in build/fuzz/findings/<target>/. A finding is fixed in the parser and its input
# kept in tests/fuzz/regressions/<target>/ (replayed by ctest --preset fuzz).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

seconds=600
runs=0
seed=0  # libFuzzer's 0: a seed of its own
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) seconds=30; seed=1; shift ;;
    --seconds) seconds=$2; shift 2 ;;
    --runs) runs=$2; seconds=0; shift 2 ;;
    --target) targets+=("$2"); shift 2 ;;
    *) echo "fuzz.sh: unknown option '$1' (known: --smoke, --seconds N, --runs N, --target NAME)" >&2; exit 2 ;;
  esac
done
all=(fuzz_trace fuzz_config fuzz_scene fuzz_gltf fuzz_exr spec_yaml)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  case " ${all[*]} " in *" $t "*) ;; *) echo "fuzz.sh: unknown target '$t' (known: ${all[*]})" >&2; exit 2 ;; esac
done

# Configured every time (cheap): CTest then sees every regression folder, new ones too.
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
ctest --preset fuzz

status=0
rows=()
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  findings=build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/
  regressions=()
  [ -d tests/fuzz/regressions/"$t" ] && regressions=(tests/fuzz/regressions/"$t")
  log=build/fuzz/$t.log
  if [ "$runs" -gt 0 ]; then
    echo "fuzz: $t for $runs executions"
    limit=(-runs="$runs")
  else
    echo "fuzz: $t for ${seconds} s"
    limit=(-max_total_time="$seconds")
  fi
  fuzzer=(build/fuzz/bin/"$t")
  dict=(-dict=tests/fuzz/dict/"$t".dict)
  max_len=65536
  if [ "$t" = spec_yaml ]; then
    # atheris (libFuzzer for Python), installed into .venv on first use
    .venv/bin/python -c "import atheris" 2>/dev/null ||
      .venv/bin/python -m pip install -q -e "analysis[fuzz]"
    fuzzer=(.venv/bin/python tests/fuzz/fuzz_spec_yaml.py)
    dict=()
    max_len=8192  # a sweep file is a few KB
  fi
  set +e
  # The time limit per input (1 s) and the memory limits (1 GiB per allocation and in all) are
  # findings, not skips. The first corpus folder receives the new inputs; the others are read only.
  "${fuzzer[@]}" "$corpus" "${regressions[@]}" "${dict[@]}" \
    "${limit[@]}" -seed="$seed" -timeout=1 -rss_limit_mb=1024 -malloc_limit_mb=1024 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings"/ >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9A-Za-z]*\).*/\1/p' <<<"$last")
  found=$(find "$findings" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o \
    -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "fuzz: $t: finding (exit $rc); the report:" >&2
    grep -E -A25 'ERROR: |==ERROR|runtime error|deadly signal|Timeout|out-of-memory|malloc\(' "$log" |
      head -60 >&2 || tail -40 "$log" >&2
    ls "$findings" >&2
  fi
  rows+=("$(printf '%-12s %12s %8s %8s %10s %9s' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" \
    "${corp:-?}" "$found")")
done

echo
printf '%-12s %12s %8s %8s %10s %9s\n' target executions cov ft corpus findings
for row in "${rows[@]}"; do echo "$row"; done
if [ $status -ne 0 ]; then
  echo "fuzz: FINDINGS (inputs in build/fuzz/findings/<target>/, logs in build/fuzz/<target>.log)" >&2
fi
exit $status

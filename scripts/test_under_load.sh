#!/usr/bin/env bash
# The whole suite, N times in a row, while another process keeps every core busy
# (stress-ng --cpu 2): that a loaded or slow machine makes tests slow, not red. Prints each
# run's wall time and result; exits non-zero when any run failed.
#   scripts/test_under_load.sh [--runs 2] [--as avx2|no-bf16] [-- CTEST_ARGS...]
# --as runs the suite as on that kind of CPU (scripts/as_cpu.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=2 as=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --as) as="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "test_under_load.sh: unknown option '$1' (--runs N, --as KIND, -- CTEST_ARGS)" >&2; exit 2 ;;
  esac
done
[ "$runs" -ge 1 ] 2>/dev/null || { echo "test_under_load.sh: --runs must be an integer >= 1" >&2; exit 2; }
bash scripts/setup.sh load
bash scripts/build.sh
stress-ng --cpu "$(nproc)" --quiet &
stress=$!
trap 'kill "$stress" 2>/dev/null || true' EXIT
prefix=()
[ -n "$as" ] && prefix=(bash scripts/as_cpu.sh "$as" --)
failed=0
for run in $(seq 1 "$runs"); do
  start=$(date +%s)
  if "${prefix[@]}" ctest --test-dir build --output-on-failure -j2 --timeout 300 "$@" >"/tmp/vpf_test_under_load_$run.log" 2>&1; then
    result=passed
  else
    result=FAILED failed=1
  fi
  echo "run $run of $runs under stress-ng --cpu $(nproc)${as:+ as $as}: $result in $(( $(date +%s) - start )) s ($(grep -m1 'tests passed' "/tmp/vpf_test_under_load_$run.log" || echo 'no summary'); log /tmp/vpf_test_under_load_$run.log)"
done
exit "$failed"

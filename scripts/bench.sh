#!/usr/bin/env bash
# Builds, then runs the benchmarks; each prints its figures beside a same-run baseline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
echo "== simulation steps/s, one core, with rendering"
build/bin/vpf_bench_sim_steps --steps 20000
echo
echo "== Observation delivery between two processes"
build/bin/vpf_bench_observation_delivery --count 30000 --domain 201 2> >(grep -v '^writer:' >&2)
echo
echo "== vpf record / vpf replay of camera frames"
build/bin/vpf_bench_recorder_throughput --count 20000 --domain 210

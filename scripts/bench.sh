#!/usr/bin/env bash
# Builds, then runs the benchmarks; each prints its figures beside a same-run baseline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh bench
bash scripts/build.sh >/dev/null
echo "== simulation steps/s, one core, with rendering"
build/bin/vpf_bench_sim_steps --steps 20000
echo
echo "== micro-benchmarks: sim step, MCAP writer vs memcpy, CRC-32 vs zlib"
build/bin/vpf_bench_micro --benchmark_min_time=0.2
echo
echo "== Observation delivery between two processes"
build/bin/vpf_bench_observation_delivery --count 30000 --domain 201 2> >(grep -v '^writer:' >&2)
echo
echo "== vpf record / vpf replay of camera frames"
build/bin/vpf_bench_recorder_throughput --count 20000 --domain 205
echo
echo "== RSI reply latency: bare UDP echo vs vpf-gateway, with and without DDS load (3 x 60 s)"
build/bin/vpf_bench_gateway_latency --seconds 60 --domain 212
if [ -x build/bin/vpf_bench_trainer_sl_throughput ]; then
  echo
  echo "== supervised training of the paper's actor: vpf (libtorch) vs PyTorch vs the GEMM peak"
  build/bin/vpf_bench_trainer_sl_throughput --threads 2 --images 320 --epochs 2
fi

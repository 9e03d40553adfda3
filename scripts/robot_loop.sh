#!/usr/bin/env bash
# The robot loop without hardware, as on the robot PC's first day (docs/gateway.md §9):
#   checkpoint -> vpf eval --drive-env -> DDS -> vpf gateway -> RSI -> vpf rsi-emulator
#   -> vpf/robot_state -> vpf sim --mode camera (the camera twin) -> vpf/camera_frame
#   -> vpf gateway -> vpf/observation -> vpf eval
# then the same checkpoint in vpf's own simulation, and both mean errors side by side.
# usage: scripts/robot_loop.sh CHECKPOINT PATH.csv [OUT_DIR]
#   The path is in workbench metres; the workbench origin is the emulated robot's start (base
#   500,0,800 mm, A = 0), and before each run the gateway drives the TCP to that run's start.
#   VPF_RUNS (default 2: +x, -x), VPF_DOMAIN (77), VPF_RSI_PORT (49700), VPF_HEADING (follow: as
#   the checkpoint learnt), VPF_BIN (build/bin) choose the rest.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 CHECKPOINT PATH.csv [OUT_DIR]" >&2; exit 2; }
CKPT=$1
PATH_CSV=$(realpath "$2")
OUT=${3:-out/robot_loop}
BIN=${VPF_BIN:-$(dirname "$0")/../build/bin}
DOMAIN=${VPF_DOMAIN:-77}
PORT=${VPF_RSI_PORT:-49700}
HEADING=${VPF_HEADING:-follow}
RUNS=${VPF_RUNS:-2}
mkdir -p "$OUT"
[ -f "$CKPT" ] || { echo "$0: no checkpoint '$CKPT'" >&2; exit 1; }

cat >"$OUT/gateway.yaml" <<YAML
rsi:
  listen_address: 127.0.0.1
  port: $PORT
camera:
  source: dds                 # frames from vpf/camera_frame: here the camera twin
env:
  path: $PATH_CSV
  workbench_origin_mm: [500, 0]
  heading: $HEADING
  step_timeout_s: 5
YAML

PIDS=()
cleanup() { for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

echo "== gateway (RSI port $PORT, DDS domain $DOMAIN), controller emulator, camera twin; logs in $OUT"
"$BIN/vpf-gateway" --config "$OUT/gateway.yaml" --domain "$DOMAIN" --quiet --summary-json "$OUT/gateway.json" \
  2>"$OUT/gateway.log" &
PIDS+=($!)
sleep 1
"$BIN/vpf-rsi-emulator" --port "$PORT" --start 500,0,800,0,90,0 --seconds 600 2>"$OUT/emulator.log" &
PIDS+=($!)
"$BIN/vpf-sim" --mode camera --env-id 0 --path "$PATH_CSV" --domain "$DOMAIN" 2>"$OUT/camera.log" &
PIDS+=($!)

echo "== vpf eval against the gateway"
"$BIN/vpf-eval" --policy "$CKPT" --drive-env 0 --domain "$DOMAIN" --path "$PATH_CSV" --runs "$RUNS" --direction both \
  --json "$OUT/robot.json" --plots "$OUT/robot_plots"
echo "== vpf eval in its own simulation"
"$BIN/vpf-eval" --policy "$CKPT" --path "$PATH_CSV" --runs "$RUNS" --direction both --json "$OUT/sim.json" --domain "$DOMAIN" \
  --plots "$OUT/sim_plots"
cleanup
trap - EXIT
mean_error() {  # the mean of the runs' mean errors in an eval JSON
  grep -o '"mean_error_mm": *[0-9.eE+-]*' "$1" | sed 's/.*: *//' | awk '{s += $1; n++} END {printf "%.3f", s / n}'
}
echo "== mean error over $RUNS runs: robot loop $(mean_error "$OUT/robot.json") mm, simulation" \
  "$(mean_error "$OUT/sim.json") mm (gateway summary: $OUT/gateway.json)"

#!/usr/bin/env bash
# The variants table of docs/variants.md: the paper's two methods and our
# variants, each trained here at one reduced budget and evaluated closed loop on the test
# path and three paths no policy trained on, on the drawn workbench and on randomised
# workbenches (seeds no training episode used) with camera noise.
#
#   sl           SL-E            expert data, E epochs (the paper's SL-only at budget E)
#   hybrid       SL-E/2 + PPO    the same SL run's epoch-E/2 checkpoint + E/2 PPO episodes
#   corrective   SL-E corrective expert data + K off-path samples per step labelled back
#   random       SL-E randomised expert data on randomised workbenches
#   random_corr  SL-E both       randomised workbenches and corrective samples
#
# Every process talks DDS on one domain (sim -> trainer, trainer <-> env sims), as in
# `vpf demo`. Usage:  scripts/variants.sh [OUT]   (default out/variants)
# Environment: EPOCHS (24), RUNS (10), CORRECTIVE (1), NOISE (8), VPF_DOMAIN (176),
# VPF_BIN (build/bin), EXTRA ("LABEL=CHECKPOINT ..." more rows, e.g. a `vpf demo` run's
# policies). About an hour on 2 cores at the defaults. Re-running continues: checkpoints
# in OUT/checkpoints and eval files in OUT/metrics that exist are kept.
# EPOCHS below ~16 leaves the hybrid's SL-EPOCHS/2 start before the SL loss leaves its
# plateau (epochs 6-8 here): it loses the line and PPO cannot recover it in a few updates.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${VPF_BIN:-build/bin}
OUT=${1:-out/variants}
EPOCHS=${EPOCHS:-24}
RUNS=${RUNS:-10}
CORRECTIVE=${CORRECTIVE:-1}
NOISE=${NOISE:-8}
DOMAIN=${VPF_DOMAIN:-176}
EPISODES=2
HALF=$((EPOCHS / 2))
PATHS=(test uturn sarcs corners)
UNSEEN=(--randomise --noise "$NOISE" --seed 1001)  # training episodes use seeds 1..EPISODES

for exe in vpf; do
  [[ -x "$BIN/$exe" ]] || { echo "scripts/variants.sh: $BIN/$exe not built (needs -DVPF_WITH_TORCH=ON)" >&2; exit 1; }
done
"$BIN/vpf" train --help > /dev/null 2>&1 || { echo "scripts/variants.sh: $BIN/vpf has no trainer (build with libtorch)" >&2; exit 1; }
mkdir -p "$OUT"/{logs,checkpoints,metrics,work}
say() { echo "[variants $(date +%T)] $*" >&2; }
children=()
cleanup() { for p in "${children[@]}"; do kill "$p" 2> /dev/null || true; done; }
trap cleanup EXIT INT TERM

# train_sl NAME SIM_OPTIONS...: a live expert sim publishes, `vpf train sl` collects and trains.
train_sl() {
  local name=$1
  shift
  [[ -f "$OUT/checkpoints/${name}_sl$EPOCHS.ckpt" ]] && { say "SL $name: kept $OUT/checkpoints/${name}_sl$EPOCHS.ckpt"; return; }
  say "SL $name: collecting $EPISODES expert episodes ($*) and training $EPOCHS epochs"
  "$BIN/vpf" sim --mode expert --path train --episodes "$EPISODES" --direction both --domain "$DOMAIN" \
    --wait-subscribers 1 --wait-timeout 120 --quiet "$@" > "$OUT/logs/sim_$name.log" 2>&1 &
  local sim=$!
  children+=("$sim")
  "$BIN/vpf" train sl --domain "$DOMAIN" --episodes "$EPISODES" --epochs "$EPOCHS" --checkpoint-at "$HALF" \
    --threads 2 --out "$OUT/work/sl_$name" --wait-timeout 120 --no-status > "$OUT/logs/train_sl_$name.log" 2>&1
  wait "$sim"
  grep -E "collected|summary" "$OUT/logs/train_sl_$name.log" | sed 's/^/    /' >&2
  cp "$OUT/work/sl_$name/actor_sl_epoch$(printf %04d "$EPOCHS").ckpt" "$OUT/checkpoints/${name}_sl$EPOCHS.ckpt"
}

train_sl sl
train_sl corrective --corrective "$CORRECTIVE"
train_sl random --randomise
train_sl random_corr --randomise --corrective "$CORRECTIVE"

train_hybrid() {
[[ -f "$OUT/checkpoints/hybrid_sl${HALF}_ppo$HALF.ckpt" ]] && { say "hybrid: kept $OUT/checkpoints/hybrid_sl${HALF}_ppo$HALF.ckpt"; return; }
say "hybrid: PPO for $HALF episodes from the SL run's epoch-$HALF checkpoint, 2 env sims"
for env in 0 1; do
  "$BIN/vpf" sim --mode env --env-id "$env" --path train --domain "$DOMAIN" --quiet > "$OUT/logs/sim_env$env.log" 2>&1 &
  children+=("$!")
done
"$BIN/vpf" train ppo --init "$OUT/work/sl_sl/actor_sl_epoch$(printf %04d "$HALF").ckpt" --out "$OUT/work/ppo" \
  --env-ids 0,1 --epochs "$HALF" --path train --domain "$DOMAIN" --threads 2 --no-status > "$OUT/logs/train_ppo.log" 2>&1
cleanup
children=()
grep -E "summary" "$OUT/logs/train_ppo.log" | sed 's/^/    /' >&2
cp "$OUT/work/ppo/actor_hybrid_epoch$(printf %04d "$HALF").ckpt" "$OUT/checkpoints/hybrid_sl${HALF}_ppo$HALF.ckpt"
}
train_hybrid

declare -A POLICY=([sl]="$OUT/checkpoints/sl_sl$EPOCHS.ckpt" [hybrid]="$OUT/checkpoints/hybrid_sl${HALF}_ppo$HALF.ckpt"
                   [corrective]="$OUT/checkpoints/corrective_sl$EPOCHS.ckpt" [random]="$OUT/checkpoints/random_sl$EPOCHS.ckpt"
                   [random_corr]="$OUT/checkpoints/random_corr_sl$EPOCHS.ckpt")
declare -A LABEL=([sl]="SL-$EPOCHS" [hybrid]="Hybrid-$HALF+$HALF" [corrective]="SL-$EPOCHS corrective"
                  [random]="SL-$EPOCHS randomised" [random_corr]="SL-$EPOCHS randomised+corrective")
ORDER=(sl hybrid corrective random random_corr)
for entry in ${EXTRA:-}; do  # LABEL=CHECKPOINT: evaluated like the others, one more row
  label=${entry%%=*}
  name="extra_$(echo "$label" | tr -c 'A-Za-z0-9\n' '_')"
  POLICY[$name]=${entry#*=}
  LABEL[$name]=$label
  ORDER+=("$name")
done

for name in "${ORDER[@]}"; do
  for path in "${PATHS[@]}"; do
    for bench in drawn unseen; do
      extra=()
      [[ $bench == unseen ]] && extra=("${UNSEEN[@]}")
      json="$OUT/metrics/${name}__${path}__$bench.json"
      log="$OUT/logs/eval_${name}__${path}__$bench.log"
      [[ -f "$json" ]] && continue
      "$BIN/vpf" eval --policy "${POLICY[$name]}" --path "$path" --runs "$RUNS" --json "$json" --quiet "${extra[@]}" \
        > "$log" 2>&1 || { echo "scripts/variants.sh: eval failed, see $log" >&2; exit 1; }
      say "eval ${LABEL[$name]} on $path ($bench): $(grep -E '^  error' "$log" | tr -s ' ')"
    done
  done
done

cells=()
for name in "${ORDER[@]}"; do
  for path in "${PATHS[@]}"; do
    for bench in drawn unseen; do cells+=("${LABEL[$name]}|$path $bench=$OUT/metrics/${name}__${path}__$bench.json"); done
  done
done
"$BIN/vpf" eval --table --baseline "SL-$EPOCHS" "${cells[@]}" | tee "$OUT/variants_table.md"
say "done: $OUT/variants_table.md"

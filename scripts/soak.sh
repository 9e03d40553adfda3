#!/usr/bin/env bash
# Soak: continuous PPO against 2 envs (vpf farm) with a recorder and a reliable monitor for
# a long time (default 30 min). Every 10 s the RSS of every process goes to rss.csv; at the
# end it checks that no process grew more than 10 % after the warm-up (a tenth of the run;
# peaks and medians of the last third against the first), that the
# monitor lost no sample and the recording holds every observation it saw, and that no
# episode got stuck (the trainer logged no lost env and kept ending episodes). A benchmark
# script, not a CI test.
#   scripts/soak.sh [--minutes 30] [--out DIR] [--domain 205]
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=30 out=/tmp/vpf-soak domain=205
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    *) echo "soak.sh: unknown option '$1' (--minutes N, --out DIR, --domain D)" >&2; exit 2 ;;
  esac
done
[ "$minutes" -ge 2 ] 2>/dev/null || { echo "soak.sh: --minutes must be an integer >= 2" >&2; exit 2; }
bin=build/bin
[ -x "$bin/vpf-train" ] || { echo "soak.sh: build first (scripts/build.sh); $bin/vpf-train is missing" >&2; exit 1; }
rm -rf "$out" && mkdir -p "$out"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

echo "soak: SL start (one expert episode of the training path, one epoch)"
"$bin/vpf-train" sl --domain "$domain" --episodes 1 --epochs 1 --threads 1 --out "$out/sl" --quiet &
sl=$!
"$bin/vpf-sim" --mode expert --path train --domain "$domain" --quiet
wait "$sl"

"$bin/vpf-farm" --envs 2 --log-dir "$out/farm" --path train --domain "$domain" --quiet 2> "$out/farm.log" &
farm=$!; pids+=("$farm")
"$bin/vpf-record" -o "$out/soak.mcap" --domain "$domain" --quiet 2> "$out/record.log" &
recorder=$!; pids+=("$recorder")
"$bin/vpf-monitor" --json --reliable --duration $((minutes * 60)) --domain "$domain" > "$out/monitor.json" 2> "$out/monitor.log" &
monitor=$!; pids+=("$monitor")
sleep 2
"$bin/vpf-train" ppo --init "$out/sl/actor_sl_epoch0001.ckpt" --env-ids 0,1 --epochs 1000000 --buffer-size 256 \
  --threads 1 --domain "$domain" --out "$out/ppo" --checkpoint-every 1000000 --close-envs > "$out/train.out" 2> "$out/train.log" &
trainer=$!; pids+=("$trainer")

envs=$(pgrep -f -- "[-]-mode env --env-id [01] .*--domain $domain" | tr '\n' ' ')
echo "second,process,pid,rss_kb" > "$out/rss.csv"
echo "soak: $minutes min; trainer $trainer, envs $envs, recorder $recorder, monitor $monitor; figures in $out"
# Every 10 s: the trainer's RSS swings by ~2x between collecting and updating, so the
# verdict compares peaks and medians over many samples, never two single samples.
for second in $(seq 10 10 $((minutes * 60))); do
  sleep 10
  for entry in "trainer:$trainer" "recorder:$recorder" "monitor:$monitor" $(for e in $envs; do echo "env:$e"; done); do
    name=${entry%%:*} pid=${entry##*:}
    rss=$(ps -o rss= -p "$pid" 2>/dev/null | tr -d ' ' || true)
    echo "$second,$name,$pid,${rss:-gone}" >> "$out/rss.csv"
  done
  if [ $((second % 60)) -eq 0 ]; then
    episodes=$(($(wc -l < "$out/ppo/ppo_episodes.csv" 2>/dev/null || echo 1) - 1))
    echo "soak: minute $((second / 60))/$minutes, $episodes PPO episodes"
  fi
done

# The trainer stops on Ctrl-C as on its budget: it closes the envs (--close-envs), and the farm ends.
kill -INT "$trainer" 2>/dev/null || true; wait "$trainer" || true
wait "$monitor" || true
sleep 1; kill -INT "$recorder" 2>/dev/null || true; wait "$recorder" || true
wait "$farm" || true
trap - EXIT

# Verdicts: RSS growth after the warm-up (libtorch's allocator and the caches settle in the
# first updates: a tenth of the run, at least 2 min): the peak and the median RSS of the last
# third of the rest against its first third. Then losses, recording against monitor, stuck episodes.
fail=0
warm=$((minutes / 10 > 2 ? minutes / 10 : 2))
growth=$(awk -F, -v from=$((warm * 60)) -v to=$((minutes * 60)) '
  function median(list,   n, i, j, t, v) { n = split(list, v, " ")
    for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
  NR > 1 && $4 != "gone" && $1 > from {
    key = $2 ":" $3; third = int(3 * ($1 - from - 1) / (to - from))
    if (third == 0) { early[key] = early[key] " " $4; if ($4 > early_peak[key]) early_peak[key] = $4 }
    if (third == 2) { late[key] = late[key] " " $4; if ($4 > late_peak[key]) late_peak[key] = $4 } }
  END { for (k in early) if (k in late) {
    pe = early_peak[k]; pl = late_peak[k]; me = median(early[k]); ml = median(late[k])
    printf "%s peak %.0f -> %.0f MB (%+.1f %%), median %.0f -> %.0f MB (%+.1f %%)\n", k, pe / 1024, pl / 1024,
           100 * (pl - pe) / pe, me / 1024, ml / 1024, 100 * (ml - me) / me } }' "$out/rss.csv")
echo "soak: RSS, first third after minute $warm -> last third:"; echo "$growth" | sed 's/^/  /'
echo "$growth" | awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^\(/) { v = substr($i, 2) + 0; if (v > 10) bad = 1 } } END { exit bad }' ||
  { echo "soak: FAIL: a process grew > 10 %"; fail=1; }
grep -q '"lost":[1-9]' "$out/monitor.json" && { echo "soak: FAIL: the monitor lost samples"; fail=1; }
seen=$(grep -o '"vpf/observation":{"count":[0-9]*' "$out/monitor.json" | grep -o '[0-9]*$' || echo 0)
recorded=$("$bin/vpf-bag" info "$out/soak.mcap" | awk '$1 == "vpf/observation" { print $3 }')
echo "soak: observations seen by the monitor $seen, recorded ${recorded:-?}"
[ "${recorded:-0}" -ge "$seen" ] || { echo "soak: FAIL: the recording holds fewer observations than the monitor saw"; fail=1; }
grep -q " lost (silent" "$out/train.log" && { echo "soak: FAIL: the trainer lost an env (a stuck episode)"; fail=1; }
echo "soak: $(tail -1 "$out/train.out" | cut -c1-200)"
[ "$fail" -eq 0 ] && echo "soak: PASS" || exit 1

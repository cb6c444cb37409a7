#!/usr/bin/env bash
# motiond's own loop with and without a DDS subscriber: the UR5-like 6-axis example at 1 kHz
# (computed torque, telemetry on), run alone and then with `motionctl record` reading every
# cycle, round by round so both see the same machine. Prints the loop's wake latency p99 and
# max in both (from motiond's exit summary), their ratio, and the share of cycles the recorder
# received (rows / cycles it was subscribed for).
#
# With `pinned` as 4th argument the loop runs alone on CPU 1 (rt.cpu: 1) and everything else —
# motiond's non-RT threads and the recorder — on CPU 0, as the deployment drop-in does.
#
# usage: tools/bench/dds_subscribers_wake.sh [rounds=2] [seconds=20] [domain=42] [pinned]
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-2}
seconds=${2:-20}
domain=${3:-42}
pinned=${4:-}
others=""
motiond=build/bin/motiond
motionctl=build/bin/motionctl
[ -x "$motiond" ] && [ -x "$motionctl" ] || { echo "build first: tools/setup-debian.sh" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s#\.\./robots/#$PWD/config/robots/#" config/examples/ur5_ctc.yaml > "$work/bench.yaml"
printf 'dds:\n  domain_id: %s\n' "$domain" >> "$work/bench.yaml"
if [ "$pinned" = pinned ]; then
  sed -i 's/^clock: real$/clock: real\nrt:\n  cpu: 1/' "$work/bench.yaml"
  others="taskset -c 0"
fi
record_s=$((seconds - 4))

json_field() {  # json_field FILE section key
  awk -v key="\"$3\"" -v section="\"$2\"" '
    $0 ~ section {in_s=1} in_s && $0 ~ key {gsub(/[^0-9]/, "", $2); print $2; exit}' "$1"
}

printf "%-6s %-16s %12s %12s %10s\n" round subscribers "wake p99" "wake max" delivered
sum_alone=0; sum_with=0
for r in $(seq 1 "$rounds"); do
  $others "$motiond" --config "$work/bench.yaml" --duration "$seconds" --stats-json "$work/alone$r.json" --log-level warn > /dev/null
  a99=$(( $(json_field "$work/alone$r.json" wake_latency_ns p99) / 1000 ))
  amax=$(( $(json_field "$work/alone$r.json" wake_latency_ns max) / 1000 ))
  printf "%-6s %-16s %9d us %9d us %10s\n" "$r" none "$a99" "$amax" -

  $others "$motiond" --config "$work/bench.yaml" --duration "$seconds" --stats-json "$work/with$r.json" --log-level warn > /dev/null &
  daemon=$!
  sleep 2
  $others "$motionctl" --domain "$domain" --timeout 10 record --duration "$record_s" --out "$work/rec$r.csv" > /dev/null 2>&1
  wait "$daemon"
  w99=$(( $(json_field "$work/with$r.json" wake_latency_ns p99) / 1000 ))
  wmax=$(( $(json_field "$work/with$r.json" wake_latency_ns max) / 1000 ))
  # Delivered: the rows against the cycles from the first recorded one to the last.
  share=$(awk -F, 'NR == 2 {first = $1} NR > 1 {last = $1; n++} END { printf "%.3f%%", 100 * n / (last - first + 1) }' "$work/rec$r.csv")
  printf "%-6s %-16s %9d us %9d us %10s\n" "$r" "motionctl record" "$w99" "$wmax" "$share"
  sum_alone=$((sum_alone + a99)); sum_with=$((sum_with + w99))
done
awk -v a="$sum_alone" -v w="$sum_with" 'BEGIN { printf "wake p99 with / without a subscriber: %.2f\n", (a > 0 ? w / a : 0) }'

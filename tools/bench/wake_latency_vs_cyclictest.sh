#!/usr/bin/env bash
# Wake latency of motiond's loop against cyclictest (rt-tests) on the same machine, same
# SCHED_FIFO priority and period, interleaved round by round so both see the same noise.
# Both are reduced the same way: 1 µs bins, p99 = upper edge of the bin holding the 99th
# percentile, max exact. Prints per-round figures and the ratios motiond / cyclictest.
#
# usage: tools/bench/wake_latency_vs_cyclictest.sh [rounds=3] [seconds_per_round=10] [priority=80] [period_us=1000]
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-3}
seconds=${2:-10}
priority=${3:-80}
period_us=${4:-1000}
motiond=build/bin/motiond
command -v cyclictest >/dev/null || { echo "cyclictest not found: apt-get install rt-tests" >&2; exit 1; }
[ -x "$motiond" ] || { echo "$motiond not built: run tools/setup-debian.sh" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$motiond" --print-default-config |
  sed -e "s/^  priority: .*/  priority: $priority/" -e "s/^  period_us: .*/  period_us: $period_us/" > "$work/bench.yaml"
loops=$((seconds * 1000000 / period_us))

json_field() {  # json_field FILE a.b : a tiny reader for the two numbers we need
  awk -v key="\"$3\"" -v section="\"$2\"" '
    $0 ~ section {in_s=1} in_s && $0 ~ key {gsub(/[^0-9]/, "", $2); print $2; exit}' "$1"
}

total_m99=0; total_mmax=0; total_c99=0; total_cmax=0
printf "%-6s %14s %14s %14s %14s\n" round "motiond p99" "cyclictest p99" "motiond max" "cyclictest max"
for r in $(seq 1 "$rounds"); do
  "$motiond" --config "$work/bench.yaml" --duration "$seconds" --stats-json "$work/m$r.json" --log-level warn > /dev/null
  m99=$(( $(json_field "$work/m$r.json" wake_latency_ns p99) / 1000 ))
  mmax=$(( $(json_field "$work/m$r.json" wake_latency_ns max) / 1000 ))
  cyclictest -m -q -p "$priority" -i "$period_us" -l "$loops" -t 1 -h 20000 > "$work/c$r.txt"
  read -r c99 cmax < <(awk '
    /^[0-9]/ {bin[$1+0]=$2+0; n+=$2; if ($1+0 > top) top=$1+0}
    /# Max Latencies/ {max=$4+0}
    END {need=0.99*n; s=0; for (b=0; b<=top; b++) {s+=bin[b]; if (s>=need) {print b+1, max; exit}}}' "$work/c$r.txt")
  printf "%-6s %11d us %11d us %11d us %11d us\n" "$r" "$m99" "$c99" "$mmax" "$cmax"
  total_m99=$((total_m99 + m99)); total_mmax=$((total_mmax + mmax))
  total_c99=$((total_c99 + c99)); total_cmax=$((total_cmax + cmax))
done
awk -v a="$total_m99" -v b="$total_c99" -v c="$total_mmax" -v d="$total_cmax" 'BEGIN {
  printf "ratio motiond/cyclictest (mean over rounds): p99 %.2f (goal <= 1.2), max %.2f (goal <= 1.5)\n", a/b, c/d }'

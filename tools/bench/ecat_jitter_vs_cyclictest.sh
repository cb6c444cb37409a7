#!/usr/bin/env bash
# Cycle jitter of the EtherCAT master against cyclictest (rt-tests) on the same machine, same
# SCHED_FIFO priority and period, interleaved round by round so both see the same noise. The
# master runs in one network namespace and motion-ecat-sim (slaves drifting +100 / −100 ppm) in
# another, joined by a veth pair this script makes and removes; no frame leaves the pair. Both
# are reduced the same way: p99 = upper edge of the 1 µs bin holding the 99th percentile, max
# exact. Also prints the master's DC phase error (as it measures it) and its lost frames.
#
# usage (root): tools/bench/ecat_jitter_vs_cyclictest.sh [rounds=3] [seconds_per_round=10] [priority=80] [periods_us="1000 250"]
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-3}
seconds=${2:-10}
priority=${3:-80}
periods=${4:-"1000 250"}
sim=build/bin/motion-ecat-sim
master=build/bin/motion-ecat-cycle
command -v cyclictest >/dev/null || { echo "cyclictest not found: apt-get install rt-tests" >&2; exit 1; }
[ -x "$sim" ] && [ -x "$master" ] || { echo "build motion-ecat-sim and motion-ecat-cycle first" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "needs root (network namespaces, AF_PACKET, SCHED_FIFO)" >&2; exit 1; }

. "$(dirname "$0")/ecat_veth_pair.sh"
ecat_veth_pair bench b

field() { sed -n "s/.*\"$2\": {[^}]*\"$3\": \([-0-9.]*\).*/\1/p" "$1"; }
scalar() { sed -n "s/.*\"$2\": \([0-9]*\).*/\1/p" "$1"; }

for period_us in $periods; do
  loops=$((seconds * 1000000 / period_us))
  total_m99=0 total_mmax=0 total_c99=0 total_cmax=0
  echo "period $period_us us"
  printf "%-6s %12s %14s %12s %14s %22s %8s\n" round "master p99" "cyclictest p99" "master max" "cyclictest max" "DC phase mean/p99/max" lost
  for r in $(seq 1 "$rounds"); do
    ip netns exec "$ns_s" "$sim" --interface "$if_s" --slaves 2 --drift-ppm 100,-100 --priority $((priority - 10)) 2>"$work/sim$r.log" &
    sim_pid=$!
    sleep 0.3
    ip netns exec "$ns_m" "$master" --interface "$if_m" --slaves 2 --period-us "$period_us" --seconds "$seconds" \
      --priority "$priority" --json "$work/m$r.json" >/dev/null
    kill "$sim_pid"; wait "$sim_pid" 2>/dev/null || true; sim_pid=""
    m99=$(( $(field "$work/m$r.json" wake_latency_ns p99) / 1000 ))
    mmax=$(( $(field "$work/m$r.json" wake_latency_ns max) / 1000 ))
    dc="$(field "$work/m$r.json" dc_phase_error_ns mean)/$(field "$work/m$r.json" dc_phase_error_ns p99)/$(field "$work/m$r.json" dc_phase_error_ns max) ns"
    lost=$(scalar "$work/m$r.json" frames_lost)
    cyclictest -m -q -p "$priority" -i "$period_us" -l "$loops" -t 1 -h 20000 > "$work/c$r.txt"
    read -r c99 cmax < <(awk '
      /^[0-9]/ {bin[$1+0]=$2+0; n+=$2; if ($1+0 > top) top=$1+0}
      /# Max Latencies/ {max=$4+0}
      END {need=0.99*n; s=0; for (b=0; b<=top; b++) {s+=bin[b]; if (s>=need) {print b+1, max; exit}}}' "$work/c$r.txt")
    printf "%-6s %9d us %11d us %9d us %11d us %22s %8s\n" "$r" "$m99" "$c99" "$mmax" "$cmax" "$dc" "$lost"
    total_m99=$((total_m99 + m99)); total_mmax=$((total_mmax + mmax))
    total_c99=$((total_c99 + c99)); total_cmax=$((total_cmax + cmax))
  done
  awk -v a="$total_m99" -v b="$total_c99" -v c="$total_mmax" -v d="$total_cmax" -v p="$period_us" 'BEGIN {
    printf "ratio master/cyclictest at %d us (mean over rounds): p99 %.2f, max %.2f\n", p, a/(b>0?b:1), c/(d>0?d:1) }'
done

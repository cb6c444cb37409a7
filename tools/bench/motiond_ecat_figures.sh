#!/usr/bin/env bash
# The figures of motiond itself on EtherCAT (config/examples/ethercat/two_drives.yaml against
# motion-ecat-sim across a veth pair this script makes and removes; no frame leaves the pair):
#  1. motiond's cycle wake latency at each period against cyclictest (rt-tests) at the same
#     SCHED_FIFO priority and period, interleaved round by round so both see the same noise, and
#     their ratio. Both reduced alike: p99 = upper edge of the 1 us bin holding the 99th percentile,
#     max exact.
#  2. the DC phase error (slaves' system time − motiond's t_k time base, counted from OP on) with
#     the slaves drifting +100 / −100 ppm, from motiond's own histogram (--stats-json; the same
#     figures motiond/stats carries): mean, |p99|, |max|.
#  3. the time from a lost frame (motion-ecat-sim --drop F:N) to the group stop, from motiond's log:
#     frame F is sent in loop cycle F − 1; the stop's cycle minus that, in cycles and on the t_k
#     grid in us (cycles × period).
# Every run counts: a round whose motiond lost frames it was not told to lose is printed with its
# losses, not dropped.
#
# usage (root): tools/bench/motiond_ecat_figures.sh [rounds=3] [seconds_per_round=10] [priority=80] [periods_us="1000 250"]
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-3}
seconds=${2:-10}
priority=${3:-80}
periods=${4:-"1000 250"}
sim=build/bin/motion-ecat-sim
daemon=build/bin/motiond
example=config/examples/ethercat/two_drives.yaml
for tool in cyclictest jq; do command -v "$tool" >/dev/null || { echo "$tool not found (apt-get install rt-tests jq)" >&2; exit 1; }; done
[ -x "$sim" ] && [ -x "$daemon" ] || { echo "build motion-ecat-sim and motiond first" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "needs root (network namespaces, AF_PACKET, SCHED_FIFO)" >&2; exit 1; }

. "$(dirname "$0")/ecat_veth_pair.sh"
ecat_veth_pair fig f

# The example at period P, on this pair's interface, at the given priority, without DDS.
config_for() {
  sed -e "s/interface: ecat0/interface: $if_m/" -e "s/^  period_us: 1000\$/  period_us: $1\n  priority: $priority/" \
    "$example" > "$work/cfg$1.yaml"
  printf 'dds:\n  enabled: false\n' >> "$work/cfg$1.yaml"
  echo "$work/cfg$1.yaml"
}
start_sim() {
  ip netns exec "$ns_s" "$sim" --interface "$if_s" --slaves 2 --drift-ppm 100,-100 --priority $((priority - 10)) "$@" \
    2>"$work/sim.log" &
  sim_pid=$!
  sleep 0.3
}
stop_sim() { kill "$sim_pid"; wait "$sim_pid" 2>/dev/null || true; sim_pid=""; }
# The loop cycle of the first log line of motiond's last lost-frame run that matches $1.
cycle_of() { grep -o "\[cycle [0-9]*\] $1" "$work/l.log" | head -1 | sed 's/\[cycle \([0-9]*\)\].*/\1/'; }
cyclictest_p99_max() {
  cyclictest -m -q -p "$priority" -i "$1" -l "$2" -t 1 -h 20000 > "$work/c.txt"
  awk '
    /^[0-9]/ {bin[$1+0]=$2+0; n+=$2; if ($1+0 > top) top=$1+0}
    /# Max Latencies/ {max=$4+0}
    END {need=0.99*n; s=0; for (b=0; b<=top; b++) {s+=bin[b]; if (s>=need) {print b+1, max; exit}}}' "$work/c.txt"
}

echo "motiond on EtherCAT ($example), 2 simulated slaves at +100/-100 ppm, SCHED_FIFO $priority, $rounds rounds of $seconds s"
for period_us in $periods; do
  cfg=$(config_for "$period_us")
  loops=$((seconds * 1000000 / period_us))
  total_m99=0 total_mmax=0 total_c99=0 total_cmax=0
  echo "period $period_us us"
  printf "%-6s %12s %14s %12s %14s %34s %6s %6s\n" round "motiond p99" "cyclictest p99" "motiond max" "cyclictest max" \
    "DC phase mean/|p99|/|max| (ns)" lost faults
  for r in $(seq 1 "$rounds"); do
    start_sim
    ip netns exec "$ns_m" "$daemon" --config "$cfg" --duration "$seconds" --stats-json "$work/m.json" >"$work/m$r.log" 2>&1 || true
    stop_sim
    m99=$(( $(jq '.wake_latency_ns.p99' "$work/m.json") / 1000 ))
    mmax=$(( $(jq '.wake_latency_ns.max' "$work/m.json") / 1000 ))
    dc=$(jq -r '.buses[0].dc_phase_error_ns | "\(.mean | round)/\(.abs_p99)/\(.abs_max)"' "$work/m.json")
    lost=$(jq '.buses[0].frames_lost' "$work/m.json")
    faults=$(jq '.faults' "$work/m.json")
    read -r c99 cmax < <(cyclictest_p99_max "$period_us" "$loops")
    printf "%-6s %9d us %11d us %9d us %11d us %34s %6s %6s\n" "$r" "$m99" "$c99" "$mmax" "$cmax" "$dc" "$lost" "$faults"
    total_m99=$((total_m99 + m99)); total_mmax=$((total_mmax + mmax))
    total_c99=$((total_c99 + c99)); total_cmax=$((total_cmax + cmax))
  done
  awk -v a="$total_m99" -v b="$total_c99" -v c="$total_mmax" -v d="$total_cmax" -v p="$period_us" 'BEGIN {
    printf "ratio motiond/cyclictest at %d us (sums over rounds): p99 %.2f, max %.2f\n", p, a/(b>0?b:1), c/(d>0?d:1) }'
done

# Lost frames: 10 from frame F on, 0.5 s in: after OP and the group's enable (tens of cycles), within
# the program, and early, so that a loaded machine has less time to fault the bus first. A run counts if no
# frame_lost fault came before frame F could be missed (a loaded machine without PREEMPT_RT can
# hold the veth's soft interrupts for three periods); up to three runs per round, each repeat said.
limit=$(sed -n 's/^ *lost_frame_limit: \([0-9]*\)/\1/p' "$example")
for period_us in $periods; do
  cfg=$(config_for "$period_us")
  drop_at=$((500000 / period_us))
  echo "lost frames at $period_us us: motion-ecat-sim --drop $drop_at:10 (frame $drop_at is sent in loop cycle $((drop_at - 1)); lost_frame_limit $limit)"
  for r in $(seq 1 "$rounds"); do
    kept=""
    for attempt in 1 2 3; do
      start_sim --drop "$drop_at:10"
      ip netns exec "$ns_m" "$daemon" --config "$cfg" --duration 4 --stats-json "$work/l.json" >"$work/l.log" 2>&1 || true
      stop_sim
      fault=$(cycle_of '[^]]*fault frame_lost' || true)
      stopc=$(cycle_of 'group [^ ]* state enabled -> stopping' || true)
      if [ -n "$fault" ] && [ "$fault" -lt $((drop_at - 1 + limit)) ]; then
        echo "[ load ] round $r run $attempt: frame_lost fault in loop cycle $fault, before the injection could cause it; the run is repeated"
        continue
      fi
      kept=yes
      break
    done
    if [ -z "$kept" ]; then
      echo "round $r: no run kept the premise in 3 runs (no figure)"
      continue
    fi
    skipped=$(jq '.skipped_cycles' "$work/l.json")
    if [ -z "$stopc" ] || [ -z "$fault" ]; then
      echo "round $r: no frame_lost fault or no group stop in the log (first fault: $(cycle_of '[^]]*fault [a-z_]*' || echo none))"
      continue
    fi
    n=$((stopc - (drop_at - 1)))
    echo "round $r: frame_lost fault in loop cycle $fault, group stop in cycle $stopc: $n cycles = $((n * period_us)) us on the t_k grid after the first lost frame was sent ($skipped periods skipped in the run: the loop's cycle count runs that much ahead of the frames at most)"
  done
done

#!/bin/sh
# Instructions per call of motiond's RNEA, CRBA and forward dynamics against KDL's, counted by
# callgrind: unlike time, the count does not move with the load of a shared machine. Each
# figure is a function's inclusive instruction count over all its calls during motion-bench's
# own benchmarks, divided by the number of calls; the ratio is KDL's over ours.
#
# Usage: tools/bench/instructions_per_call.sh [path/to/motion-bench] [benchmark_min_time_s]
set -eu
bench=${1:-build/bin/motion-bench}
min_time=${2:-0.5}
command -v valgrind >/dev/null 2>&1 || { echo "$0: valgrind is not installed" >&2; exit 1; }
[ -x "$bench" ] || { echo "$0: $bench is not an executable" >&2; exit 1; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --compress-strings=no --compress-pos=no --callgrind-out-file="$out" \
  "$bench" --benchmark_filter='^BM_(Kdl)?(Rnea|Crba|ForwardDynamics)$' --benchmark_min_time="$min_time" \
  --benchmark_repetitions=1 --benchmark_enable_random_interleaving=false --benchmark_format=json \
  >/dev/null 2>&1
# A call record is "cfn=<callee>", "calls=<count> <target>", then "<line> <inclusive Ir>".
awk '
  /^cfn=/ { name = substr($0, 5) }
  /^calls=/ { split($0, f, /[= ]/); n = f[2]; getline; calls[name] += n; ir[name] += $2 }
  function per_call(prefix,   k, best) {
    best = 0
    for (k in calls) if (index(k, prefix) == 1 && ir[k] / calls[k] > best) best = ir[k] / calls[k]
    return best
  }
  function row(label, ours, peer,   a, b) {
    a = per_call(ours); b = per_call(peer)
    if (a == 0 || b == 0) { printf "%-20s %12s %12s %8s\n", label, "-", "-", "missing"; return }
    printf "%-20s %12.0f %12.0f %7.2fx\n", label, a, b, b / a
  }
  END {
    printf "%-20s %12s %12s %8s\n", "instructions/call", "ours", "KDL", "ratio"
    row("RNEA", "motion::control::rnea(", "KDL::ChainIdSolver_RNE::CartToJnt(")
    row("CRBA", "motion::control::crba(", "KDL::ChainDynParam::JntToMass(")
    row("forward dynamics", "motion::control::ForwardDynamics::compute(", "KDL::ChainFdSolver_RNE::CartToJnt(")
  }' "$out"

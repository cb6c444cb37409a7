#!/bin/bash
# Boots user-mode Linux with the host root over hostfs, runs the HIL GoogleTest binary inside it
# on vcan0 (one process and one XML per scenario), and reads the results back from files.
#   run_hil.sh <hil_test binary> <output dir> <timeout s> [gtest filter] [--fixture]
# Exit status: non-zero on any failure and on a VM that does not finish within the timeout.
# A loaded host can stall the whole VM for tens of ms, which no scenario's bound survives. Each
# scenario therefore runs beside a probe (vm_init.sh: cyclictest at priority 99) that measures
# how long the VM stood still. A scenario that fails its first try gets a second one in a fresh
# VM only when the probe measured a stall of at least one period of the fastest loop (1 ms at
# the test master's 1 kHz) during it; any other first-try failure fails the run. Both results
# are kept (results/<scenario>.xml, results/<scenario>.retry.xml), and the report ends with
# `first try: N of M`, on the console and in figures.txt.
# With --fixture (the ctest set-up step) it fails only when the VM could not run at all, so that
# each scenario's own ctest test reports its verdict and check_result.sh reports a VM timeout.
set -u
bin=$(readlink -f "$1")
out=$(readlink -m "$2")
timeout_s=${3:-240}
filter=${4:-*}
fixture=${5:-}
here=$(dirname "$(readlink -f "$0")")
uml=$(command -v linux.uml || command -v linux || true)
if [ -z "$uml" ]; then
  echo "run_hil: user-mode-linux (linux.uml) is not installed" >&2
  exit 1
fi
# The VM stands for a real-time controller box: a higher CFS weight on the host (when allowed)
# keeps other host load from stalling it for tens of ms. Not SCHED_FIFO: a VM that is busy all
# the time would then run into the host's RT throttling (a 50 ms stop every second).
rt_host=""
nice -n -10 true 2>/dev/null && rt_host="nice -n -10"
run_vm() {  # run_vm <output dir> <gtest filter>
  rm -rf "$1"
  mkdir -p "$1"
  timeout --kill-after=5 "$timeout_s" $rt_host "$uml" mem=768M root=/dev/root rootfstype=hostfs rootflags=/ rw \
    init="$here/vm_init.sh" hil_bin="$bin" hil_out="$1" hil_filter="$2" \
    con=null con0=fd:0,fd:1 < /dev/null > "$1/console.log" 2>&1
}
run_vm "$out" "$filter"
vm_rc=$?
[ -f "$out/tests.log" ] && cat "$out/tests.log"
if [ ! -f "$out/done" ]; then
  echo "run_hil: the VM did not finish (exit $vm_rc after at most ${timeout_s}s); see $out/console.log" >&2
  tail -n 20 "$out/console.log" >&2
  echo "timeout" > "$out/vm_status"
  passed=$(grep -L "<failure" "$out"/results/Hil*.xml 2>/dev/null | wc -l)
  listed=$("$bin" --gtest_list_tests --gtest_filter="$filter" | grep -c '^  ')
  echo "first try: $passed of $listed (the VM did not finish)" | tee "$out/figures.txt"
  [ "$fixture" = "--fixture" ] && [ -d "$out/results" ] && exit 0
  exit 1
fi
echo "finished" > "$out/vm_status"
stall_limit_us=1000
scenarios=$("$bin" --gtest_list_tests --gtest_filter="$filter" | awk '/^[^ ]/ { suite = $1 } /^  / { print suite $1 }')
total=0
first_ok=0
retry=""
unexplained=0
for name in $scenarios; do
  total=$((total + 1))
  xml="$out/results/$name.xml"
  if [ -f "$xml" ] && ! grep -q "<failure" "$xml"; then
    first_ok=$((first_ok + 1))
    continue
  fi
  stall=$(cat "$out/results/$name.stall_us" 2>/dev/null)
  if [ -n "$stall" ] && [ "$stall" -ge "$stall_limit_us" ]; then
    echo "run_hil: $name failed its first try during a VM stall of $(awk -v u="$stall" 'BEGIN { printf "%.1f", u / 1000 }') ms: one more try in a fresh VM"
    retry="$retry${retry:+:}$name"
  else
    echo "run_hil: $name failed its first try without a measured VM stall (longest ${stall:-unmeasured} us, below $stall_limit_us): no retry, the run fails"
    unexplained=$((unexplained + 1))
  fi
done
retry_failed=0
if [ -n "$retry" ]; then
  run_vm "$out/retry" "$retry"
  [ -f "$out/retry/tests.log" ] && sed 's/^/[retry] /' "$out/retry/tests.log"
  for name in ${retry//:/ }; do
    if [ -f "$out/retry/results/$name.xml" ]; then
      cp "$out/retry/results/$name.xml" "$out/results/$name.retry.xml"
      cp "$out/retry/results/$name.stall_us" "$out/results/$name.retry.stall_us" 2>/dev/null
    fi
    if [ -f "$out/results/$name.retry.xml" ] && ! grep -q "<failure" "$out/results/$name.retry.xml"; then
      echo "run_hil: $name passed its second try"
    else
      echo "run_hil: $name failed its second try too"
      retry_failed=$((retry_failed + 1))
    fi
  done
fi
first_try="first try: $first_ok of $total"
# SYNC period jitter from the CSP scenario's candump, beside cyclictest in the same VM.
dump=$(ls "$out"/Hil.CspTrackingAt1kHz/candump-*.log 2>/dev/null | head -n 1)
{
  if [ -n "$dump" ]; then
    awk '$3 ~ /^080#/ { t = substr($1, 2, length($1) - 2) + 0; if (n++ > 0) { d = (t - p) * 1e6 - 1000; s += d; ss += d * d; if (d > mx) mx = d; if (d < mn) mn = d; } p = t }
         END { if (n > 1) printf "SYNC period jitter (candump, %d periods): mean %+.1f us, std %.1f us, min %+.1f us, max %+.1f us\n", n - 1, s / (n - 1), sqrt(ss / (n - 1) - (s / (n - 1)) ^ 2), mn, mx }' \
      mn=1e9 mx=-1e9 "$dump"
  fi
  grep -h "Max:" "$out/cyclictest.txt" | sed 's/^/cyclictest (same VM): /'
  grep -h "\[ figure \]" "$out/tests.log"
  [ -f "$out/retry/tests.log" ] && grep -h "\[ figure \]" "$out/retry/tests.log" | sed 's/^/(second try) /'
  for name in ${retry//:/ }; do
    echo "retried after a VM stall of $(awk -v u="$(cat "$out/results/$name.stall_us")" 'BEGIN { printf "%.1f", u / 1000 }') ms: $name"
  done
  echo "$first_try"
} > "$out/figures.txt"
cat "$out/figures.txt"
# Every first-try failure was either retried after a measured stall or fails the run.
rc=0
[ "$total" -gt 0 ] && [ "$unexplained" = 0 ] && [ "$retry_failed" = 0 ] || rc=1
if [ "$rc" != "0" ]; then
  echo "run_hil: HIL tests failed" >&2
  [ "$fixture" = "--fixture" ] && exit 0
  exit 1
fi
exit 0

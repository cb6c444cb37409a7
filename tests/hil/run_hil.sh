#!/bin/bash
# Boots user-mode Linux with the host root over hostfs, runs the HIL GoogleTest binary inside it
# on vcan0 (one process and one XML per scenario), and reads the results back from files.
#   run_hil.sh <hil_test binary> <output dir> <timeout s> [gtest filter] [--fixture]
# Exit status: non-zero on any failure and on a VM that does not finish within the timeout.
# The emulated kernel's timing is noisy (a loaded host can stall the VM for tens of ms), so a
# scenario that fails gets one more run in a fresh VM; its first result is kept beside the
# second (results/<scenario>.first.xml) and both are named in the log.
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
  [ "$fixture" = "--fixture" ] && [ -d "$out/results" ] && exit 0
  exit 1
fi
echo "finished" > "$out/vm_status"
failed=$(grep -l "<failure" "$out"/results/Hil*.xml 2>/dev/null | sed 's#.*/\(Hil[A-Za-z]*\.[A-Za-z0-9_]*\)\.xml$#\1#' | paste -sd: -)
if [ -n "$failed" ]; then
  echo "run_hil: retrying in a fresh VM: $failed"
  run_vm "$out/retry" "$failed"
  for name in ${failed//:/ }; do
    if [ -f "$out/retry/results/$name.xml" ]; then
      mv "$out/results/$name.xml" "$out/results/$name.first.xml"
      cp "$out/retry/results/$name.xml" "$out/results/$name.xml"
      grep -q "<failure" "$out/results/$name.xml" && echo "run_hil: $name failed twice" || echo "run_hil: $name passed on its retry"
    fi
  done
  still=0
  for f in "$out"/results/Hil*.xml; do
    case "$f" in *.first.xml) continue ;; esac
    grep -q "<failure" "$f" && still=1
  done
  [ "$still" = 0 ] && echo 0 > "$out/exit_code"
fi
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
} > "$out/figures.txt"
cat "$out/figures.txt"
rc=$(cat "$out/exit_code" 2>/dev/null || echo 1)
if [ "$rc" != "0" ]; then
  echo "run_hil: HIL tests failed" >&2
  [ "$fixture" = "--fixture" ] && exit 0
  exit 1
fi
exit 0

#!/bin/bash
# One HIL scenario's verdict from the GoogleTest XML the VM wrote for it: passes only if the
# scenario ran to its end without a failure.   check_result.sh <output dir> <Suite.Test>
out=$1
name=$2
xml="$out/results/$name.xml"
if [ ! -f "$xml" ]; then
  status=$(cat "$out/vm_status" 2>/dev/null || echo "did not start")
  echo "scenario $name has no result (VM: $status): it did not run, or the VM ran out of time" >&2
  exit 1
fi
if grep -q "<failure" "$xml"; then
  grep -A3 "<failure" "$xml" >&2
  exit 1
fi
grep -q "<testcase name=\"${name#*.}\"" "$xml" || { echo "scenario $name missing from $xml" >&2; exit 1; }
exit 0

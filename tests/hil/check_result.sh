#!/bin/bash
# One HIL scenario's verdict from the GoogleTest XMLs the VMs wrote for it: it passes if its
# first try ran to its end without a failure, or if that try failed during a measured VM stall
# and its second try (which run_hil.sh gives only then) passed. A first-try failure is always
# shown.   check_result.sh <output dir> <Suite.Test>
out=$1
name=$2
xml="$out/results/$name.xml"
retry="$out/results/$name.retry.xml"
passed() {  # passed <xml>
  [ -f "$1" ] && ! grep -q "<failure" "$1" && grep -q "<testcase name=\"${name#*.}\"" "$1"
}
if passed "$xml"; then
  exit 0
fi
if [ ! -f "$xml" ]; then
  status=$(cat "$out/vm_status" 2>/dev/null || echo "did not start")
  echo "scenario $name has no first-try result (VM: $status): it did not run, or the VM ran out of time" >&2
else
  echo "scenario $name failed its first try:" >&2
  grep -A3 "<failure" "$xml" >&2
fi
if [ -f "$retry" ]; then
  stall=$(cat "$out/results/$name.stall_us" 2>/dev/null)
  if passed "$retry"; then
    echo "... during a VM stall of ${stall} us; its second try passed" >&2
    exit 0
  fi
  echo "... during a VM stall of ${stall} us; its second try failed too:" >&2
  grep -A3 "<failure" "$retry" >&2
fi
exit 1

#!/bin/bash
# One HIL scenario's verdict from the GoogleTest XML the VM wrote: passes only if the test ran
# and has no failure.   check_result.sh <results.xml> <test name>
xml=$1
name=$2
if [ ! -f "$xml" ]; then
  echo "no HIL results ($xml): the VM run failed or did not finish" >&2
  exit 1
fi
awk -v name="$name" '
  index($0, "<testcase name=\"" name "\"") { inside = 1; found = 1; if ($0 ~ /\/>[[:space:]]*$/) inside = 0; next }
  inside && /<failure/ { failed = 1; print }
  inside && /<\/testcase>/ { inside = 0 }
  END { if (!found) { print "scenario " name " did not run"; exit 1 } exit failed }
' "$xml"

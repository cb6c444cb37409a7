#!/usr/bin/env bash
# systemd-analyze verify on systemd/motiond.service and on it with the CPU-pinning drop-in
# example. ExecStart names /usr/bin/motiond, which verify insists exists; the copy under test
# points at the motiond just built instead, and nothing else changes. Any warning fails too.
# Usage: verify_unit.sh <source dir> <motiond binary>. Exit 77 (skip) without systemd-analyze.
set -euo pipefail
src=$1
motiond=$2
command -v systemd-analyze >/dev/null || { echo "systemd-analyze not installed (Debian: systemd)"; exit 77; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed "s#^ExecStart=/usr/bin/motiond #ExecStart=${motiond} #" "$src/systemd/motiond.service" >"$work/motiond.service"
grep -q "^ExecStart=${motiond} " "$work/motiond.service" || { echo "ExecStart=/usr/bin/motiond not found in the unit"; exit 1; }

check() {
  local out
  if ! out=$(SYSTEMD_UNIT_PATH="$work:" systemd-analyze verify "$work/motiond.service" 2>&1); then
    echo "$1: systemd-analyze verify failed:"; echo "$out"; exit 1
  fi
  if [ -n "$out" ]; then
    echo "$1: systemd-analyze verify warned:"; echo "$out"; exit 1
  fi
  echo "$1: verified"
}

check "unit"
mkdir "$work/motiond.service.d"
cp "$src/systemd/motiond.service.d/cpu-affinity.conf.example" "$work/motiond.service.d/cpu-affinity.conf"
check "unit + cpu-affinity drop-in"

# What the service must and must never say (issue: RestrictRealtime forbids SCHED_FIFO,
# PrivateNetwork hides can0).
unit="$src/systemd/motiond.service"
for required in "Type=notify" "NotifyAccess=main" "Restart=on-failure" "User=motiond" \
    "ConfigurationDirectory=motiond" "StateDirectory=motiond" "LimitMEMLOCK=infinity"; do
  grep -qx "$required" "$unit" || { echo "missing: $required"; exit 1; }
done
grep -q "^WatchdogSec=" "$unit" || { echo "missing: WatchdogSec="; exit 1; }
grep -qx "RestrictAddressFamilies=AF_UNIX AF_NETLINK AF_CAN AF_INET" "$unit" || { echo "RestrictAddressFamilies"; exit 1; }
if grep -Eq "^(RestrictRealtime=yes|PrivateNetwork=yes)" "$unit"; then echo "forbidden setting present"; exit 1; fi
grep -q "^CPUAffinity=" "$src/systemd/motiond.service.d/cpu-affinity.conf.example" || { echo "drop-in pins no CPU"; exit 1; }
echo "ok"

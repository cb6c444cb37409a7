#!/bin/sh
# init (PID 1) of the user-mode Linux VM: CAN modules, vcan0, the HIL test binary, figures, halt.
# The kernel passes hil_bin, hil_out and hil_filter from its command line as environment.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mkdir -p /dev/shm && mount -t tmpfs tmpfs /dev/shm
ip link set lo up
log="$hil_out/vm.log"
{
  echo "kernel $(uname -r), $(nproc) CPU"
  mods=/usr/lib/uml/modules/$(uname -r)/kernel
  for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
    insmod "$mods/$m" || echo "insmod $m failed"
  done
  ip link add dev vcan0 type vcan && ip link set vcan0 up && ip -details link show vcan0
  # One process per scenario, each with its own XML: a VM that runs out of time loses only the
  # scenarios it did not reach, and one that crashes takes no other scenario with it.
  # Beside each one, cyclictest at priority 99 (above everything the scenarios run) every 5 ms
  # measures how long the VM itself stood still: its worst latency goes to <scenario>.stall_us,
  # the evidence run_hil.sh needs before it may give a failed scenario a second try.
  mkdir -p "$hil_out/results"
  rc=0
  for t in $("$hil_bin" --gtest_list_tests --gtest_filter="${hil_filter:-*}" |
             awk '/^[^ ]/ { suite = $1 } /^  / { print suite $1 }'); do
    cyclictest -q -m -p 99 -i 5000 > "$hil_out/results/$t.probe" 2>&1 &
    probe=$!
    HIL_OUT="$hil_out" "$hil_bin" --gtest_filter="$t" --gtest_output="xml:$hil_out/results/$t.xml" \
      >> "$hil_out/tests.log" 2>&1 || rc=1
    kill -INT "$probe"
    wait "$probe"
    sed -n 's/.*Max: *\([0-9][0-9]*\).*/\1/p' "$hil_out/results/$t.probe" > "$hil_out/results/$t.stall_us"
  done
  echo $rc > "$hil_out/exit_code"
  # Scheduling latency of this VM, the yardstick for the SYNC jitter measured above.
  cyclictest -q -m -p 80 -i 1000 -l 5000 > "$hil_out/cyclictest.txt" 2>&1
  echo finished > "$hil_out/done"
} > "$log" 2>&1
sync
halt -f

# Sourced by the EtherCAT bench scripts: two network namespaces joined by a veth pair, removed
# again (with the simulator, if $sim_pid names one, and the scratch folder $work) when the
# script exits. No frame leaves the pair.
#   ecat_veth_pair TAG LETTER  →  $ns_m, $ns_s (namespaces), $if_m, $if_s (the pair's ends), $work
ecat_veth_pair() {
  ns_m="mecat-$$-$1-m" ns_s="mecat-$$-$1-s" if_m="ec${2}m$(($$ % 10000))" if_s="ec${2}s$(($$ % 10000))"
  work=$(mktemp -d)
  sim_pid=""
  trap ecat_veth_pair_cleanup EXIT
  ip netns add "$ns_m"
  ip netns add "$ns_s"
  ip link add "$if_m" netns "$ns_m" type veth peer name "$if_s" netns "$ns_s"
  local pair
  for pair in "$ns_m $if_m" "$ns_s $if_s"; do
    set -- $pair
    ip netns exec "$1" sysctl -q -w "net.ipv6.conf.$2.disable_ipv6=1"
    ip -n "$1" link set "$2" up
  done
}

ecat_veth_pair_cleanup() {
  [ -n "$sim_pid" ] && kill "$sim_pid" 2>/dev/null && wait "$sim_pid" 2>/dev/null || true
  ip netns del "$ns_m" 2>/dev/null || true
  ip netns del "$ns_s" 2>/dev/null || true
  rm -rf "$work"
}

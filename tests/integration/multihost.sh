#!/usr/bin/env bash
# Two "hosts" (network namespaces joined by a veth pair, addresses private to this test):
# a service on each finds the other only when the config names peers and interfaces, the
# way the planner and the controller find each other across machines.
# usage: multihost.sh MONITOR_BINARY   (exit 77 = skipped: needs root and ip netns)
set -u
monitor="$1"
tag="hm$$"
a="${tag}a" b="${tag}b"
work=$(mktemp -d)

skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root for ip netns"
command -v ip >/dev/null || skip "no iproute2"

cleanup() {
  ip netns pids "$a" 2>/dev/null | xargs -r kill 2>/dev/null
  ip netns pids "$b" 2>/dev/null | xargs -r kill 2>/dev/null
  ip netns del "$a" 2>/dev/null
  ip netns del "$b" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

ip netns add "$a" && ip netns add "$b" || skip "cannot create network namespaces"
ip link add "${tag}va" type veth peer name "${tag}vb" || skip "cannot create veth"
ip link set "${tag}va" netns "$a"
ip link set "${tag}vb" netns "$b"
ip -n "$a" addr add 10.201.0.1/24 dev "${tag}va"
ip -n "$b" addr add 10.201.0.2/24 dev "${tag}vb"
for ns in "$a" "$b"; do
  ip -n "$ns" link set lo up
done
ip -n "$a" link set "${tag}va" up
ip -n "$b" link set "${tag}vb" up

host_config() {  # own address, peer address
  cat <<CFG
dds:
  domain: 5
  peers: [$2]
  interfaces: [$1]
  shared_memory: false   # force the network path, as between two machines
report_period_s: 1
CFG
}
host_config 10.201.0.1 10.201.0.2 > "$work/a.yaml"
host_config 10.201.0.2 10.201.0.1 > "$work/b.yaml"

# Does the monitor on host A hear the heartbeat of the one on host B (by its pid)?
hears_other() {  # config_a config_b
  ip netns exec "$a" "$monitor" --config "$1" --run-for 6 2> "$work/a.log" &
  local pa=$!
  ip netns exec "$b" "$monitor" --config "$2" --run-for 6 2> "$work/b.log" &
  local pb=$!
  wait "$pa" "$pb"
  grep -q "(pid $pb)" "$work/a.log"
}

if ! hears_other "$work/a.yaml" "$work/b.yaml"; then
  echo "FAIL: host A did not discover host B with peers configured"
  cat "$work/a.log"
  exit 1
fi
echo "ok: discovered across namespaces with dds.peers + dds.interfaces"

# Control: with the defaults (loopback only) the two hosts must not find each other.
printf 'dds: {domain: 5, shared_memory: false}\n' > "$work/default.yaml"
if hears_other "$work/default.yaml" "$work/default.yaml"; then
  echo "FAIL: discovery across namespaces without configuration (test is not isolating)"
  exit 1
fi
echo "ok: no discovery across namespaces with the loopback defaults"
exit 0

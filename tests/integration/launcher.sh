#!/usr/bin/env bash
# ./helmsman up / down on the built services: all become active, a killed service listed
# in --restart comes back with a new pid, down stops every process.
# usage: launcher.sh REPO_ROOT BUILD_DIR
set -u
root="$1" build="$2"
runs=$(mktemp -d)
domain=$((216 + $$ % 14))  # above the C++ tests' 20-199 and the config tests' 200-215
export HELMSMAN_BUILD_DIR="$build" HELMSMAN_RUNS="$runs"
status="$build/tools/status/helmsman-status"
fail() { echo "FAIL: $*"; "$root/helmsman" down; cat "$runs"/current/*.log | tail -30; exit 1; }

"$root/helmsman" up --domain "$domain" --restart guidance --wait 40 || fail "up did not bring the stack up"
for svc in simulator guidance monitor; do
  [ -f "$runs/current/$svc.pid" ] || fail "$svc not started"
done
old=$(cat "$runs/current/guidance.pid")
kill -9 "$old"
for _ in $(seq 100); do
  new=$(cat "$runs/current/guidance.pid")
  [ "$new" != "$old" ] && break
  sleep 0.1
done
[ "$new" != "$old" ] || fail "guidance was not restarted"
"$status" wait --services guidance --domain "$domain" --timeout 20 || fail "restarted guidance not active"
grep -q "guidance exited" "$runs/current/events.log" || fail "the crash was not recorded"
pids=$(cat "$runs"/current/*.pid | grep -v "^$$\$")
"$root/helmsman" down || fail "down failed"
for p in $pids; do
  if kill -0 "$p" 2>/dev/null && ! grep -q helmsman-status "/proc/$p/cmdline" 2>/dev/null; then
    ps -o pid,cmd -p "$p"
    fail "process $p still running after down"
  fi
done
rm -rf "$runs"
echo "ok: up, restart after a crash, down"

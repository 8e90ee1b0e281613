#!/usr/bin/env bash
# One scenario over the real DDS services at real time (./helmsman scenario run FILE without
# --fast: up, the evaluation's verdict, down) on a private domain and a temporary run
# folder; passes when the mission succeeded (exit 0 and kpis.json success, complete).
# usage: dds_scenario.sh REPO_ROOT BUILD_DIR SCENARIO_FILE [TIMEOUT_S [RUN OPTIONS...]]
set -u
root="$1" build="$2" scenario="$3" timeout_s="${4:-230}"
shift $(($# < 4 ? $# : 4))
runs=$(mktemp -d)
domain=$((100 + $$ % 40))
export HELMSMAN_BUILD_DIR="$build" HELMSMAN_RUNS="$runs"
out="$runs/kpis.out"
fail() {
  echo "FAIL: $*"
  for f in "$runs"/current/*.log; do echo "== $f"; tail -15 "$f"; done
  exit 1
}
start=$SECONDS
"$root/helmsman" scenario run "$scenario" --domain "$domain" --timeout "$timeout_s" "$@" --json >"$out"
rc=$?
echo "scenario run exited $rc after $((SECONDS - start)) s; run folder $(readlink -f "$runs/current")"
cat "$out"
grep -q '"source":"dds"' "$out" || fail "no kpis.json from the evaluation service"
grep -q '"complete":true' "$out" || fail "the mission did not end within $timeout_s s"
grep -q '"success":true' "$out" || fail "the mission failed"
[ "$rc" -eq 0 ] || fail "exit code $rc (a service crashed?)"
for f in run.json trace.csv actuators.csv plans.csv obstacles_truth.csv tracks.csv kpis.json; do
  [ -s "$runs/current/$f" ] || fail "run folder without $f"
done
rm -rf "$runs"
echo "ok: $(basename "$scenario") over DDS succeeded"

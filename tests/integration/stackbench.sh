#!/usr/bin/env bash
# The whole-stack benches' own logic without a stack: the spread (median of odd and even
# counts, nulls skipped, none -> null), a skipped fault failing all_succeeded, and bad
# usage exiting 2 before anything starts.
# usage: stackbench.sh REPO_ROOT
set -u
root="$1"
fail() { echo "FAIL: $*"; exit 1; }
ROOT="$root"
# shellcheck source=../../tools/stackbench/stackbench.sh
source "$root/tools/stackbench/stackbench.sh"

spread() { jq -c -n "$JQ_SPREAD $1 | spread"; }
[ "$(spread '[3, null, 1, 2]')" = '{"median":2,"min":1,"max":3}' ] || fail "odd spread: $(spread '[3, null, 1, 2]')"
[ "$(spread '[4, 1, 3, 2]')" = '{"median":2.5,"min":1,"max":4}' ] || fail "even spread: $(spread '[4, 1, 3, 2]')"
[ "$(spread '[null]')" = null ] || fail "empty spread: $(spread '[null]')"

fault_skipped clock_step "no clock here"
skipped="$FAULT_JSON"
[ "$(jq .succeeded <<<"$skipped")" = false ] || fail "a skipped fault counted as succeeded"
ok='{"fault": "kill_control", "succeeded": true}'
[ "$(printf '%s\n' "$ok" | faults_summary mpc | jq .all_succeeded)" = true ] || fail "one success"
[ "$(printf '%s\n%s\n' "$ok" "$skipped" | faults_summary mpc | jq .all_succeeded)" = false ] ||
  fail "a skipped fault left all_succeeded true"

expect_usage_error() {  # args...
  local rc=0
  "$root/helmsman" bench "$@" >/dev/null 2>&1 || rc=$?
  [ "$rc" -eq 2 ] || fail "bench $* exited $rc, not 2"
}
expect_usage_error mission --runs 0 --controller pid
expect_usage_error mission --runs 3
expect_usage_error mission --runs 3 --controller lqr
expect_usage_error faults --only no_such_fault
expect_usage_error faults --controller lqr
echo "ok: stackbench spread, summary and usage"

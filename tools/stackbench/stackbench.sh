# Whole-stack benches over DDS, sourced by ./helmsman (uses its run_mission, cmd_up,
# cmd_down, wait_mission_end, show_kpis):
#   bench mission: N paper missions, outcome and the spread of arrival and clearance;
#   bench faults: the paper mission with one fault injected per run (docs/benchmarks.md).
# Progress on stderr (one line per run; every service's log stays in its run folder).

PAPER_SCENARIO="$ROOT/config/scenarios/paper.yaml"

# jq: the median, min and max of the non-null numbers of an array (null when none).
JQ_SPREAD='def spread: map(select(. != null)) | sort
  | if length == 0 then null
    else {median: (if length % 2 == 1 then .[(length - 1) / 2]
                   else (.[length / 2 - 1] + .[length / 2]) / 2 end),
          min: .[0], max: .[-1]} end;'

# jq: one run entry as a progress line.
JQ_RUN_LINE='(if .succeeded then "succeeded" else "FAILED (\(.failure // "a service crashed"))" end)
  + ", arrival \(.arrival_time_s) s, clearance \(.min_clearance_m) m, load \(.load_avg), \(.run_dir)"'

load_avg() { cut -d' ' -f1-3 /proc/loadavg; }

# One run entry from MISSION_KPIS: outcome, figures, run folder, load average.
mission_entry() {  # index ok(true|false) load
  jq -c --argjson run "$1" --argjson ok "$2" --arg load "$3" --arg dir "$MISSION_RUN_DIR" \
    '{run: $run, succeeded: $ok, failure: .failure, arrival_time_s: .arrival_time_s,
      min_clearance_m: .min_clearance_m, collisions: .collisions, load_avg: $load,
      run_dir: $dir}' <<<"$MISSION_KPIS"
}

# bench mission --runs N --controller pid|mpc [--planner receding|global] [--scenario FILE]
#   [--domain N] [--timeout S] [--json]
cmd_bench_mission() {
  local runs=5 controller="" planner="" scenario="$PAPER_SCENARIO" domain=0 timeout_s=300
  while [ $# -gt 0 ]; do
    case "$1" in
      --runs) [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "bench mission: --runs needs N >= 1" 2
        runs="$2"; shift ;;
      --controller) [ $# -ge 2 ] && [[ "$2" =~ ^(pid|mpc)$ ]] || die "bench mission: --controller pid|mpc" 2
        controller="$2"; shift ;;
      --planner) [ $# -ge 2 ] && [[ "$2" =~ ^(receding|global)$ ]] || die "bench mission: --planner receding|global" 2
        planner="$2"; shift ;;
      --scenario) [ $# -ge 2 ] && [ -f "$2" ] || die "bench mission: --scenario needs an existing file" 2
        scenario="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift ;;
      --domain) [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || die "bench mission: --domain needs a number" 2
        domain="$2"; shift ;;
      --timeout) [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || die "bench mission: --timeout needs seconds" 2
        timeout_s="$2"; shift ;;
      --json) JSON=1 ;;
      *) die "bench mission: unknown option '$1'" 2 ;;
    esac
    shift
  done
  [ -n "$controller" ] || die "bench mission: --controller pid|mpc is required" 2
  local entries="" entry i ok load log
  log=$(mktemp)
  for ((i = 1; i <= runs; i++)); do
    load=$(load_avg)
    ok=true
    run_mission "$scenario" "$controller" "$domain" "$timeout_s" "$planner" 2>"$log" || ok=false
    cp "$log" "$MISSION_RUN_DIR/bench.log" 2>/dev/null || true
    entry=$(mission_entry "$i" "$ok" "$load")
    entries+="$entry"$'\n'
    log "bench mission: run $i/$runs $controller: $(jq -r "$JQ_RUN_LINE" <<<"$entry")"
  done
  rm -f "$log"
  local summary
  summary=$(jq -s -c --arg c "$controller" --arg p "${planner:-default}" --arg s "$scenario" \
    "$JQ_SPREAD"'{bench: "mission", scenario: ($s | split("/") | last), controller: $c,
      planner: $p, runs: length, succeeded: map(select(.succeeded)) | length,
      arrival_time_s: (map(.arrival_time_s) | spread),
      min_clearance_m: (map(.min_clearance_m) | spread), run_list: .}' <<<"$entries")
  log "bench mission: $(jq -r '"\(.succeeded)/\(.runs) succeeded; arrival \(.arrival_time_s),
    clearance \(.min_clearance_m)"' <<<"$summary")"
  emit_json "$summary"
  [ "$(jq .succeeded <<<"$summary")" = "$runs" ]
}

# ---- bench faults -------------------------------------------------------------------------

FAULTS=(kill_control kill_guidance kill_perception stop_control perception_lost loss_10 loss_30
  loss_10_under_8192 loss_30_under_8192 clock_step)
FAULT_DOMAIN=0
FAULT_CONTROLLER=mpc
FAULT_TIMEOUT_S=300
FAULT_TRIGGER_Y_M=6.0  # mid-mission: the vessel east of the first obstacle (paper route)

# The vessel's last traced state in the running stack's run folder: "t x y u v" (empty before
# the evaluation's first trace row).
last_trace() {
  [ -s "$UP_RUN_DIR/trace.csv" ] || return 0
  tail -1 "$UP_RUN_DIR/trace.csv" | awk -F, '$1 != "t_s" { print $1, $2, $3, $5, $6 }'
}

# Waits until the vessel has come east of Y (the fault's trigger); 1 on timeout.
wait_east_of() {  # y_m timeout_s
  local end=$((SECONDS + $2)) s
  while [ "$SECONDS" -lt "$end" ]; do
    s=$(last_trace)
    [ -n "$s" ] && awk -v y="$1" '{ exit !($3 >= y) }' <<<"$s" && return 0
    sleep 0.2
  done
  return 1
}

# Waits until the vessel's speed is below V m/s; 1 on timeout.
wait_stopped() {  # v_mps timeout_s
  local end=$((SECONDS + $2)) s
  while [ "$SECONDS" -lt "$end" ]; do
    s=$(last_trace)
    [ -n "$s" ] && awk -v v="$1" '{ exit !(sqrt($4 * $4 + $5 * $5) < v) }' <<<"$s" && return 0
    sleep 0.2
  done
  return 1
}

# Waits until FILE has more than N lines matching PATTERN; 1 on timeout.
wait_log_count() {  # file pattern n timeout_s
  local end=$((SECONDS + $4))
  while [ "$SECONDS" -lt "$end" ]; do
    [ "$(grep -c -- "$2" "$1" 2>/dev/null)" -gt "$3" ] && return 0
    sleep 0.1
  done
  return 1
}

# Waits until SERVICE runs under another pid than OLD (the supervisor restarted it).
wait_restarted() {  # service old_pid timeout_s
  local end=$((SECONDS + $3)) pid
  while [ "$SECONDS" -lt "$end" ]; do
    pid=$(cat "$UP_RUN_DIR/$1.pid" 2>/dev/null || true)
    [ -n "$pid" ] && [ "$pid" != "$2" ] && kill -0 "$pid" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

# The stack on the paper scenario, the listed services supervised with restarts; waits for
# the trigger. 1 when it did not come up or never got there.
fault_up() {  # restart_list
  cmd_down
  cmd_up --scenario "$PAPER_SCENARIO" --controller "$FAULT_CONTROLLER" --domain "$FAULT_DOMAIN" \
    --restart "$1" || return 1
  wait_east_of "$FAULT_TRIGGER_Y_M" 120
}

# The stack down after it did not come up or never reached the trigger: FAULT_JSON failed.
fault_abort() {  # name
  cmd_down
  MISSION_RUN_DIR=$(readlink -f "$UP_RUN_DIR")
  fault_entry "$1" false '{"error": "the stack did not come up or the vessel never reached the trigger"}'
}

# The verdict of the faulted run, the stack down; FAULT_MISSION_OK true when the mission
# succeeded; MISSION_KPIS as for run_mission.
fault_finish() {
  wait_mission_end "$FAULT_DOMAIN" "$FAULT_TIMEOUT_S"
  fault_down
}

# The stack down; MISSION_KPIS and FAULT_MISSION_OK as for fault_finish.
fault_down() {
  cmd_down
  MISSION_RUN_DIR=$(readlink -f "$UP_RUN_DIR")
  FAULT_MISSION_OK=false
  if show_kpis "$MISSION_RUN_DIR"; then FAULT_MISSION_OK=true; fi
}

# FAULT_JSON: one bench entry; details is a JSON object.
fault_entry() {  # name succeeded(true|false) details_json
  FAULT_JSON=$(jq -c -n --arg f "$1" --argjson ok "$2" --argjson d "$3" --arg dir "${MISSION_RUN_DIR:-}" \
    --argjson k "${MISSION_KPIS:-null}" --arg load "$FAULT_LOAD" \
    '{fault: $f, succeeded: $ok, load_avg: $load, run_dir: $dir} + $d
     + {mission: ($k | if . == null then null else {success, failure, arrival_time_s,
        min_clearance_m, collisions} end)}')
}

fault_skipped() {  # name reason
  FAULT_JSON=$(jq -c -n --arg f "$1" --arg r "$2" '{fault: $f, succeeded: false, skipped: $r}')
}

# Services other than SERVICE that exited during the run (events.log).
other_exits() {  # service
  { grep "exited with" "$MISSION_RUN_DIR/events.log" 2>/dev/null || true; } |
    { grep -vc " $1 exited" || true; }
}

# (b) kill -9 of SERVICE mid-mission; the supervisor restarts it; the mission completes.
fault_kill() {  # service
  local target="$1" pid restarted=false t0 dt=null
  MISSION_KPIS=null MISSION_RUN_DIR=""
  fault_up "control,guidance,perception" || { fault_abort "kill_$target"; return; }
  pid=$(cat "$UP_RUN_DIR/$target.pid")
  t0=$(date +%s.%N)
  kill -KILL "$pid"
  log "faults: kill -9 $target (pid $pid)"
  if wait_restarted "$target" "$pid" 30; then
    restarted=true
    dt=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  fi
  fault_finish
  local others ok=false
  others=$(other_exits "$target")
  [ "$restarted" = true ] && [ "$FAULT_MISSION_OK" = true ] && [ "$others" -eq 0 ] && ok=true
  fault_entry "kill_$target" "$ok" "{\"restarted\": $restarted, \"restart_s\": $dt,
    \"other_services_exited\": $others}"
}

# (c) control SIGSTOPped for 2 s: the simulator's watchdog zeroes thrust; resumed, the
# mission completes.
fault_stop_control() {
  MISSION_KPIS=null MISSION_RUN_DIR=""
  fault_up "control,guidance,perception" || { fault_abort stop_control; return; }
  local pid sim_log="$UP_RUN_DIR/simulator.log" stopped resumed zeroed=false back=false
  stopped=$(grep -c "propellers stopped" "$sim_log" || true)
  resumed=$(grep -c "thruster commands resumed" "$sim_log" || true)
  pid=$(cat "$UP_RUN_DIR/control.pid")
  kill -STOP "$pid"
  log "faults: SIGSTOP control (pid $pid) for 2 s"
  wait_log_count "$sim_log" "propellers stopped" "$stopped" 2 && zeroed=true
  sleep 2  # the fault itself: control stays stopped this long
  kill -CONT "$pid"
  wait_log_count "$sim_log" "thruster commands resumed" "$resumed" 10 && back=true
  fault_finish
  local ok=false others
  others=$(other_exits none)
  [ "$zeroed" = true ] && [ "$back" = true ] && [ "$FAULT_MISSION_OK" = true ] &&
    [ "$others" -eq 0 ] && ok=true
  fault_entry stop_control "$ok" "{\"watchdog_zeroed_thrust\": $zeroed,
    \"commands_resumed\": $back, \"services_exited\": $others}"
}

# (d) perception killed for good: guidance holds after obstacle_timeout_s (hold plans), the
# vessel stops and stays put, no collision. The mission cannot complete: the run is ended
# after the hold has been watched for FAULT_HOLD_WATCH_S.
FAULT_HOLD_WATCH_S=10
fault_perception_lost() {
  MISSION_KPIS=null MISSION_RUN_DIR=""
  fault_up "control,guidance" || { fault_abort perception_lost; return; }
  local pid t0 stopped=false stop_s=null at="" later="" drift=null holds=0
  pid=$(cat "$UP_RUN_DIR/perception.pid")
  kill -KILL "$pid"
  t0=$SECONDS
  log "faults: kill -9 perception (pid $pid), not restarted"
  if wait_stopped 0.03 60; then
    stopped=true
    stop_s=$((SECONDS - t0))
    at=$(last_trace)
    sleep "$FAULT_HOLD_WATCH_S"  # the observation window of the hold
    later=$(last_trace)
    drift=$(awk -v a="$at" -v b="$later" 'BEGIN { split(a, p, " "); split(b, q, " ");
      printf "%.3f", sqrt((q[2] - p[2]) ^ 2 + (q[3] - p[3]) ^ 2) }')
  fi
  holds=$(grep -c ',invalid_input,' "$UP_RUN_DIR/plans.csv" 2>/dev/null || true)
  cmd_down
  MISSION_RUN_DIR=$(readlink -f "$UP_RUN_DIR")
  show_kpis "$MISSION_RUN_DIR" || true
  local ok=false collisions
  collisions=$(jq '.collisions // 1' <<<"$MISSION_KPIS")
  [ "$stopped" = true ] && [ "$holds" -gt 0 ] && [ "$collisions" -eq 0 ] &&
    awk -v d="$drift" 'BEGIN { exit !(d < 0.5) }' && ok=true
  fault_entry perception_lost "$ok" "{\"stopped\": $stopped, \"stopped_after_s\": $stop_s,
    \"hold_plan_rows\": $holds, \"drift_in_hold_m\": $drift, \"hold_watched_s\": $FAULT_HOLD_WATCH_S}"
}

# (a) P % of the UDP packets dropped on every topic: the whole mission in its own network
# namespace (unshare -n) whose loopback drops them at random (nftables numgen; the kernel
# here has no netem qdisc), shared memory off so every sample crosses UDP.
# With a size S (loss_P_under_S): only datagrams shorter than S bytes, so the camera frames
# (2 MB, best effort, sent as ~64 kB datagrams of which all must arrive) are spared and the
# loss hits every other topic.
fault_loss() {  # percent [max_datagram_bytes]
  local name="loss_$1${2:+_under_$2}" match="meta l4proto udp"
  [ -z "${2:-}" ] || match="$match udp length lt $2"
  command -v unshare >/dev/null && command -v nft >/dev/null ||
    { fault_skipped "$name" "needs unshare and nft (nftables)"; return; }
  local probe="ip link set lo up && nft add table inet loss"
  if ! unshare -n sh -c "$probe" 2>/dev/null; then
    fault_skipped "$name" "no network namespace with nftables here (unshare -n / nft failed)"
    return
  fi
  local out rc=0 rules
  out=$(mktemp)
  rules="ip link set lo up && nft add table inet loss &&
    nft add chain inet loss input '{ type filter hook input priority 0; }' &&
    nft add rule inet loss input $match numgen random mod 100 lt $1 counter drop"
  MISSION_KPIS=null
  # The namespace goes with its last process: the drop counter is read before it does.
  local counter
  counter=$(mktemp)
  HELMSMAN_RUNS="$RUNS" unshare -n bash -c "$rules && { \"\$0\" \"\$@\"; rc=\$?;
    nft list chain inet loss input > '$counter'; exit \$rc; }" "$ROOT/helmsman" \
    scenario run "$PAPER_SCENARIO" --controller "$FAULT_CONTROLLER" --domain "$FAULT_DOMAIN" \
    --timeout "$FAULT_TIMEOUT_S" --set dds.shared_memory=false --json >"$out" 2>>"$FAULT_LOG" || rc=$?
  MISSION_RUN_DIR=$(jq -r '.run_dir // empty' "$out" 2>/dev/null || true)
  MISSION_KPIS=$(jq -c . "$out" 2>/dev/null || true)
  [ -n "$MISSION_KPIS" ] || MISSION_KPIS=null
  rm -f "$out"
  local ok=false dropped
  dropped=$(sed -n 's/.*counter packets \([0-9]*\).*/\1/p' "$counter" | head -1)
  rm -f "$counter"
  [ "$rc" -eq 0 ] && [ "$(jq '.success' <<<"$MISSION_KPIS")" = true ] && ok=true
  fault_entry "$name" "$ok" "{\"loss_pct\": $1, \"datagrams_under_bytes\": ${2:-null},
    \"dropped_datagrams\": ${dropped:-null},
    \"transport\": \"udp (shared memory off)\"}"
}

# (e) the wall clock stepped by +10 s mid-mission, and back by 10 s further on (east of 10 m): every
# service runs under libfaketime (Debian faketime) with its wall clock offset from the file
# FAKETIME_TIMESTAMP_FILE and its monotonic clock untouched, as a system clock step would
# (the machine's own clock is not stepped: other processes share it). Watchdogs, failsafes
# and timeouts run on the steady clock (support::Clock::steady_ns), so the mission must
# complete with no watchdog firing at the steps.
FAULTTIME_LIB=/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1
fault_clock_step() {
  [ -f "$FAULTTIME_LIB" ] || { fault_skipped clock_step "needs libfaketime (Debian faketime)"; return; }
  MISSION_KPIS=null MISSION_RUN_DIR=""
  local offset_file
  offset_file=$(mktemp)
  echo "+0" >"$offset_file"
  UP_ENV=("LD_PRELOAD=$FAULTTIME_LIB" "FAKETIME_TIMESTAMP_FILE=$offset_file"
    FAKETIME_DONT_FAKE_MONOTONIC=1 FAKETIME_NO_CACHE=1)
  if ! fault_up "control,guidance,perception"; then
    UP_ENV=()
    rm -f "$offset_file"
    fault_abort clock_step
    return
  fi
  UP_ENV=()
  local sim_log="$UP_RUN_DIR/simulator.log" timeouts
  timeouts=$(grep -c "propellers stopped" "$sim_log" || true)
  echo "+10s" >"$offset_file"
  log "faults: wall clock +10 s"
  wait_east_of 10.0 120 || true
  echo "+0" >"$offset_file"
  log "faults: wall clock back by 10 s"
  wait_mission_end "$FAULT_DOMAIN" "$FAULT_TIMEOUT_S"
  local after ok=false others
  after=$(grep -c "propellers stopped" "$sim_log" || true)  # before down stops control
  fault_down
  rm -f "$offset_file"
  others=$(other_exits none)
  [ "$FAULT_MISSION_OK" = true ] && [ "$after" -eq "$timeouts" ] && [ "$others" -eq 0 ] && ok=true
  fault_entry clock_step "$ok" "{\"steps_s\": [10, -10], \"watchdog_timeouts_after_steps\": $((after - timeouts)),
    \"services_exited\": $others}"
}

# The bench's JSON from its entries (one per line on stdin): a skipped fault is not a
# success, so all_succeeded needs every fault made and survived.
faults_summary() {  # controller
  jq -s -c --arg c "$1" '{bench: "faults", scenario: "paper", controller: $c, faults: .,
    all_succeeded: (length > 0 and all(.succeeded))}'
}

# bench faults [--only a,b] [--controller pid|mpc] [--domain N] [--json]
cmd_bench_faults() {
  local only=""
  while [ $# -gt 0 ]; do
    case "$1" in
      --only) [ $# -ge 2 ] || die "bench faults: --only needs a list of $(IFS=,; echo "${FAULTS[*]}")" 2
        only=",$2,"; shift ;;
      --controller) [ $# -ge 2 ] && [[ "$2" =~ ^(pid|mpc)$ ]] || die "bench faults: --controller pid|mpc" 2
        FAULT_CONTROLLER="$2"; shift ;;
      --domain) [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || die "bench faults: --domain needs a number" 2
        FAULT_DOMAIN="$2"; shift ;;
      --json) JSON=1 ;;
      *) die "bench faults: unknown option '$1'" 2 ;;
    esac
    shift
  done
  local f entries=""
  FAULT_LOG=$(mktemp)
  for f in "${FAULTS[@]}"; do
    [ -z "$only" ] || [[ "$only" == *",$f,"* ]] || continue
    FAULT_LOAD=$(load_avg)
    log "bench faults: $f (load $FAULT_LOAD)"
    case "$f" in
      kill_*) fault_kill "${f#kill_}" 2>>"$FAULT_LOG" ;;
      stop_control) fault_stop_control 2>>"$FAULT_LOG" ;;
      perception_lost) fault_perception_lost 2>>"$FAULT_LOG" ;;
      loss_*_under_*) f=${f#loss_}; fault_loss "${f%%_under_*}" "${f#*_under_}"; f="loss_$f" ;;
      loss_*) fault_loss "${f#loss_}" ;;
      clock_step) fault_clock_step ;;
    esac
    entries+="$FAULT_JSON"$'\n'
    log "bench faults: $f: $(jq -r 'if .skipped then "skipped (\(.skipped))" elif .succeeded
      then "succeeded" else "FAILED" end' <<<"$FAULT_JSON") ${MISSION_RUN_DIR:-}"
  done
  [ -n "$entries" ] || die "bench faults: --only matched none of $(IFS=,; echo "${FAULTS[*]}")" 2
  log "bench faults: the runs' stderr is in $FAULT_LOG"
  local summary
  summary=$(faults_summary "$FAULT_CONTROLLER" <<<"$entries")
  emit_json "$summary"
  [ "$(jq .all_succeeded <<<"$summary")" = true ]
}

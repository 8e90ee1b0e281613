#!/usr/bin/env bash
# deploy/smoke.sh: builds the images, brings deploy/compose.yaml up with podman-compose
# (or, with --split, deploy/compose.split.yaml on two emulated machines), lets it run, and
# checks that every service reported active on helmsman/service_status across the
# containers (the monitor's log), that guidance received the simulator's mission and
# control followed guidance's trajectory (data across containers, not only heartbeats),
# and that no container exited. Always takes the stack down again. Progress on stderr; --json one object on stdout.
# Exit 0 ok, 1 a check failed, 2 bad usage or missing tools.
set -euo pipefail

LOG_TAG=deploy/smoke
# shellcheck source-path=SCRIPTDIR source=../docker/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../docker/common.sh"
DURATION=20
BUILD=1
SPLIT=0
JSON=0
PROJECT="helmsman-smoke-$$"

usage() {
  cat <<'USAGE'
usage: deploy/smoke.sh [--build-dir DIR] [--duration S] [--no-build] [--split] [--json]

Builds the images (docker/build.sh), starts deploy/compose.yaml under podman-compose as
project helmsman-smoke-<pid>, waits S seconds (default 20), checks that simulator,
perception, guidance, control and monitor are running, that the monitor heard each of
them report active, that guidance got the mission and control tracked guidance's
trajectory, then takes the stack down.

--split: deploy/compose.split.yaml instead, on two emulated machines: two network
namespaces joined by a veth pair (vessel 10.202.N.1, planner 10.202.N.2), each service
started with plain `podman run` (podman-compose 1.0.3 cannot do network_mode: host) in
its machine's namespace, with the command helmsman-deploycheck --launches reads from the
file; also reports perception's camera frame losses (shared memory on the vessel).

Needs root, podman, podman-compose, runc and the CNI dnsname plugin
(apt-get install podman podman-compose runc debootstrap
 golang-github-containernetworking-plugin-dnsname). The first run debootstraps the base
image (about a minute, needs the Debian mirror); later runs take about as long as the
image builds plus S.
USAGE
}

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --build-dir) [ $# -ge 2 ] || die "--build-dir needs a directory" 2; BUILD_DIR="$2"; shift ;;
    --duration) { [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]]; } || die "--duration needs seconds" 2
      DURATION="$2"; shift ;;
    --no-build) BUILD=0 ;;
    --split) SPLIT=1 ;;
    --json) JSON=1 ;;
    *) usage >&2; die "unknown option '$1'" 2 ;;
  esac
  shift
done

for tool in podman podman-compose; do
  command -v "$tool" >/dev/null || die "$tool is not installed" 2
done
[ -x /usr/lib/cni/dnsname ] || die "the CNI dnsname plugin is missing (service DNS); apt-get install golang-github-containernetworking-plugin-dnsname" 2

SERVICES=(simulator perception guidance control monitor evaluation)
COMPOSE=(podman-compose -p "$PROJECT" -f "$ROOT/deploy/compose.yaml")
NET="10.202.$(($$ % 250))"
NS_VESSEL="${PROJECT}-vessel" NS_PLANNER="${PROJECT}-planner"

down() {
  log "down: $PROJECT"
  if [ "$SPLIT" -eq 1 ]; then
    for svc in "${SERVICES[@]}"; do podman rm -f -t 5 "${PROJECT}_${svc}_1" >/dev/null 2>&1 || true; done
    ip netns del "$NS_VESSEL" 2>/dev/null || true
    ip netns del "$NS_PLANNER" 2>/dev/null || true
  else
    "${COMPOSE[@]}" down >/dev/null 2>&1 || true
    podman network rm -f "${PROJECT}_helmsman" >/dev/null 2>&1 || true
  fi
}

up_single_host() {
  log "up: $PROJECT (deploy/compose.yaml)"
  "${COMPOSE[@]}" up -d >"/tmp/$PROJECT-up.log" 2>&1 || {
    cat "/tmp/$PROJECT-up.log" >&2
    die "podman-compose up failed" 1
  }
}

# Two "machines": network namespaces joined by a veth pair.
make_machines() {
  command -v ip >/dev/null || die "needs iproute2 (ip netns)" 2
  { ip netns add "$NS_VESSEL" && ip netns add "$NS_PLANNER"; } || die "cannot create network namespaces" 2
  local va="hmv$$" vb="hmp$$"
  ip link add "$va" type veth peer name "$vb" || die "cannot create a veth pair" 2
  ip link set "$va" netns "$NS_VESSEL"
  ip link set "$vb" netns "$NS_PLANNER"
  ip -n "$NS_VESSEL" addr add "$NET.1/24" dev "$va"
  ip -n "$NS_PLANNER" addr add "$NET.2/24" dev "$vb"
  for ns in "$NS_VESSEL" "$NS_PLANNER"; do ip -n "$ns" link set lo up; done
  ip -n "$NS_VESSEL" link set "$va" up
  ip -n "$NS_PLANNER" link set "$vb" up
}

# podman run for one service of compose.split.yaml, in the namespace of the machine its
# dds.interfaces names (host networking there), with the file's ipc mode.
run_split_service() {  # launches_json service
  local args
  mapfile -t args < <(python3 - "$1" "$2" "$NET" "$NS_VESSEL" "$NS_PLANNER" <<'PY'
import json, sys
launch = json.loads(sys.argv[1])["services"][sys.argv[2]]
net, vessel_ns, planner_ns = sys.argv[3:6]
interfaces = [a for a in launch["command"] if a.startswith("dds.interfaces=")]
ns = planner_ns if interfaces and net + ".2" in interfaces[0] else vessel_ns
print("--network=ns:/run/netns/" + ns)
if launch["ipc"]:
    print("--ipc=" + launch["ipc"])
print(launch["image"])
for a in launch["command"]:
    print(a)
PY
  )
  podman run -d --name "${PROJECT}_$2_1" "${args[@]}" >/dev/null
}

up_split() {
  make_machines
  export HELMSMAN_VESSEL_HOST="$NET.1" HELMSMAN_PLANNER_HOST="$NET.2"
  export HELMSMAN_DOMAIN="${HELMSMAN_DOMAIN:-$((200 + $$ % 30))}"  # ipc host: private domain
  local check="$BUILD_DIR/tools/deploycheck/helmsman-deploycheck" launches
  [ -x "$check" ] || die "helmsman-deploycheck is not built in $BUILD_DIR" 1
  launches=$("$check" --build-dir "$BUILD_DIR" --launches "$ROOT/deploy/compose.split.yaml") ||
    die "deploy/compose.split.yaml does not pass helmsman-deploycheck" 1
  log "up: $PROJECT (deploy/compose.split.yaml: vessel $NET.1, planner $NET.2, domain $HELMSMAN_DOMAIN)"
  for svc in "${SERVICES[@]}"; do
    run_split_service "$launches" "$svc" || die "podman run of $svc failed" 1
  done
}

start=$SECONDS
if [ "$BUILD" -eq 1 ]; then
  "$ROOT/docker/build.sh" --build-dir "$BUILD_DIR" --services "$(IFS=,; echo "${SERVICES[*]}")"
fi
trap down EXIT
if [ "$SPLIT" -eq 1 ]; then up_split; else up_single_host; fi
log "running for $DURATION s"
sleep "$DURATION"

container_log() { podman logs "${PROJECT}_$1_1" 2>&1 || true; }

failed=() results=""
monitor_log=$(container_log monitor)
for svc in "${SERVICES[@]}"; do
  container="${PROJECT}_${svc}_1"
  state=$(podman inspect --format '{{.State.Status}}' "$container" 2>/dev/null || echo missing)
  active=false
  grep -q "$svc on .*-> active" <<<"$monitor_log" && active=true
  log "$svc: container $state, active on service_status: $active"
  if [ "$state" != running ] || [ "$active" != true ]; then
    failed+=("$svc")
    podman logs --tail 20 "$container" 2>&1 | sed "s/^/[deploy\/smoke] $svc| /" >&2 || true
  fi
  results="${results:+$results, }\"$svc\": {\"container\": \"$state\", \"active\": $active}"
done
mission=false tracking=false
grep -q "guidance: mission" <<<"$(container_log guidance)" && mission=true
grep -q "control: mode .* -> tracking" <<<"$(container_log control)" && tracking=true
lost=$(container_log perception | grep -o 'sample_lost on helmsman/camera_frame.*total [0-9]*' |
  tail -1 | grep -o '[0-9]*$' || true)
log "guidance received the mission: $mission; control tracked guidance's trajectory: $tracking"
log "camera frames perception reported lost: ${lost:-0} (about $((DURATION * 10)) sent)"
[ "$mission" = true ] || failed+=("mission")
[ "$tracking" = true ] || failed+=("trajectory")

ok=true
[ "${#failed[@]}" -eq 0 ] || ok=false
if [ "$JSON" -eq 1 ]; then
  printf '{"ok": %s, "mode": "%s", "project": "%s", "duration_s": %s, "mission_received": %s, "trajectory_tracked": %s, "camera_frames_lost": %s, "services": {%s}, "seconds": %s}\n' \
    "$ok" "$([ "$SPLIT" -eq 1 ] && echo split || echo single_host)" "$PROJECT" "$DURATION" \
    "$mission" "$tracking" "${lost:-0}" "$results" "$((SECONDS - start))"
fi
[ "$ok" = true ] || die "failed: ${failed[*]}" 1
log "ok: every service active across containers ($((SECONDS - start)) s)"

#!/usr/bin/env bash
# deploy/smoke.sh: builds the images, brings deploy/compose.yaml up with podman-compose,
# lets it run, and checks that every service reported active on helmsman/service_status
# across the containers (the monitor's log), that guidance received the simulator's
# mission (data across containers, not only heartbeats), and that no container exited.
# Always takes the stack down again. Progress on stderr; --json one object on stdout.
# Exit 0 ok, 1 a check failed, 2 bad usage or missing tools.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${HELMSMAN_BUILD_DIR:-$ROOT/build/release}"
DURATION=20
BUILD=1
JSON=0
PROJECT="helmsman-smoke-$$"
export CONTAINERS_CONF="${CONTAINERS_CONF:-$ROOT/docker/containers.conf}"

log() { printf '[deploy/smoke] %s\n' "$*" >&2; }
die() { printf '[deploy/smoke] error: %s\n' "$1" >&2; exit "${2:-1}"; }

usage() {
  cat <<'USAGE'
usage: deploy/smoke.sh [--build-dir DIR] [--duration S] [--no-build] [--json]

Builds the images (docker/build.sh), starts deploy/compose.yaml under podman-compose as
project helmsman-smoke-<pid>, waits S seconds (default 20), checks that simulator,
perception, guidance, control and monitor are running, that the monitor heard each of
them report active, and that guidance got the mission, then takes the stack down.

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
    --json) JSON=1 ;;
    *) usage >&2; die "unknown option '$1'" 2 ;;
  esac
  shift
done

for tool in podman podman-compose; do
  command -v "$tool" >/dev/null || die "$tool is not installed" 2
done
[ -x /usr/lib/cni/dnsname ] || die "the CNI dnsname plugin is missing (service DNS); apt-get install golang-github-containernetworking-plugin-dnsname" 2

SERVICES=(simulator perception guidance control monitor)
COMPOSE=(podman-compose -p "$PROJECT" -f "$ROOT/deploy/compose.yaml")

down() {
  log "down: $PROJECT"
  "${COMPOSE[@]}" down >/dev/null 2>&1 || true
  podman network rm -f "${PROJECT}_helmsman" >/dev/null 2>&1 || true
}

start=$SECONDS
if [ "$BUILD" -eq 1 ]; then
  "$ROOT/docker/build.sh" --build-dir "$BUILD_DIR" --services "$(IFS=,; echo "${SERVICES[*]}")"
fi
trap down EXIT
log "up: $PROJECT (deploy/compose.yaml)"
"${COMPOSE[@]}" up -d >"/tmp/$PROJECT-up.log" 2>&1 || {
  cat "/tmp/$PROJECT-up.log" >&2
  die "podman-compose up failed" 1
}
log "running for $DURATION s"
sleep "$DURATION"

failed=() results=""
monitor_log=$(podman logs "${PROJECT}_monitor_1" 2>&1 || true)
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
mission=false
guidance_log=$(podman logs "${PROJECT}_guidance_1" 2>&1 || true)
grep -q "guidance: mission" <<<"$guidance_log" && mission=true
log "guidance received the mission over DDS: $mission"
[ "$mission" = true ] || failed+=("mission")

ok=true
[ "${#failed[@]}" -eq 0 ] || ok=false
if [ "$JSON" -eq 1 ]; then
  printf '{"ok": %s, "project": "%s", "duration_s": %s, "mission_received": %s, "services": {%s}, "seconds": %s}\n' \
    "$ok" "$PROJECT" "$DURATION" "$mission" "$results" "$((SECONDS - start))"
fi
[ "$ok" = true ] || die "failed: ${failed[*]}" 1
log "ok: every service active across containers ($((SECONDS - start)) s)"

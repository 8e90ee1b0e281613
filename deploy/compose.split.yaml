# The planner on another machine than the real-time controller: two computers on one
# network, host networking on each, DDS discovery by unicast to both machines' addresses.
#
#   vessel computer (HELMSMAN_VESSEL_HOST): simulator (or, on a boat, the vessel gateway),
#     perception, control, monitor; camera frames stay on this machine (shared memory)
#   planner computer (HELMSMAN_PLANNER_HOST): guidance (MILP planner)
#
# On both machines (same images, docker/build.sh; same file):
#   export HELMSMAN_VESSEL_HOST=192.168.1.10 HELMSMAN_PLANNER_HOST=192.168.1.20
#   vessel computer:   <compose> -f deploy/compose.split.yaml up -d simulator perception control monitor
#   planner computer:  <compose> -f deploy/compose.split.yaml up -d guidance
# where <compose> handles `network_mode: host`: docker compose, or podman-compose >= 1.0.6.
# Debian 12's podman-compose 1.0.3 adds a bridge network to every container and podman
# refuses the mix ("cannot set multiple networks without bridge network mode";
# podman-compose issue #397); see deploy/README.md for the plain `podman run` lines.
#
# Settings (environment, defaults in brackets):
#   HELMSMAN_VESSEL_HOST, HELMSMAN_PLANNER_HOST  IPv4 addresses of the two machines (required)
#   HELMSMAN_DOMAIN      DDS domain id of every service [0]
#   HELMSMAN_SCENARIO    scenario file inside the image [config/scenarios/paper.yaml]
#   HELMSMAN_CONTROLLER  pid | mpc [pid]
#   HELMSMAN_TAG         image tag [latest]
#
# Every service announces to both machines (dds.peers) and binds only its own machine's
# address (dds.interfaces). Only small topics cross (vessel_state, mission, obstacles,
# trajectory, plan_status, service_status). tools/deploycheck checks this file.
services:
  simulator:
    image: localhost/helmsman-simulator:${HELMSMAN_TAG:-latest}
    command: [helmsman-simulator, --config, config/simulator.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "scenario=${HELMSMAN_SCENARIO:-config/scenarios/paper.yaml}",
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_VESSEL_HOST:?vessel computer address}]"]
    network_mode: host
    ipc: host

  perception:
    image: localhost/helmsman-perception:${HELMSMAN_TAG:-latest}
    command: [helmsman-perception, --config, config/perception.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_VESSEL_HOST:?vessel computer address}]"]
    network_mode: host
    ipc: host

  control:
    image: localhost/helmsman-control:${HELMSMAN_TAG:-latest}
    command: [helmsman-control, --config, config/control.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "controller=${HELMSMAN_CONTROLLER:-pid}",
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_VESSEL_HOST:?vessel computer address}]"]
    network_mode: host
    ipc: host

  monitor:
    image: localhost/helmsman-monitor:${HELMSMAN_TAG:-latest}
    command: [helmsman-monitor, --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_VESSEL_HOST:?vessel computer address}]"]
    network_mode: host
    ipc: host

  # The verdict and KPIs on the vessel computer: run folder in ./runs/compose there.
  evaluation:
    image: localhost/helmsman-evaluation:${HELMSMAN_TAG:-latest}
    command: [helmsman-evaluation, --config, config/evaluation.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "scenario=${HELMSMAN_SCENARIO:-config/scenarios/paper.yaml}",
              --set, run_dir=/runs/compose,
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_VESSEL_HOST:?vessel computer address}]"]
    volumes: ["./runs:/runs"]
    network_mode: host
    ipc: host

  guidance:
    image: localhost/helmsman-guidance:${HELMSMAN_TAG:-latest}
    command: [helmsman-guidance, --config, config/guidance.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "dds.peers=[${HELMSMAN_VESSEL_HOST:?vessel computer address}, ${HELMSMAN_PLANNER_HOST:?planner computer address}]",
              --set, "dds.interfaces=[${HELMSMAN_PLANNER_HOST:?planner computer address}]"]
    network_mode: host

# The whole stack on one host: every service in its own container on one bridge network,
# the evaluation writing its run folder to ./runs/compose.
#
#   docker/build.sh                    # images localhost/helmsman-<service>:latest
#   podman-compose -f deploy/compose.yaml up -d
#   podman-compose -f deploy/compose.yaml logs monitor
#   podman-compose -f deploy/compose.yaml down
#
# Settings (environment, defaults in brackets):
#   HELMSMAN_DOMAIN      DDS domain id of every service [0]
#   HELMSMAN_SCENARIO    scenario file inside the image [config/scenarios/paper.yaml]
#   HELMSMAN_CONTROLLER  pid | mpc [pid]
#   HELMSMAN_TAG         image tag [latest]
#
# DDS discovery: each container has its own address on the bridge network, found through
# the network's service DNS (CNI dnsname plugin). HELMSMAN_PEERS lists every service;
# the image's entrypoint resolves the names and adds `--set dds.peers=[...]` and
# `--set dds.interfaces=[<own address>]` (libs/bus takes IPv4 addresses, not names).
# Shared memory is off: containers do not share /dev/shm, so camera frames go over UDP
# on the bridge. tools/deploycheck checks this file (ctest -L deploy).
services:
  simulator:
    image: localhost/helmsman-simulator:${HELMSMAN_TAG:-latest}
    command: [helmsman-simulator, --config, config/simulator.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "scenario=${HELMSMAN_SCENARIO:-config/scenarios/paper.yaml}",
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    networks: [helmsman]

  perception:
    image: localhost/helmsman-perception:${HELMSMAN_TAG:-latest}
    command: [helmsman-perception, --config, config/perception.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    networks: [helmsman]

  guidance:
    image: localhost/helmsman-guidance:${HELMSMAN_TAG:-latest}
    command: [helmsman-guidance, --config, config/guidance.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    networks: [helmsman]

  control:
    image: localhost/helmsman-control:${HELMSMAN_TAG:-latest}
    command: [helmsman-control, --config, config/control.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "controller=${HELMSMAN_CONTROLLER:-pid}",
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    networks: [helmsman]

  monitor:
    image: localhost/helmsman-monitor:${HELMSMAN_TAG:-latest}
    command: [helmsman-monitor, --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    networks: [helmsman]

  # The verdict and KPIs: the run folder (trace, plans, kpis.json, report) in ./runs/compose
  # on the host, the evaluation's `mission` diagnostic in the monitor's log.
  evaluation:
    image: localhost/helmsman-evaluation:${HELMSMAN_TAG:-latest}
    command: [helmsman-evaluation, --config, config/evaluation.yaml,
              --domain, "${HELMSMAN_DOMAIN:-0}",
              --set, "scenario=${HELMSMAN_SCENARIO:-config/scenarios/paper.yaml}",
              --set, run_dir=/runs/compose,
              --set, dds.shared_memory=false]
    environment:
      HELMSMAN_PEERS: simulator,perception,guidance,control,monitor,evaluation
    volumes: ["./runs:/runs"]
    networks: [helmsman]

networks:
  helmsman:
    driver: bridge

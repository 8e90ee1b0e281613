# The Helmsman topic contract: every DDS topic, its type, QoS and who publishes and
# subscribes. Code builds its QoS from this file (libs/contract), the contract tests check
# running services against it, and the README's topic table is generated from it
# (`./helmsman contract table`). Durations are in seconds; 0 means infinite.
#
# qos keys: reliability (reliable|best_effort), durability (volatile|transient_local),
# history_depth (keep last N), deadline_s, lifespan_s, liveliness (automatic|
# manual_by_participant|manual_by_topic), liveliness_lease_s.
# A subscriber entry may be a service name or {service: NAME, qos: {...}} to request a
# weaker QoS than the topic's default (for example a monitor that accepts best effort).
version: 1
services: [simulator, vessel_gateway, perception, guidance, control, monitor, evaluation, recorder, bridge,
           supervisor, operator]

topics:
  - name: helmsman/vessel_state
    type: helmsman::msg::VesselState
    description: Own-ship state estimate (NED pose, body velocities, validity).
    qos: {reliability: best_effort, durability: volatile, history_depth: 1, deadline_s: 0.5,
          liveliness: automatic, liveliness_lease_s: 2.0}
    publishers: [simulator, vessel_gateway]
    subscribers: [guidance, control, perception, monitor, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  - name: helmsman/thruster_command
    type: helmsman::msg::ThrusterCommand
    description: Actuator commands (azimuth rev/s and angle, bow PWM); the actuator side holds on a missed deadline.
    qos: {reliability: reliable, durability: volatile, history_depth: 1, deadline_s: 0.25,
          liveliness: automatic, liveliness_lease_s: 1.0}
    publishers: [control]
    subscribers: [simulator, vessel_gateway, {service: monitor, qos: {reliability: best_effort}},
                  {service: evaluation, qos: {deadline_s: 0}}, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  # The vessel gateway does not subscribe: the Tito Neri's firmware takes actuator references
  # (rpm, degrees), so the gateway drives it from thruster_command; allocating a force there
  # would be a second allocator beside control's, with its own limits. A vessel that
  # allocates thrust itself would subscribe here.
  - name: helmsman/force_command
    type: helmsman::msg::GeneralizedForce
    description: Force the thruster command produces (thrust model), tau = [X, Y, N], for vessels that allocate thrust themselves.
    qos: {reliability: reliable, durability: volatile, history_depth: 1, deadline_s: 0.25,
          liveliness: automatic, liveliness_lease_s: 1.0}
    publishers: [control]
    subscribers: [{service: monitor, qos: {reliability: best_effort}}, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  - name: helmsman/mission
    type: helmsman::msg::Mission
    description: Goal, way-points, nominal speed and safety margin of the current mission; the operator replaces it on a running stack (helmsman-missiontool).
    qos: {reliability: reliable, durability: transient_local, history_depth: 1}
    publishers: [simulator, monitor, operator]
    subscribers: [guidance, monitor, evaluation, recorder, bridge]

  - name: helmsman/trajectory
    type: helmsman::msg::Trajectory
    description: Planned timed positions and velocities; a restarted controller gets the current plan.
    qos: {reliability: reliable, durability: transient_local, history_depth: 1}
    publishers: [guidance]
    subscribers: [control, {service: monitor, qos: {reliability: best_effort, durability: volatile}}, evaluation, recorder, bridge]

  - name: helmsman/plan_status
    type: helmsman::msg::PlanStatus
    description: Solver status, objective, gap, solve time and problem size of every plan.
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [guidance]
    subscribers: [monitor, evaluation, recorder, bridge]

  - name: helmsman/obstacles
    type: helmsman::msg::ObstacleList
    description: Tracked obstacles (pose, size, velocity, covariance); expire after their lifespan.
    qos: {reliability: reliable, durability: volatile, history_depth: 1, deadline_s: 1.0, lifespan_s: 1.0}
    publishers: [perception]
    subscribers: [guidance, monitor, {service: evaluation, qos: {deadline_s: 0}}, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  - name: helmsman/camera_frame
    type: helmsman::msg::CameraFrame
    description: Aligned RGB-D frame (848x480, about 2 MB); same host only.
    qos: {reliability: best_effort, durability: volatile, history_depth: 1, deadline_s: 0.5}
    publishers: [simulator]
    subscribers: [perception, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  - name: helmsman/control_status
    type: helmsman::msg::ControlStatus
    description: Controller mode, tracking errors, saturation and solve time.
    qos: {reliability: best_effort, durability: volatile, history_depth: 5}
    publishers: [control]
    subscribers: [monitor, evaluation, recorder, bridge]

  - name: helmsman/service_status
    type: helmsman::msg::ServiceStatus
    description: Heartbeat of every service (lifecycle state, diagnostics), one instance per service.
    qos: {reliability: reliable, durability: transient_local, history_depth: 1, deadline_s: 2.0,
          liveliness: automatic, liveliness_lease_s: 3.0}
    publishers: [simulator, vessel_gateway, perception, guidance, control, monitor, evaluation, recorder,
                 bridge]
    subscribers: [supervisor, monitor, {service: recorder, qos: {deadline_s: 0}},
                  {service: bridge, qos: {deadline_s: 0}}]

  - name: helmsman/truth/vessels
    type: helmsman::msg::VesselState
    description: Ground truth of own ship and traffic, for evaluation only (recorder and bridge pass it on).
    qos: {reliability: best_effort, durability: volatile, history_depth: 8}
    publishers: [simulator]
    subscribers: [evaluation, recorder, bridge]

  - name: helmsman/truth/obstacles
    type: helmsman::msg::ObstacleList
    description: Ground-truth obstacle list, for evaluation only (recorder and bridge pass it on).
    qos: {reliability: best_effort, durability: volatile, history_depth: 1}
    publishers: [simulator]
    subscribers: [evaluation, recorder, bridge]

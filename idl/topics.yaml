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
           supervisor, operator, camera, tito_neri, ros2_operator]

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
    description: Aligned RGB-D frame (848x480, about 2 MB); same host only. camera = helmsman-camera --from DIR (a frame folder) in the simulator's place.
    qos: {reliability: best_effort, durability: volatile, history_depth: 1, deadline_s: 0.5}
    publishers: [simulator, camera]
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
    subscribers: [supervisor, monitor, {service: control, qos: {deadline_s: 0}},
                  {service: recorder, qos: {deadline_s: 0}},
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

  # The Tito Neri's own ROS 2 interface (the lab's ROS 2 <-> Arduino bridge on the boat; the
  # vessel gateway's ros2 backend, docs/gateway.md "ROS 2 backend"). ROS 2's naming: topic
  # /A/B is DDS topic rt/A/B, type pkg/msg/Name is pkg::msg::dds_::Name_ (idl/ros2/);
  # {vessel_id} is the lab's VESSEL_ID (gateway key ros2.vessel_id, default RAS_TN_DB).
  # tito_neri is the boat's bridge (the simulator's own_ship_io: ros2 stands in for it with a
  # participant of that name); ros2_operator a lab node taking over on the priority channel.
  # QoS: ROS 2's default profile (reliable, volatile, keep last 10) as the bridge creates its
  # endpoints; the GNSS fix is sensor data (best effort, keep last 1, the lab's driver).
  - name: rt/{vessel_id}/reference/actuation
    type: sensor_msgs::msg::dds_::JointState_
    description: Actuator references by joint name (propellers rpm, bow -1..1, azimuth angles rad); a missing name or NaN keeps that actuator's last reference.
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [vessel_gateway]
    subscribers: [tito_neri]

  - name: rt/{vessel_id}/reference/actuation_prio
    type: sensor_msgs::msg::dds_::JointState_
    description: The same on the priority channel; while it was heard in the last 3 s the bridge ignores the normal one.
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [ros2_operator]
    subscribers: [tito_neri, vessel_gateway]

  - name: rt/{vessel_id}/telemetry
    type: std_msgs::msg::dds_::Float32MultiArray_
    description: The Arduino firmware's 21 telemetry numbers as they come (references, measured rpm, clock, IMU, magnetometer), 25 Hz.
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [tito_neri]
    subscribers: [vessel_gateway]

  - name: rt/{vessel_id}/state/yaw
    type: std_msgs::msg::dds_::Float32_
    description: Heading from the magnetometer [rad].
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [tito_neri]
    subscribers: [vessel_gateway]

  - name: rt/{vessel_id}/telemetry/imu
    type: sensor_msgs::msg::dds_::Imu_
    description: Orientation from the yaw (roll = pitch = 0), gyro [rad/s], acceleration [m/s^2], frame world.
    qos: {reliability: reliable, durability: volatile, history_depth: 10}
    publishers: [tito_neri]
    subscribers: [vessel_gateway]

  - name: rt/{vessel_id}/telemetry/gnss/fix
    type: sensor_msgs::msg::dds_::NavSatFix_
    description: RTK GNSS fix (Emlid Reach via the lab's NMEA driver); status and covariance tell RTK fixed from float.
    qos: {reliability: best_effort, durability: volatile, history_depth: 1}
    publishers: [tito_neri]
    subscribers: [vessel_gateway]

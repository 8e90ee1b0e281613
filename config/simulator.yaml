# helmsman-simulator service configuration. Every key is optional (the values below are
# the defaults); an unknown key, wrong type or out-of-range value exits with code 2.
#
# Scenario file: own ship start, mission, obstacles, traffic, environment, camera mount,
# seed; the vessel file it names gives the hull, thrusters and sensors. A relative path is
# looked up in the working directory, next to this file and its parent directories, then
# in the source tree the binary was built from.
scenario: config/scenarios/paper.yaml

# Node step, lock-stepped to the wall clock [Hz], 10..1000. Each step takes the latest
# thruster command and integrates the model up to now at the vessel file's internal RK4
# rate (integration_rate_hz, 200 Hz for the Tito Neri); so this bounds command latency
# (10 ms at 100 Hz), not the physics. helmsman/vessel_state goes out whenever a sensor
# releases a measurement (GNSS 5 Hz, heading 16 Hz for the Tito Neri).
step_rate_hz: 100

# helmsman/truth/vessels (own ship + traffic) and helmsman/truth/obstacles [Hz], 0.1..100.
truth_rate_hz: 20

# Actuator watchdog [s], 0.02..10: with no valid thruster command for this long the
# propellers and the bow thruster go to zero (azimuth angles hold) until commands return,
# counted as diagnostic thruster_command_timeout. Default: the contract deadline of
# helmsman/thruster_command (0.25 s).
command_timeout_s: 0.25

# Arrival radius published in helmsman/mission [m], 0.01..100.
goal_tolerance_m: 0.5

camera:
  enabled: true        # publish helmsman/camera_frame (848x480 RGB-D, ~2 MB a frame)
  rate_hz: 10          # frames per second [Hz], 0.1..30
  camera_id: d435i     # CameraFrame.camera_id
  max_range_m: 10      # no depth beyond this range [m], 1..65 (D435i-like thinning to it)

# Own-ship I/O: dds (thruster_command in, vessel_state out, as above) | serial (the boat
# behind its own wire protocols, for helmsman-gateway: a pseudo-terminal with the Arduino
# firmware's behaviour and an NMEA 0183 TCP server) | ros2 (the boat behind the lab's ROS 2
# bridge, for helmsman-gateway's ros2 backend: JointState references in; telemetry, yaw,
# Imu and NavSatFix out, on a participant of its own). With serial or ros2 the simulator
# neither publishes vessel_state nor takes thruster_command. Traffic, camera, truth and
# mission are the same.
own_ship_io: dds
serial_own_ship:           # used with own_ship_io: serial
  device_link: ""          # symlink made to the pseudo-terminal, for the gateway's
                           # serial.device ("": none, the /dev/pts path is logged)
  telemetry_rate_hz: 25    # the firmware's t;... telemetry [Hz], 1..100
  nmea_host: 127.0.0.1     # IPv4 address the NMEA server listens on
  nmea_port: 9001          # TCP port [-] (the Emlid Reach's); GGA+RMC+VTG per GNSS fix (5 Hz)
  fix_quality: 4           # GGA fix quality reported [-] (4 RTK fixed, 5 float, 0 none)
  hdop: 0.6                # GGA HDOP reported [-]
  field_order: port_first  # how the firmware reads references: port_first | starboard_first
  watchdog_s: 4.0          # firmware watchdog: no valid reference this long -> all 0 [s]
  datum:                   # WGS84 of the scenario's origin
    latitude_deg: 52.0     # [deg] (the lab's default datum, Delft)
    longitude_deg: 4.37    # [deg]
    height_m: 0.0          # [m] above the WGS84 ellipsoid
ros2_own_ship:             # used with own_ship_io: ros2 (the lab's ROS 2 bridge)
  vessel_id: RAS_TN_DB     # the lab's VESSEL_ID: topics rt/<vessel_id>/... (idl/topics.yaml)
  priority_hold_s: 3.0     # a reference on actuation_prio holds the normal channel off [s]
  telemetry_rate_hz: 25    # telemetry, state/yaw and telemetry/imu [Hz], 1..100
  fix_quality: 4           # GNSS quality as GGA [-]: NavSatFix status (4, 5: GBAS) and
  hdop: 0.6                # ... covariance ((0.02 m RTK fixed, 0.3 float, 2.5 else) x HDOP)^2
  field_order: port_first  # how the firmware under the bridge reads references
  watchdog_s: 4.0          # firmware watchdog: no reference this long -> all 0 [s]
  datum:                   # WGS84 of the scenario's origin
    latitude_deg: 52.0     # [deg]
    longitude_deg: 4.37    # [deg]
    height_m: 0.0          # [m] above the WGS84 ellipsoid

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)
  shared_memory: true    # same-host shared-memory transport (camera frames use it)
  # DDS Security (docs/security.md), off by default; ./helmsman up --secure sets it:
  # security: {enable: true, dir: DIR, identity: simulator}  # identity: default own role

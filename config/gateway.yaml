# helmsman-gateway configuration: the vessel gateway to the real Tito Neri (docs/gateway.md).
# Every key is optional (the values below are the defaults); an unknown key, wrong type or
# out-of-range value exits with code 2 naming file, key and reason.

backend: serial             # serial (Arduino firmware + NMEA over TCP) | ros2 (the lab's
                            # ROS 2 interface over DDS, section ros2)
vessel_id: own              # vessel_state's vessel_id; thruster_command for other ids is ignored
realtime_priority: 0        # SCHED_FIFO priority of the gateway's threads, 1..99 (root or an
                            # rtprio limit); 0 = normal scheduler. Refused: a warning and the
                            # diagnostic `scheduling`, the gateway runs on

serial:                     # the Arduino over USB
  device: /dev/ttyACM0      # serial device path (a udev symlink by serial number is safer)
  baud: 115200              # [baud] the firmware's rate; 9600..115200
  field_order: port_first   # reference field order: port_first (the firmware reads port
                            # rpm, starboard rpm, bow, port angle, starboard angle) |
                            # starboard_first (what the lab's 2024 ROS bridge writes)
  reconnect_initial_s: 0.5  # first retry after the device is lost [s]
  reconnect_max_s: 8.0      # the retry delay doubles up to this [s]
  silence_timeout_s: 2.0    # no byte (telemetry is 25 Hz) for this long: reopen [s]

nmea:                       # the RTK receiver's NMEA 0183 stream over TCP (Emlid Reach)
  host: 192.168.42.1        # receiver address (IPv4 or a host name)
  port: 9001                # [-] TCP port of the NMEA output
  reconnect_initial_s: 0.5  # [s]
  reconnect_max_s: 8.0      # [s]
  silence_timeout_s: 2.0    # no sentence (5 Hz) for this long: reconnect [s]

ros2:                       # the lab's ROS 2 interface (backend ros2; docs/gateway.md)
  vessel_id: RAS_TN_DB      # the lab's VESSEL_ID: topics rt/<vessel_id>/... (idl/topics.yaml)
  rtk_fixed_max_std_m: 0.05 # a GBAS NavSatFix with horizontal 1-sigma up to this is RTK
                            # fixed, above it RTK float (NavSatFix has no RTK flag) [m]

reference:
  period_s: 0.05            # reference re-sent at least this often [s], 0.01..1
  command_timeout_s: 0.25   # thruster_command older than this -> zero reference [s]
                            # (default: the contract deadline of helmsman/thruster_command);
                            # with period_s it must stay below the firmware's 4 s watchdog
  max_rpm: 3600             # propeller reference clamp [rpm] (60 rev/s)
  max_angle_deg: 135        # azimuth reference clamp [deg], whole degrees on the wire
  max_bow: 1.0              # bow thruster clamp [-], normalised
  dead_band_rpm: 480        # the firmware switches a propeller off at |rpm| <= this [rpm]
  dead_band_bow: 0.03       # ... and the bow thruster at |bow| <= this [-]

datum:                      # WGS84 origin of the local NED frame (the scenario's x = y = 0)
  latitude_deg: 52.0        # [deg] north positive (the lab's default datum, Delft)
  longitude_deg: 4.37       # [deg] east positive
  height_m: 0.0             # [m] above the WGS84 ellipsoid

gnss:
  min_fix: gps              # fixes ranked below are poor: gps | dgps | rtk_float | rtk_fixed
                            # (on the water with the MPC use rtk_fixed)
  max_hdop: 5.0             # [-] fixes with a higher HDOP are poor
  fix_timeout_s: 1.0        # no usable fix this long -> position invalid (control holds) [s]
  max_fix_age_s: 2.0        # fix UTC further than this from the computer's clock: stale [s];
                            # 0 = not checked (no synchronised clock on board)
  max_speed_mps: 3.0        # a fix implying more than this from the last one is a jump [m/s]
  jump_floor_m: 0.5         # ... unless it is closer than this [m]

heading:
  source: magnetometer      # magnetometer: from the firmware's telemetry (either backend) |
                            # yaw: the bridge's state/yaw, yaw rate from its Imu (ros2 only)
  imu_axes: z_up            # axes of the telemetry's (and the bridge Imu's) IMU vectors: z_up
                            # (the firmware sends the BNO055's own frame: board flat, x forward,
                            # y port, z up) | z_down (x forward, y starboard, z down)
  offset_rad: 0.0           # calibration: magnetic -> true heading incl. mounting error [rad]
                            # (a board with x aft: pi, what the lab's ROS bridge adds)
  std_rad: 0.02             # 1-sigma heading error reported in vessel_state [rad]
  telemetry_timeout_s: 0.5  # no heading sample (telemetry with IMU, or yaw) this long ->
                            # heading invalid [s]

estimator:                  # alpha-beta filters on fixes and heading
  position_gain: 0.5        # alpha on each fix [-]
  velocity_gain: 0.2        # beta on each fix [-]
  heading_gain: 0.6         # alpha on each heading sample [-]
  yaw_rate_gain: 0.2        # beta on each heading sample (without a gyro) [-]
  restart_after_s: 1.0      # gap after which a filter starts over [s]

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5     # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                 # DDS domain id, 0..232 (--domain overrides)

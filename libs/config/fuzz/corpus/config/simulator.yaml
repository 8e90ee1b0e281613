dds.domain=7
scenario: config/scenarios/paper.yaml
step_rate_hz: 100
truth_rate_hz: 20
command_timeout_s: 0.25
goal_tolerance_m: 0.5
camera:
  enabled: true        # publish helmsman/camera_frame (848x480 RGB-D, ~2 MB a frame)
  rate_hz: 10          # frames per second [Hz], 0.1..30
  camera_id: d435i     # CameraFrame.camera_id
  max_range_m: 10      # no depth beyond this range [m], 1..65 (D435i-like thinning to it)
own_ship_io: dds
serial_own_ship:           # used with own_ship_io: serial
  device_link: ""          # symlink made to the pseudo-terminal, for the gateway's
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
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)
  shared_memory: true    # same-host shared-memory transport (camera frames use it)

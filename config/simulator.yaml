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

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)
  shared_memory: true    # same-host shared-memory transport (camera frames use it)

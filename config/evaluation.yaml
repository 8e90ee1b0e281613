# helmsman-evaluation service configuration. Every key is optional (the values below are
# the defaults); an unknown key, wrong type or out-of-range value exits with code 2.
#
# The scenario being run (the simulator's `scenario`): its name, duration (the mission's
# time limit), static obstacle ids and vessel file (hull size for collisions, actuator
# names). Goal, arrival radius and safety margin come from helmsman/mission. A relative
# path is looked up in the working directory, next to this file and its parents, then in
# the source tree.
scenario: config/scenarios/paper.yaml

# Run folder (docs/run-folder.md); created if missing. Empty: runs/<UTC time>-<scenario>
# in the working directory. ./helmsman up sets it to its own run folder.
run_dir: ""

vessel_id: own               # the own ship's id on the truth and command topics

# Scoring, as the lockstep runner (helmsman-scenario run --fast) does it:
settle_s: 30.0               # the mission ends this long after arrival (steady-state error over its last 5 s) [s], 0..600
clearance_tolerance_m: 0.23  # tracking error allowed into the safety margin [m], 0..10
steady_state_window_s: 5.0   # steady-state error averaged over the run's end [s], 0.1..600

flush_period_s: 1.0          # CSV rows reach the files at least this often [s], 0.05..60
truth_obstacles_period_s: 0.2  # moving obstacles in obstacles_truth.csv every [s], 0.01..0.5

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5      # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)

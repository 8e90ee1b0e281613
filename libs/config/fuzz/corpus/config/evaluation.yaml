dds.domain=7
scenario: config/scenarios/paper.yaml
run_dir: ""
vessel_id: own               # the own ship's id on the truth and command topics
settle_s: 30.0               # the mission ends this long after arrival (steady-state error over its last 5 s) [s], 0..600
clearance_tolerance_m: 0.23  # tracking error allowed into the safety margin [m], 0..10
steady_state_window_s: 5.0   # steady-state error averaged over the run's end [s], 0.1..600
flush_period_s: 1.0          # CSV rows reach the files at least this often [s], 0.05..60
truth_obstacles_period_s: 0.2  # moving obstacles in obstacles_truth.csv every [s], 0.01..0.5
heartbeat_period_s: 0.5      # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)

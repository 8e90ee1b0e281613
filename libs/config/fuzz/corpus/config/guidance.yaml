dds.domain=7
planner_file: config/planner.yaml
mode: receding
vessel_id: own              # which vessel's state and mission to plan for
state_timeout_s: 1.0        # no replanning from a vessel state older than this [s], 0.05..60
plan_without_obstacle_source: false  # true: plan before any obstacle list arrived (no perception)
obstacle_timeout_s: 3.0     # older obstacle lists: hold, the obstacle source is gone [s]
margin_growth_mps: 0.05     # clearance growth per second of prediction for moving obstacles [m/s]
static_speed_mps: 0.08      # obstacles estimated slower than this are planned as moored (no growth; perception gives moored boxes up to 0.06) [m/s]
global_replan_tolerance_m: 0.2  # global mode: once its plan comes nearer than margin less this to an obstacle known now, receding horizon for the rest of the mission [m]
global_steps: 60            # samples N of a global plan, spanning twice the route's nominal duration [-], 10..2000
heartbeat_period_s: 0.5     # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                 # DDS domain id, 0..232 (--domain overrides)

# MILP path planner (libs/planner). Units in every key; see helmsman/planner/params.hpp.
# Every key is listed with the struct default (a test checks both); an unknown key, wrong
# type or out-of-range value is an error naming file and key.
milp:
  formulation: continuous     # continuous | paper (Garofano et al. 2022 baseline)
  cost_x: 1.0                 # weight of |x - x_ref| per step [1/m]
  cost_y: 1.0                 # weight of |y - y_ref| per step [1/m]
  speed_polygon_sides: 16     # sides of the polygon inscribed in the speed circle [-]
  accel_polygon_sides: 8      # sides of the polygon inscribed in the acceleration circle [-]
  time_limit_s: 20.0          # CBC wall-clock limit for a global plan [s]
  threads: 1                  # CBC threads [-]
  relative_gap: 1.0e-6        # optimality gap to stop at [-]
  paper_big_m_m: 100.0        # the paper formulation's single big-M [m]
  clearance_buffer_m: 0.001   # extra clearance inside the MILP against round-off [m]
  use_geometric_seed: true    # initial incumbent from a visibility-graph path
  homotopy_seeds: false       # also seed from every side assignment (<= 4 static obstacles)
  switch_descent: true        # static rectangles passed once: move the seed's switch samples while the LP improves
  multi_seed_descent: true    # global plans: descend seeds of several homotopies, keep the best (false: one seed)
  cut_generators: true        # CBC default cut generators
  min_round_share: 0.3        # no new lazy round with less of the time limit left [-]
  paper_semantics: false      # continuous, diagnostics: the paper's constraint set with all speed-ups
  step_bound_cuts: false      # continuous: per-step cost >= L1 distance of the reference to free space
  coupled_step_cut: true      # continuous: sum of costs >= DP over the face sequences of the segments
  sloped_step_cuts: false     # continuous: plus sloped rows (envelope per obstacle; bound +10 %, slower)
receding:
  horizon_steps: 30           # N [-]
  dt_s: 0.5                   # plan step [s]
  replan_period_s: 0.5        # replanning interval [s]
  solver_time_limit_s: 0.07   # limit per replan, model building included [s]
  min_recovery_clearance_m: 0.5  # a start inside a margin but this far from the footprint is planned from [m]
  margin_recovery_mps: 0.05   # rate the lacking clearance is paid back in such a plan [m/s]
  route_extra_margin_m: 0.3   # reference along the route round static obstacles (margin + this); -1: straight [m]
  max_reference_lead_m: 4.0   # the reference keeps the schedule up to this far ahead of a delayed vessel [m]
  terminal_weight: 5.0        # the last sample's deviation counts this many times (tail cost) [-]
  max_fallback_offset_m: 0.5  # the shifted previous plan is a fallback only this near the vessel [m]
  evasive: true               # no plan in time: best of a fan of turn/speed manoeuvres by clearance (false: hold)
  colregs: false              # COLREGs mode: encounters (Rules 13-15) restrict the passing side
  colregs_cpa_m: 4.0          # risk of collision: closest approach nearer; also the wrong side's berth [m]
  colregs_horizon_s: 60.0     # ... within this time [s]
  colregs_head_on_course_deg: 10.0   # head-on: courses reciprocal within this [deg]
  colregs_head_on_bearing_deg: 10.0  # ... and the target within this of own bow [deg]
  colregs_min_speed_mps: 0.05 # slower vessels are not under way: no encounter [m/s]
  colregs_overtaking_side: any  # side of the overtaken vessel to pass on: any | port | starboard
  colregs_give_way_course_change_deg: 30.0  # Rule 16: give-way alters to starboard by this at once; 0: off [deg]
  colregs_stand_on_action_tcpa_s: 20.0      # Rule 17: stand-on keeps course until the CPA is this near ... [s]
  colregs_stand_on_course_change_deg: 30.0  # ... then alters to starboard by this; 0: off [deg]
limits:
  max_speed_mps: 0.5          # own ship speed limit [m/s]
  max_accel_mps2: 0.1         # acceleration limit [m/s^2]; 0 switches it off
  nominal_speed_mps: 0.3      # reference speed in receding mode [m/s]
  safety_margin_m: 2.0        # clearance to every obstacle footprint [m]
  start_cone_rad: 0.35        # global plans from rest: set off within this of the heading [rad]
  start_turn_rate_radps: 0.1  # ... the cone widening at this rate up to 1.4 rad (none in time: planned without) [rad/s]
refine:                       # global plans: the MILP's coarse samples -> a trajectory a hull can follow
  enabled: true               # LP on the fine grid with the MILP's faces fixed; checked like any plan
  fine_step_s: 0.5            # fine grid step; plans already this fine are left alone [s]
  jerk_weight: 100.0          # cost per metre of third difference of position, per axis [1/m]
  corridor_m: 1.5             # fine samples stay this near the coarse path, per axis [m]

dds.domain=7
controller: mpc             # mpc (3-DOF model, ADMM QP) | pid (LOS + analytical Nomoto autopilot + surge loop)
rate_hz: 20.0               # control and command rate [Hz], 1..200
vessel_id: own              # whose state and trajectory are tracked
vessel_file: config/vessels/tito_neri.yaml
arrive_radius_m: 0.15       # plan remaining shorter than this and stopped: keep station [m]
failsafe:
  state_deadline_s: 0.25      # vessel state older than this -> HOLD with zero thrust [s]
  trajectory_deadline_s: 2.0  # receding plan older than this -> HOLD, hold_action [s]
  hold_action: station_keeping  # on a stale trajectory: station_keeping | zero_thrust
  recovery_delay_s: 0.0       # data fresh this long before tracking resumes [s]
pid:
  nomoto_k_per_s: 0.674       # Nomoto K [1/s], identified by helmsman-simtool identify
  nomoto_t_s: 6.01            # Nomoto T [s]
  settling_time_s: 5.0        # autopilot design requirement, 1 % settling [s]
  max_steering_rad: 0.8       # azimuth steering saturation [rad]
  heading_integral_gain_per_s2: 0.0  # integral on heading error [rad/(rad s)]
  lookahead_m: 0.5            # LOS look-ahead distance, the least [m]
  lookahead_time_s: 3.0       # ... growing to this many seconds at the vessel's speed [s]
  tangent_preview_m: 0.2      # path direction read at least this far ahead of the closest point [m]
  tangent_preview_time_s: 1.5 # ... and this many seconds ahead at the vessel's speed (turns anticipated) [s]
  tangent_chord_m: 0.2        # ... as the chord over +- this about that point (a kink swings no heading) [m]
  los_integral_gain_per_s: 0.0  # ILOS cross-track integral rate [1/s], 0 = plain LOS
  speed_preview_s: 2.0        # reference speed taken this far ahead [s]
  feedforward_preview_s: 3.0  # turn-rate feedforward taken this far ahead [s]
  corner_preview_m: 1.5       # path scanned ahead for turns; 0 = no corner speed cap [m]
  corner_speed_mps: 0.1       # speed cap facing a turn of 90 degrees or more [m/s]
  bow_assist: true            # yaw moment the azimuths cannot give (slow, saturated) from the bow thruster
mpc:
  step_s: 0.1                 # prediction step [s]
  prediction_horizon: 30      # Np [steps]
  control_horizon: 10         # Nc [moves]
  state_weight: [2000.0, 2000.0, 40.0, 20.0, 20.0, 200.0]  # on x [1/m^2], y [1/m^2], psi
  terminal_weight_scale: 5.0  # Q_N = scale * Q [-]
  increment_weight: [20.0, 20.0, 80.0]  # on dtau: X, Y [1/N^2], N [1/(N m)^2]
  tau_weight: [0.01, 0.01, 0.01]        # on tau: X, Y [1/N^2], N [1/(N m)^2]
  tau_min: [-3.0, -2.0, -1.0]           # X, Y [N], N [N m]
  tau_max: [3.0, 2.0, 1.0]              # X, Y [N], N [N m]
  tau_rate_max: [3.0, 3.0, 1.5]         # X, Y [N/s], N [N m/s]
  qp_max_iterations: 400      # ADMM iteration cap per solve [-]
estimator:
  enabled: true
  model_acceleration_psd_m2ps3: 3.0e-5        # per NED axis [m^2/s^3]
  model_yaw_acceleration_psd_rad2ps3: 2.0e-5  # [rad^2/s^3]
  acceleration_psd_m2ps3: 3.0e-4              # without a force (kinematic) [m^2/s^3]
  yaw_acceleration_psd_rad2ps3: 2.0e-4        # without a force [rad^2/s^3]
  reset_after_s: 1.0          # no GNSS fix this long: restart from the next one [s]
station_keeping:
  kp: [2.0, 2.0, 1.0]         # X, Y [N/m], N [N m/rad]
  kd: [6.0, 6.0, 1.5]         # X, Y [N s/m], N [N m s/rad]
  tau_max: [2.0, 2.0, 0.8]    # X, Y [N], N [N m], symmetric
heartbeat_period_s: 0.5     # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                 # DDS domain id, 0..232 (--domain overrides)

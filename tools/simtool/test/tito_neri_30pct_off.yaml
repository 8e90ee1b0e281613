# Test start model of `helmsman-simtool fit`: config/vessels/tito_neri.yaml with every
# fitted value 30 % off (up and down in turn); the fit must find the shipped values again.
# Tito Neri, TU Delft Researchlab Autonomous Shipping 1:30 model-scale harbour tug.
# 3-DOF (surge, sway, yaw) Fossen model parameters, NED, body origin at the centre of
# gravity, 0.51 m forward of the aft end. Body x forward, y starboard.
# Sources:
#  [RAS]  RAS-Delft/ras_ros_core_control_modules, tools/titoneri_parameters.py (primary)
#  [TB]   RAS-Delft/TurtleBoat simulator (related TU Delft code)
#  [LAB]  Researchlab Autonomous Shipping lab documentation
#  [RL]   MarWaltz/TUD_RL environment
#  [EST]  our own estimate or modelling choice (reason given)
# Each value names its source by one of these tags.
name: tito_neri
length_m: 0.97                 # [LAB] 0.97-0.98 m
beam_m: 0.30                   # [LAB] 0.30-0.33 m
integration_rate_hz: 200       # [EST] RK4 internal rate; [TB] runs at 400 Hz, >=100 Hz suffices

mass:
  m_kg: 16.9                   # [RAS] M_RB = diag(m, m, Iz)
  iz_kgm2: 0.51                # [RAS]

added_mass:                    # positive entries of M_A, M = M_RB + M_A
  x_udot_kg: 1.2               # [RAS]
  # [TB] 1.2; [RAS] gives 49.2. We default to [TB]: with 49.2 the Munk moment makes the
  # hull strongly directionally unstable (sway-yaw eigenvalue +0.43 1/s at 0.3 m/s, a 10/10
  # zig-zag never recovers), which contradicts the paper's clean first-order Nomoto fit and
  # PID design. tito_neri_ras.yaml keeps 49.2 for studies.
  y_vdot_kg: 1.2
  n_rdot_kgm2: 1.8             # [RAS]
  y_rdot_kgm: 0.0              # [RAS] not given, taken as 0
  n_vdot_kgm: 0.0              # [RAS] not given, taken as 0

damping:                       # positive entries, force = -D(nu)*nu
  d11_ns_per_m: 3.43408         # truth 2.6416 x 1.3
  d22_ns_per_m: 15.33238        # truth 21.9034 x 0.7
  d26_ns: -1.0952              # [RAS] sway force per yaw rate, N/(rad/s)
  d62_ns: -1.0952              # [RAS] yaw moment per sway speed, N m/(m/s)
  d66_nms: 0.1365               # truth 0.105 x 1.3
  quadratic:
    x_uu_ns2_per_m2: 0.0       # [RAS] none given
    y_vv_ns2_per_m2: 0.0       # [RAS] none given
    # [RAS] says yaw damping is ~0.525 at high rates and 0.105 at low rates. [EST] we
    # reach 0.525 N m s/rad of effective damping (0.105 + N_rr*|r|) at |r| = 1 rad/s.
    n_rr_nms2: 0.294            # truth 0.42 x 0.7

azimuths:                      # azimuth angle 0 = thrust along body +x; positive towards +y
  - id: starboard
    x_m: -0.405                # [RAS]
    y_m: 0.075                 # [RAS]
    max_speed_rps: 60.0        # [RAS] propeller speed limits -60..60 rev/s
    speed_rate_rps2: 120.0     # [RAS]
    min_angle_rad: -2.35619449 # [RAS] -3*pi/4
    max_angle_rad: 2.35619449  # [RAS] +3*pi/4
    angle_rate_radps: 2.19911486  # [RAS] 0.7*pi rad/s
    thrust_coefficient_ns2: 0.00126776  # truth 0.0009752 x 1.3
  - id: port
    x_m: -0.405                # [RAS]
    y_m: -0.075                # [RAS]
    max_speed_rps: 60.0        # [RAS]
    speed_rate_rps2: 120.0     # [RAS]
    min_angle_rad: -2.35619449 # [RAS]
    max_angle_rad: 2.35619449  # [RAS]
    angle_rate_radps: 2.19911486  # [RAS]
    thrust_coefficient_ns2: 0.00068264  # truth 0.0009752 x 0.7

bow_thruster:                  # tunnel thruster, pushes along body +y for positive PWM
  x_m: 0.311                   # [RAS]
  y_m: 0.0                     # [RAS]
  max_pwm: 1.0                 # [RAS] normalised PWM -1..1
  pwm_rate_per_s: 2.0          # [RAS]
  thrust_per_pwm_n: 2.5025     # truth 3.575 x 0.7

sensors:
  gnss:                        # [LAB] RTK GNSS (Emlid M2+); [TB] publishes GNSS at 5 Hz
    rate_hz: 5.0               # [TB]
    position_noise_m: 0.02     # [EST] RTK fix, 2 cm 1-sigma per axis
    velocity_noise_mps: 0.02   # [EST]
    latency_s: 0.1             # [EST] receiver + serial link
    dropout_probability: 0.0   # [EST] per fix; scenarios may raise it
    stale_after_s: 1.0         # [EST] fix older than this is reported invalid
  heading:                     # [LAB] Bosch BNO055 9-axis IMU; [TB] heading at 16 Hz
    rate_hz: 16.0              # [TB]
    heading_noise_rad: 0.01    # [EST] ~0.6 deg, fused IMU heading indoors
    yaw_rate_noise_radps: 0.005  # [EST] gyro noise
    latency_s: 0.02            # [EST]
    dropout_probability: 0.0   # [EST]
    stale_after_s: 0.5         # [EST]

# Overtaking (COLREG rule 13): a slow offshore vessel 4 m ahead on the same course; own ship
# at 0.3 m/s closes at 0.2 m/s and must pass it within about 20 s.
name: overtaking
description: Overtaking a slower offshore vessel ahead on the same course.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 20.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 90
seed: 13
traffic:
  - id: osv1
    class: offshore
    start: {x_m: 0.1, y_m: 4.0, psi_rad: 1.5708}
    velocity: {north_mps: 0.0, east_mps: 0.1}
environment:
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

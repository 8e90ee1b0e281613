name: crossing_starboard
description: Crossing encounter, target from starboard (own ship is the give-way vessel).
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 20.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 90
seed: 15
traffic:
  - id: osv1
    class: offshore
    start: {x_m: -7.0, y_m: 10.0, psi_rad: 0.0}
    speed_mps: 0.2
    waypoints: [{x_m: 8.0, y_m: 10.0}]
environment:
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

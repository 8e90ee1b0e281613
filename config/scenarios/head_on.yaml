# Head-on encounter (COLREG rule 14): own ship heads east, a tug comes the other way on a
# reciprocal course offset 0.2 m to the north. Closing speed 0.55 m/s, meeting near y = 9 m
# after about 36 s.
name: head_on
description: Head-on encounter with one tugboat on a reciprocal course.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 20.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 90
seed: 14
traffic:
  - id: tug1
    class: tugboat
    start: {x_m: 0.2, y_m: 20.0, psi_rad: -1.5708}
    speed_mps: 0.25
    waypoints: [{x_m: 0.2, y_m: -5.0}]
environment:
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

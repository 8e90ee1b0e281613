name: crowded
description: Five moving vessels (tugboats and offshore vessels) crossing and meeting.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 20.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 120
seed: 5
traffic:
  - id: tug_head_on
    class: tugboat
    start: {x_m: 0.5, y_m: 22.0, psi_rad: -1.5708}
    speed_mps: 0.2
    waypoints: [{x_m: 0.5, y_m: -5.0}]
  - id: osv_crossing_stbd
    class: offshore
    start: {x_m: -8.0, y_m: 8.0, psi_rad: 0.0}
    speed_mps: 0.25
    waypoints: [{x_m: 8.0, y_m: 8.0}]
  - id: tug_crossing_port
    class: tugboat
    start: {x_m: 6.0, y_m: 14.0, psi_rad: 3.1416}
    velocity: {north_mps: -0.15, east_mps: 0.0}
  - id: osv_slow_ahead
    class: offshore
    start: {x_m: -0.3, y_m: 3.0, psi_rad: 1.5708}
    velocity: {north_mps: 0.0, east_mps: 0.08}
  - id: tug_patrol        # loops a rectangle across the route
    class: tugboat
    start: {x_m: 3.0, y_m: 16.0, psi_rad: 3.1416}
    speed_mps: 0.2
    loop: true
    waypoints: [{x_m: -3.0, y_m: 16.0}, {x_m: -3.0, y_m: 18.0}, {x_m: 3.0, y_m: 18.0},
                {x_m: 3.0, y_m: 16.0}]
environment:
  current: {north_mps: 0.01, east_mps: 0.0}
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

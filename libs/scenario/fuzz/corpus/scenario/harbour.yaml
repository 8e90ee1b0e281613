name: harbour
description: Harbour basin transit past moored tugboats and offshore vessels.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 22.0}
nominal_speed_mps: 0.25
safety_margin_m: 0.5
duration_s: 150
seed: 7
obstacles:
  - id: quay_north
    polygon: [{x_m: 3.0, y_m: -2.0}, {x_m: 4.0, y_m: -2.0}, {x_m: 4.0, y_m: 25.0},
              {x_m: 3.0, y_m: 25.0}]
    height_m: 0.4
  - id: pier_south
    polygon: [{x_m: -4.0, y_m: 4.0}, {x_m: -3.0, y_m: 4.0}, {x_m: -3.0, y_m: 25.0},
              {x_m: -4.0, y_m: 25.0}]
    height_m: 0.4
  - id: moored_tug_a      # alongside the quay, bow east
    box: {x_m: 2.8, y_m: 5.0, psi_rad: 1.5708, length_m: 0.97, width_m: 0.30}
    height_m: 0.28
    class: tugboat
  - id: moored_osv_a
    box: {x_m: 2.78, y_m: 9.5, psi_rad: 1.5708, length_m: 1.50, width_m: 0.33}
    height_m: 0.32
    class: offshore
  - id: moored_tug_b      # bow west
    box: {x_m: 2.8, y_m: 15.0, psi_rad: -1.5708, length_m: 0.97, width_m: 0.30}
    height_m: 0.28
    class: tugboat
  - id: moored_osv_b      # alongside the pier
    box: {x_m: -2.78, y_m: 12.0, psi_rad: 1.5708, length_m: 1.50, width_m: 0.33}
    height_m: 0.32
    class: offshore
  - id: buoy
    box: {x_m: 0.9, y_m: 18.5, psi_rad: 0.0, length_m: 0.2, width_m: 0.2}
    height_m: 0.15
environment:
  current: {north_mps: 0.0, east_mps: 0.02, variation_mps: 0.005, time_constant_s: 120}
  wind: {force_n: 0.1, direction_rad: 3.1416, yaw_moment_nm: 0.0}
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

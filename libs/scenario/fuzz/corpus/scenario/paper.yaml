name: paper
description: >
  Paper scenario: start (0.7, 0.4) m, goal (2.2, 17.5) m, three rectangular obstacles
  blocking the straight line, safety margin two ship lengths.
vessel: config/vessels/tito_neri.yaml
start: {x_m: 0.7, y_m: 0.4, psi_rad: 1.4834}   # heading along the start-goal line
goal: {x_m: 2.2, y_m: 17.5}
nominal_speed_mps: 0.3
safety_margin_m: 2.0
duration_s: 180
seed: 2022
obstacles:
  - id: o1
    box: {x_m: 0.5, y_m: 3.4, psi_rad: 0.0, length_m: 1.6, width_m: 0.3}
    height_m: 0.3
  - id: o2
    box: {x_m: 2.1, y_m: 8.95, psi_rad: 0.0, length_m: 1.6, width_m: 0.3}
    height_m: 0.3
  - id: o3
    box: {x_m: 1.4, y_m: 14.5, psi_rad: 0.0, length_m: 1.6, width_m: 0.3}
    height_m: 0.3
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

# A straight 10 m run north past one box, for the evaluation service's test: the test
# process plays simulator, guidance and control, and moves the own ship itself.
name: evaluation_box
description: Straight run north past one 2 x 2 m box 2 m east of the route.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 0.0}
goal: {x_m: 10.0, y_m: 0.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 40
obstacles:
  - id: box
    box: {x_m: 5.0, y_m: 3.0, psi_rad: 0.0, length_m: 2.0, width_m: 2.0}

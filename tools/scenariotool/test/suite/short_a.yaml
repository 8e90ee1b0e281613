# A short open-water leg for the suite's progress test (tools/scenariotool/CMakeLists.txt).
name: short_a
description: Four metres of open water, no traffic.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 4.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 60
seed: 3

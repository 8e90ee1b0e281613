# Pipeline benchmark (helmsman-pipebench, ./helmsman bench pipeline): a tug comes the other
# way on the own ship's line, first beyond the camera's 10 m depth range, so it enters the
# view after some seconds (about 9 s at a closing speed of about 0.65 m/s) with the route
# straight through it, and the planner must react to what perception reports. One tug
# per run: after an avoidance the receding planner does not come back to the old line, so
# a second vessel on that line would often already be clear; the benchmark repeats the
# run instead (--runs). Not in config/scenarios/, so the scenario suite does not run it.
name: pipeline
description: A tug appears ahead on a reciprocal course; pipeline latency benchmark.
start: {x_m: 0.0, y_m: 0.0, psi_rad: 1.5708}
goal: {x_m: 0.0, y_m: 30.0}
nominal_speed_mps: 0.3
safety_margin_m: 1.0
duration_s: 120
seed: 7
traffic:
  - id: tug
    class: tugboat
    start: {x_m: 0.2, y_m: 16.0, psi_rad: -1.5708}
    speed_mps: 0.4
    waypoints: [{x_m: 0.2, y_m: -40.0}]
environment:
  waves: {force_amplitude_n: 0.05, moment_amplitude_nm: 0.01, time_constant_s: 2.0}
camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}

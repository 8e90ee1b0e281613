# Garofano et al. (ISCSS 2022) basin test, restated in metres (the paper gives decimetres:
# start (7, 4) dm, goal (22, 175) dm). Indoor basin: no current, wind or waves.
#
# Obstacle placement (the paper does not publish it): three rectangles 1.6 m (north-south)
# by 0.3 m (east-west), each crossing the straight start-goal line, alternating sides so the
# route must weave north-south-north. With the 2 m margin (two ship lengths of 0.97 m,
# rounded up) every box, inflated on all sides, spans 4.3 m east-west; the gaps between the
# inflated boxes (1.25 m east-west) are where the route changes side. Inflated boxes:
#   o1 x [-2.3, 3.3], y [1.25, 5.55]   -> pass north (x > 3.3)
#   o2 x [-0.7, 4.9], y [6.80, 11.10]  -> pass south (x < -0.7)
#   o3 x [-1.4, 4.2], y [12.35, 16.65] -> pass north (x > 4.2)
# A route that keeps the full margin (checked by libs/scenario/test):
#   (0.7,0.4) (3.5,1.1) (3.5,5.8) (-0.9,6.5) (-0.9,11.3) (4.4,12.1) (4.4,16.8) (2.2,17.5)
# Each side choice is the cheaper one for an L1 deviation cost from the straight line.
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

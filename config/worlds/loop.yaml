# A ring corridor for loop closure (eval_mapping's loop cases): 14 m x 8 m outside, a 11 m x 5 m block inside,
# 1.5 m wide all round, so the corridor's centre line is a 38 m loop. Shallow boxes against the outer walls
# (cabinets, radiators) keep each stretch from being a bare corridor. Metres; z up.
name: loop
wall_height: 2.5
wall_thickness: 0.1
walls:
  - {from: [0, 0], to: [14, 0]}
  - {from: [14, 0], to: [14, 8]}
  - {from: [14, 8], to: [0, 8]}
  - {from: [0, 8], to: [0, 0]}
boxes:
  - {name: block, center: [7.0, 4.0], size: [11.0, 5.0, 2.5]}
  - {name: cabinet_s1, center: [3.0, 0.15], size: [0.6, 0.25, 1.2]}
  - {name: cabinet_s2, center: [7.5, 0.15], size: [1.0, 0.25, 0.9]}
  - {name: cabinet_s3, center: [11.0, 0.12], size: [0.4, 0.2, 1.5]}
  - {name: cabinet_e1, center: [13.85, 2.8], size: [0.25, 0.6, 1.0]}
  - {name: cabinet_e2, center: [13.88, 5.3], size: [0.2, 0.9, 1.4]}
  - {name: cabinet_n1, center: [10.5, 7.85], size: [0.7, 0.25, 1.1]}
  - {name: cabinet_n2, center: [6.0, 7.88], size: [0.5, 0.2, 1.6]}
  - {name: cabinet_n3, center: [2.8, 7.85], size: [1.1, 0.25, 0.8]}
  - {name: cabinet_w1, center: [0.15, 5.2], size: [0.25, 0.7, 1.2]}
  - {name: cabinet_w2, center: [0.12, 2.6], size: [0.2, 0.5, 1.0]}
robots:
  - {name: robot1, pose: [2.0, 0.75, 0.0]}

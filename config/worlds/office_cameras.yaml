# The office with four infrastructure cameras in its west room (x 0..7 m) and a movable box for them to watch
# (move it at run time: rosservice call /move_object "{name: box1, x: 3.8, y: 3.0, yaw: 0.3}").
extends: office.yaml
name: office_cameras
objects:
  - {name: box1, shape: box, label: box, center: [2.0, 1.0], size: [0.5, 0.5, 0.5], yaw: 0.0}
cameras:  # 2.4 m up in the room's corners, looking at its middle (640 x 480, 60 degrees)
  - {name: cam_sw, position: [0.15, 0.15, 2.4], target: [3.5, 3.5, 0.0]}
  - {name: cam_se, position: [6.85, 0.15, 2.4], target: [3.5, 3.5, 0.0]}
  - {name: cam_ne, position: [6.85, 7.85, 2.4], target: [3.5, 3.5, 0.0]}
  - {name: cam_nw, position: [0.15, 7.85, 2.4], target: [3.5, 3.5, 0.0]}

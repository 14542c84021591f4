# A small room for the recogniser's tests: a crate and a bin on an open floor. robot1 sees the crate from the
# west with the bin to its right; robot2 sees the crate alone, from 40 deg further round (south-west).
# robot3 sees the bin alone from the west-south-west; robot4 sees it from the other side (171 deg round),
# the crate to the bin's right.
name: objects_room
wall_height: 2.0
wall_thickness: 0.1
walls:
  - {from: [0, 0], to: [6, 0]}
  - {from: [6, 0], to: [6, 6]}
  - {from: [6, 6], to: [0, 6]}
  - {from: [0, 6], to: [0, 0]}
objects:
  - {name: crate, shape: box, center: [3.0, 3.0], size: [0.45, 0.35, 0.30], yaw: 0.4}
  - {name: bin, shape: cylinder, center: [3.6, 2.4], radius: 0.17, height: 0.45}
robots:
  - {name: robot1, pose: [1.8, 3.0, 0.0]}
  - {name: robot2, pose: [2.08, 2.23, 0.698]}
  - {name: robot3, pose: [2.4, 2.0, 0.322]}
  - {name: robot4, pose: [4.8, 2.6, -2.976]}
cameras: []

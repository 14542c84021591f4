# The demo world: a 12 m x 8 m office floor with two rooms, a corridor door, furniture and three
# recognisable objects. Metres and radians; z up; walls extruded from the floor.
name: office
wall_height: 2.5
wall_thickness: 0.1
walls:
  # outer walls
  - {from: [0, 0], to: [12, 0]}
  - {from: [12, 0], to: [12, 8]}
  - {from: [12, 8], to: [0, 8]}
  - {from: [0, 8], to: [0, 0]}
  # partition between the two rooms, with a 1.2 m door at y 3.4..4.6
  - {from: [7, 0], to: [7, 3.4]}
  - {from: [7, 4.6], to: [7, 8]}
  # a low wall (half height) the camera sees over
  - {from: [2, 6.5], to: [4.5, 6.5], height: 1.0}
boxes:
  - {name: cabinet, center: [11.5, 7.0], size: [0.8, 1.6, 1.8]}
  - {name: shelf, center: [0.35, 4.0], size: [0.5, 2.0, 2.0]}
cylinders:
  - {name: pillar, center: [4.5, 2.0], radius: 0.25, height: 2.5}
tables:
  # 0.75 m high: the 0.34 m robot passes under it, its 0.2 m camera sees four legs
  - {name: desk, center: [3.0, 4.0], size: [1.6, 0.8], height: 0.75}
  # 0.30 m high: too low to pass under, a block for the robot
  - {name: coffee_table, center: [9.5, 2.0], size: [1.0, 0.6], height: 0.30, top_thickness: 0.05}
objects:
  - {name: bin, shape: cylinder, center: [5.5, 6.0], radius: 0.17, height: 0.45}
  - {name: crate, shape: box, center: [9.8, 6.0], size: [0.45, 0.35, 0.30], yaw: 0.4}
  - {name: post, shape: box, center: [1.5, 1.5], size: [0.12, 0.12, 0.90]}
robots:
  - {name: robot1, pose: [1.5, 3.0, 0.0]}
  - {name: robot2, pose: [10.0, 4.0, 3.14159]}
  - {name: robot3, pose: [5.5, 7.2, 3.14159]}  # for three-robot exploration
cameras: []  # fixed infrastructure cameras: {name, position: [x, y, z], rpy: [r, p, y], width, height, hfov_deg}

# The merger for fleet_sim.launch in the office world with known initial poses: each robot's mapper starts
# at identity, so its map frame is where it was spawned (config/worlds/office.yaml).
known_init_poses: true
initial_poses:
  robot1: [1.5, 3.0, 0.0]
  robot2: [10.0, 4.0, 3.14159]

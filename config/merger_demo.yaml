# The merger in the demo, with known initial poses: robot1's mapper starts at its spawn pose (its map frame
# is the world frame), robot2's at identity (its map frame is where it was spawned). scripts/demo also tries
# the unknown-pose estimate on the saved maps with merge_maps.
reference_robot: robot1
known_init_poses: true
initial_poses:
  robot1: [0.0, 0.0, 0.0]
  robot2: [10.0, 4.0, 3.14159]

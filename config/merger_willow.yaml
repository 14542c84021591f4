# The merger for demo_fleet.launch with known_poses:=true in the willow_offices world: each robot's map frame is
# where it was spawned (config/worlds/willow_offices.yaml); robot1's is the merged map's frame.
known_init_poses: true
initial_poses:
  robot1: [0.0, 0.0, 0.0]
  robot2: [10.3, 0.0, 0.0]
  robot3: [19.3, 0.0, 3.14159]

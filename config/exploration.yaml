# Exploration (private params of exploration_node). Metres, seconds; points in the exploration map's frame.
robots: [robot1, robot2]
map_topic: /map                       # the merged map (or one robot's: /robot1/map with goal_frame robot1/map)
base_frame: "<robot>/base_link"       # <robot> is each robot's name
goal_frame: "<robot>/map"             # goals go out in the robot's own map frame (through the merger's TF)
goal_topic: "<robot>/goal_pose"
planner_status_topic: "<robot>/planner_status"   # a refusal (no path, goal in an obstacle) fails the goal
mission_status_topic: "<robot>/mission_status"   # "at the goal" ends it, "stuck" fails it
robot_map_topic: "<robot>/map"        # a robot not placed in the merged map yet explores this, its own map ("": waits)
rate_hz: 1.0                          # cycles per second
tf_max_age: 3.0                       # s: an older pose (no TF, nodes killed) skips the robot, its goal goes to others
tf_timeout: 0.1                       # s
robot_radius: -1.0                    # m; < 0: the first robot's URDF footprint (circumscribed) + safety_margin
safety_margin: 0.05                   # m, as the planner's
map_resolution: 0.05                  # m: the map is coarsened to this for exploring (the mappers' is 1 cm)
footprint_radius: 0.0                 # m: where robots stood is marked free within this (0: the robot radius above)
detector: rrt                         # rrt (global + one local tree per robot) | wavefront (the baseline)
explored_map: ""                      # when set: the map the cycle worked on is saved there (<base>.pgm/.yaml) when explored
wavefront_sweep: true                 # rrt: a cycle the trees leave every robot without a goal sweeps the map by wavefront too
global_iterations: 300                # global RRT steps per cycle
local_iterations: 100                 # per robot
approach_range: 2.4                   # m: the farthest a robot stands from the frontier it is sent to see
approach_min_range: 1.0               # m: and the nearest where it can (the depth camera is blind up to 0.4 m)
no_progress_time: 30.0                # s without progress_step nearer its goal: the goal failed
progress_step: 0.2                    # m
approach_moved: 0.3                   # m: a kept goal whose approach point moves this far is sent again
keep_approach: true                   # a goal's approach point stays while a robot there still sees its frontier
start_time: 5.0                       # s before "explored" can be said
finish_cycles: 3                      # cycles with nowhere to go: explored
max_attempts: 3                       # a frontier a goal ended at this often is not offered again (only blacklisted
                                      # ones left: the blacklist is forgotten)
retry_elsewhere: 1.0                  # m: tried before, a frontier is approached at least this far from where it was
unknown_clearance: -1.0               # m: approach points only where robots get through cells this far from unseen
                                      # ones (set it to the planners' unknown clearance when they keep out of unknown)
rrt:
  eta: 0.5                            # m: the longest tree step
  free_space_seeds: 20                # extra roots on known free cells (no clicks)
  seed: 1
filter:
  cluster_radius: 0.5                 # m: frontier points this near are one frontier
  sensor_range: 3.0                   # m: the depth camera's useful range
  camera_fov_deg: 60.0
  min_gain: 0.05                      # m2
assigner:
  lambda: 0.5                         # m2 of gain one metre of driving is worth
  hysteresis: 1.5                     # a new goal must score this many times the kept one
  goal_match: 0.6                     # m
  sensor_range: 3.0                   # m: frontiers this near another robot's goal lose gain
  shared_discount: 0.8
  blacklist_radius: 0.8               # m
  blacklist_time: 120.0               # s

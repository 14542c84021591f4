# Path planner (private params of planner_node). Metres, map frame.
backend: wavefront          # wavefront | ompl_rrtconnect | ompl_rrtstar
occupied_threshold: 50      # map cells at or above are obstacles
unknown_traversable: true   # plan through unknown space as if free ("no walls until seen")
robot_radius: 0.25          # used only without robot_description: otherwise from the URDF footprint
radius_from_footprint: circumscribed  # circumscribed (safe to turn in place) | inscribed
safety_margin: 0.05         # m added to that radius: mapping error and path-following slack
clearance: 0.20             # m beyond the radius over which a cost keeps paths off walls
cost_scaling_factor: 7.0    # 1/m: how fast that cost decays (costmap_2d's inflation; on a costmap topic its own applies)
clearance_cost: 40          # extra per step at the inscribed edge (costmap cost 252), scaled down with the cost
unknown_cost: 10            # extra per step where the footprint would touch unseen space (a step costs 10): paths keep to what the camera has seen
goal_directed: true
heuristic_weight: 1.25  # weighted A*: a path at most 1.25x the least cost (bench_planner: lengths <= 1.03x the optimum), fewer cells in open rooms
corridor_half_width: 1.0    # m: search first within this of the least-cost route over 4 x 4-cell blocks (the whole map if that holds no path)
smooth: true
ompl_time_limit: 1.0        # s
# node
replan_check: true          # replan when a new map blocks the current path
replan_period: 2.0          # s: also replan from the robot's pose this often while a goal is set (0: never)
tf_timeout: 0.2             # s

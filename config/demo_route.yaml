# The demo drive for robot1 in the office world: [left track m/s, right track m/s, seconds] per segment.
# Down room 1 past the pillar, left, forward, right, through the door into room 2, turn round, back.
start_delay: 1.0
rate_hz: 20.0
route: [0.4, 0.4, 9.0,
        -0.2, 0.2, 2.0,
        0.3, 0.3, 3.0,
        0.2, -0.2, 2.0,
        0.4, 0.4, 6.0,
        -0.2, 0.2, 4.0,
        0.4, 0.4, 7.0]
# After the route: the mission drives robot1 to this goal (map frame, m) through the planner, from the far
# side of room 1 through the door and round the low coffee table in room 2.
goal: [10.4, 1.2]
goal_frame: robot1/map
goal_timeout: 120.0         # s (sim time)

# The demo drive for robot1 in the office world: [left track m/s, right track m/s, seconds] per segment.
# Down room 1 past the pillar, left, forward, right, through the door into room 2, turn round with a stop
# facing back at the bin in room 1 (2.6 m, from the south-east) to click and record it, on round and back,
# then turn right and stop with the bin in view again from the south-south-west (2.4 m, 60 deg further round).
# Recognition pauses while the tracks move.
start_delay: 1.0
rate_hz: 20.0
route: [0.4, 0.4, 9.0,
        -0.2, 0.2, 2.0,
        0.3, 0.3, 3.0,
        0.2, -0.2, 2.0,
        0.4, 0.4, 6.0,
        -0.2, 0.2, 3.1,
        0.0, 0.0, 3.0,
        -0.2, 0.2, 1.1,
        0.4, 0.4, 7.0,
        0.2, -0.2, 2.3,
        0.0, 0.0, 3.0]
record_at: 27.1             # s into the route, in the first stop: click the bin, record it
record_point: [5.5, 6.0, 0.2]
record_point_frame: robot1/map
record_name: bin
record_service: /robot1/recogniser/record
# After the route: the mission drives robot1 to this goal (map frame, m) through the planner, from the far
# side of room 1 through the door and round the low coffee table in room 2.
goal: [10.4, 1.2]
goal_frame: robot1/map
goal_timeout: 120.0         # s (sim time)

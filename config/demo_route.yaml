# The demo drive for robot1 in the office world: [left track m/s, right track m/s, seconds] per segment.
# Forward past the pillar, left, under the desk (0.75 m high, the robot is 0.34 m), right, forward.
start_delay: 1.0
rate_hz: 20.0
route: [0.4, 0.4, 4.0,
        -0.2, 0.2, 2.0,
        0.3, 0.3, 6.0,
        0.2, -0.2, 2.0,
        0.4, 0.4, 4.0]

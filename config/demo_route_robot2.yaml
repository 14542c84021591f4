# The demo drive for robot2 (office world, spawned at (10, 4) facing west in room 2): it turns on the spot
# a little more than once, mapping room 2, and stays out of robot1's way. [left m/s, right m/s, seconds].
start_delay: 1.0
rate_hz: 20.0
route: [-0.15, 0.15, 12.0]

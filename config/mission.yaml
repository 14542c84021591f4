# Path following (private params of mission_node). Metres, seconds, radians.
lookahead: 0.35             # m ahead of the closest path point
max_linear: 0.3             # m/s
max_angular: 1.0            # rad/s
heading_gain: 2.0
turn_in_place_angle: 0.6    # rad: larger heading errors turn on the spot
goal_tolerance: 0.08        # m
slow_radius: 0.5            # m
max_track_speed: 0.5        # m/s per track (the track width comes from the URDF)
rate_hz: 20.0
pose_timeout: 0.5           # s: an older robot pose stops the robot

# Path following (private params of mission_node). Metres, seconds, radians.
lookahead: 0.35             # m ahead of the closest path point
corner_cut: 0.04            # m: the aim point is pulled in so the robot does not cut corners by more
max_linear: 0.3             # m/s
max_angular: 1.0            # rad/s
heading_gain: 2.0
turn_in_place_angle: 0.6    # rad: larger heading errors turn on the spot
align_angle: 0.1            # rad: on a new goal, first turn on the spot to face the path (the camera looks ahead)
goal_tolerance: 0.04        # m (the mapper's pose is the robot's belief: truth may differ by a few cm more)
slow_radius: 0.5            # m
max_track_speed: 0.5        # m/s per track (the track width comes from the URDF)
stall_window: 2.0           # s: told to move this long without moving or turning is a stall (0: off)
stall_min_travel: 0.03      # m
stall_min_turn: 0.1         # rad
backoff_distance: 0.25      # m reversed after a stall, then it faces the (replanned) path again
backoff_speed: 0.1          # m/s
max_recoveries: 3           # stalls per goal before it stops and reports "stuck"
rate_hz: 20.0
tf_max_age: 0.5             # s: an older robot pose stops the robot (the TF policy)
align_at_goal: false        # true: at the goal, turn on the spot to the goal pose's heading (exploration sets it)
yaw_tolerance: 0.15         # rad: that heading is reached this well
publish_tracks: true        # false: cmd_vel only (cmd_vel_tracks_node makes the track speeds, as when the firmware drives)

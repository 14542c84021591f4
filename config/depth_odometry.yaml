# Depth odometry (private params of depth_odometry_node; robot.launch odometry:=depth). Each camera frame's band
# scan is matched against a local map of the last few metres, the track commands predicting the motion.
# Metres, seconds; the track width, camera pose and robot height come from the URDF.
local_map_radius: 3.0     # m from where the local map began before a new one starts (from its newest scans)
reseed_scans: 8           # scans a new local map starts from
lost_after: 5             # frames in a row without a match before "lost" (then matched wide against the local map)
recovery_linear_window: 0.5       # m each way: lost frames are matched this wide against the kept local map
recovery_angular_window_deg: 25.0 # each way
recovery_min_score: 0.5           # a wide match must score this (the normal min_score is 0.35)
recovery_frames: 90               # lost frames matched wide before a new local map starts where it is (also once the
                                  # commands carried it further than the linear window)
max_frame_gap: 1.0        # s: a longer gap between frames is coasted on the commands
command_timeout: 0.5      # s: an older track command counts as zero (the firmware stops the tracks)
motor_topic: robot/motor  # <motor_topic>/{left,right}/speed (std_msgs/Float32, m/s): the commanded track speeds
matched_sigma_xy: 0.004   # m per frame along a direction the scan pins down (odom's covariance)
matched_sigma_yaw: 0.002  # rad per frame when matched
coast_sigma_fraction: 0.1 # of the commanded motion per frame along what is not pinned
degenerate_below: 0.05    # scan-shape eigenvalue (0..0.5) under which a direction counts as not pinned
blind_holds_position: true  # a frame with no valid point (camera against a wall): the commands' turn is coasted, not their drive
blind_turn_time: 1.0        # s: and the turn only this long from the first blind frame in a row, then the pose holds
motion:                   # how the tracks move the base: calibrate on the robot (the simulator's values here)
  turn_slip: 1.25         # yaw rate = (vr - vl) (1 - longitudinal_slip) / (track_width * turn_slip), as the simulator
  longitudinal_slip: 0.03 # fraction of track speed lost to the ground
  max_track_accel: 2.0    # m/s^2: the tracks reach a new command this fast
# The local map: as the mapper's, with hits mapped as far as they are matched, and each bearing's obstacle recentred.
max_range: 6.0
recentre_sigmas: 2.5
matcher:                  # wider than the mapper's: the commands predict less well than wheels
  linear_window: 0.10
  angular_window_deg: 4.0

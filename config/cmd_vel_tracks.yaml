# cmd_vel -> track speeds (private params of cmd_vel_tracks_node), for a robot whose firmware drives the tracks.
max_track_speed: 0.5   # m/s per track: both scale down together above it (the firmware's full duty is 0.5 m/s)
timeout: 0.5           # s: an older cmd_vel commands zero once, then nothing is sent (the firmware stops too)
rate_hz: 20.0          # the last fresh cmd_vel is repeated at this rate (the firmware's speed timeout is 200 ms)

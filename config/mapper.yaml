# RGB-D band mapper (private params of mapper_node). Metres, degrees where named _deg, log-odds.
resolution: 0.01            # m per cell
floor_clearance: 0.05       # points lower than this above the floor are floor (free space)
robot_height: 0.40          # used only without robot_description; the URDF's height wins
min_range: 0.3              # nearer points (horizontal) are the robot or noise
max_range: 4.0              # hits farther are not marked; clearing stops here
bearing_step_deg: 0.1       # angular bins of the band scan
log_odds_hit: 0.85
log_odds_miss: -0.4
log_odds_min: -2.0          # clamps: moved objects and noise fade
log_odds_max: 3.5
occupied_threshold: 0.65    # exported as 100 above, 0 below free_threshold, scaled between
free_threshold: 0.35
clear_along_floor: true     # the floor seen out to r clears that bearing out to r
range_noise_base: 0.0012    # sensor depth noise model sigma(r) = base + quadratic (r - 0.4)^2
range_noise_quadratic: 0.0019
recentre_sigmas: 0.0        # > 0: each bearing's obstacle averaged again within this many sigma either side (see mapper_settings.h)
matcher:                    # drift correction: scan-to-map matching, publishes map -> odom
  enabled: true
  linear_window: 0.08       # m each way around odometry
  angular_window_deg: 2.0
  angular_step_deg: 0.1
  sigma: 0.015              # m
  min_score: 0.35
  min_points: 30
  max_points: 400
  prior_weight: 0.05
  ambiguity: 0.02           # m: a direction whose near-best candidates spread more is left to odometry
  min_map_cells: 50
  max_range: 6.0            # m: scan points matched (mapping stops at max_range)
  search_block: 16          # cells: branch and bound over blocks of translations, then 1/4 of them ... (1: score every candidate)
loop_closure:               # submaps + pose graph: a loop found by matching a new scan against an old submap
  enabled: false            # true: the map is drawn again from every kept scan after each loop (~1 ms a scan)
  node_spacing: 0.25        # m of travel between kept scans (pose-graph nodes)
  node_turn_deg: 10.0       # or this much turning
  submap_nodes: 20          # kept scans per submap
  skip_recent_submaps: 2    # the newest submaps are not searched (the live matching covers them)
  search_radius: 5.0        # m: submaps starting this near the scan's estimate are searched (the nearest one)
  min_loop_score: 0.55      # mean point score a loop's match must reach, pinned in both directions
  matcher:                  # the wide search: branch and bound, every point counted (a shift cannot gain by
    linear_window: 0.6      #   moving points onto the submap)
    angular_window_deg: 8.0
    angular_step_deg: 0.2
    prior_weight: 0.01
    min_score: 0.5
    min_map_cells: 200
    min_points: 80
# node
publish_rate: 1.0           # Hz (wall clock), when changed: the changed tiles on map_updates
publish_updates: true       # false: the whole map every time instead (readers that ignore map_updates)
full_map_period: 120.0      # s: the whole map on map (and map_metadata) at least this often; every new reader gets it at once
update_tile: 16             # cells: map_updates carry the changed tiles of this side
updates_per_publish: 8      # at most this many map_updates messages a publish (nearby tiles merged): a reader's queue holds them
min_resize_period: 30.0     # s (wall): the published grid takes a new size at most this often (beyond it waits), or when the camera comes within half of map_growth_tiles of its edge
map_growth_tiles: 4         # tiles (2.56 m at 1 cm): the published grid grows this far past what was mapped, so seldom
tf_rate: 20.0               # Hz, map -> odom
transform_tolerance: 0.1    # s the map -> odom stamp is post-dated
tf_timeout: 0.2             # s to wait for odom -> sensor at a cloud's stamp (the TF policy: docs/architecture.md)
tf_max_age: 1.0             # s: older clouds are skipped
tf_future_tolerance: 0.05   # s: clouds stamped later than now by more are skipped
initial_pose: [0.0, 0.0, 0.0]  # map -> odom at start: where odom starts in the map (x, y, yaw rad)
initial_map: ""             # a map_server yaml to start from
autosave_path: ""           # base path (no extension): the map, objects and map -> odom saved there when changed ("": off)
autosave_period: 30.0       # s (wall)
cloud_timeout: 2.0          # s (wall) without a cloud: "no cloud" (a frozen camera) on /diagnostics
resume: false               # start from what autosave_path holds (a restarted mapper goes on where it stopped)
publish_band_scan: true
publish_point_map: false    # also a voxel-downsampled 3D point map on point_map
point_map_voxel: 0.05       # m
point_map_stride: 4         # every n-th point of a cloud
tf_fallback_latest: false   # no transform at the cloud's stamp: use the latest one instead of skipping

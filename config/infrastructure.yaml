# The infrastructure cameras' obstacles (private params of obstacle_node and static_map_update_node).
# Metres, seconds, pixels; the map frame.
cameras: []                 # names under camera_namespace; empty: every <camera_namespace>/*/detections topic
camera_namespace: /cameras
map_frame: map
rate_hz: 5.0                # triangulation and tracking cycles (0.05 ms per object)
max_detection_age: 1.0      # s: older detections of a camera are not used
tf_timeout: 0.05            # s to wait for a camera's pose at its detections' stamp
# association and triangulation
max_ray_distance: 0.3       # m: one object's centre rays in two cameras pass this near
min_score: 0.5
max_box_size: 4.0           # m: a larger side is a bad fit, refused
single_camera: true         # one camera: the floor fallback (flagged); false: ignored
outlier_px: 8.0             # a camera whose rms reprojection error stays above is dropped
floor_z: 0.0
floor_snap: 0.1
# tracking: the map takes a change when an object moved more than distance_threshold and stayed time_threshold
distance_threshold: 0.5
time_threshold: 60.0
settle_tolerance: 0.2
match_distance: 3.0
# the static map's edits
clear_margin: 0.1           # m around the old footprint (estimate and mapping error); walls there stay
max_side: 4.0               # m: a longer footprint side is refused
occupied_threshold: 50

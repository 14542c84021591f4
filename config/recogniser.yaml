# Depth-only VFH recogniser (private params of the recogniser node). Metres, camera optical frame.
# The thesis' values are noted where these differ; docs/architecture.md says why.
z_min: 0.35                 # pass-through on depth (thesis: same)
z_max: 3.2
downsample: stride          # stride: every pixel_stride-th pixel of the organised cloud | voxel: VoxelGrid
pixel_stride: 5             # 640x480 -> 128x96 samples: 7 mm apart at 0.75 m, 2.3 cm at 2.4 m
leaf_size: 0.01             # m, voxel only
plane_distance: 0.015       # thesis 0.06: at 6 cm the table plane swallowed the mug's lower part (264 -> 65 points)
plane_iterations: 60        # thesis: same
keep_fraction: 0.3          # remove planes until this share remains (thesis: same)
min_plane_points: 500       # smaller planar sets are left to clustering (an object's flat side)
min_plane_size: 0.3         # m: a plane narrower than this both ways is an object's top or side, and one that
min_wall_size: 0.5          # is not level (normal over 35 deg from the camera's up) must also be this long.
                            # Such sets go back to clustering. (The thesis' keep-30 % rule alone cut a bin in
                            # two, its front strip looking planar, and ate a crate's front face.)
cluster_tolerance: 0.04     # thesis: same. At 3 cm the last column of samples on a 0.34 m bin's silhouette (1.2 m
                            # away, 1 cm apart, 2.9 cm deeper than the next) split off; at 2 cm a grazing crate side fell apart
min_cluster_points: 40      # thesis: same
max_cluster_points: 8000    # thesis 600: with its 1 cm leaf that dropped a 684-point carton. The count of an
                            # object grows with 1/(stride * depth)^2: a 0.34 m bin at 0.65 m is ~4000 samples
                            # at stride 5; 8000 is two thirds of the whole 128x96 sampled frame
max_object_size: 0.6        # m: longer clusters are furniture or walls: not described (saves their normals)
normal_radius: 0.03         # thesis 0.05: on 7-10 mm samples, 5 cm smooths a mug's rim and handle away
# belief filter (map frame)
belief_rise: 0.35
belief_decay: 0.1
same_place: 0.25            # m
position_gain: 0.3
forget_below: 0.02
# node
min_period: 0.5             # s between recognised frames: the node subscribes for one cloud each time (a
                            # 640x480 cloud is ~10 MB: receiving all 15 a second would cost a core)
motion_threshold: 0.02      # m/s: recognition pauses while either track command exceeds this
motion_timeout: 0.5         # s: no track command for this long counts as standing
high_belief: 0.5            # places at or above this belief are drawn green, below red

# Map merger (private params of map_merge_node). Metres, radians, Hz; "cells" are grid cells.
map_topic_pattern: /<robot>/map   # robots are found at run time: every OccupancyGrid topic matching this
world_frame: map                  # frame of the merged /map; TF world_frame -> <robot>/map per merged robot
reference_robot: ""               # its map frame is the world frame ("" = the first robot found)
known_init_poses: false           # true: place maps by initial_poses/<robot> instead of estimating
# initial_poses:                  # with known_init_poses: each robot's map frame in the world frame
#   robot1: [0.0, 0.0, 0.0]       # [x m, y m, yaw rad]
discovery_rate: 0.5               # Hz: look for robots joining and leaving
estimation_rate: 0.5              # Hz: estimate the transforms again (unknown poses)
merging_rate: 1.0                 # Hz: compose and publish /map
tf_rate: 10.0                     # Hz
# the algorithm
resolution: 0.0                   # m of /map; 0 = the reference robot's; other resolutions are resampled
estimation_resolution: 0.025      # m: finer maps (the mapper's 1 cm) are matched on a max-pooled copy (2 cm)
composition: max                  # mean | median | max (max: any robot's wall stays a wall)
orb_features: 3000
orb_levels: 4
match_ratio: 0.8                  # Lowe's ratio test
ransac_threshold: 2.0             # cells
ransac_iterations: 5000
max_scale_error: 0.03             # a similarity fit further from scale 1 is a wrong match
max_scale_estimate: 0.0           # > 0: maps of uncertain resolution: a scale within 1 +- this is estimated
confidence_threshold: 1.0         # inliers / (8 + 0.3 matches)
weak_confidence: 0.5              # down to this only when the walls agree as well as weak_max_conflict
weak_max_conflict: 0.1
min_inliers: 12
max_conflict: 0.3                 # share of walls landing in the other map's open space
conflict_margin: 0.15             # m a wall may be off and still agree
evidence_range: 1.0               # m: a wall in the other map's open space conflicts only this near that map's walls (<= 0: anywhere)
min_overlap_walls: 50             # cells
search: true                      # a pair ORB cannot place: the correlative search (wall spectra + correlation)
search_cell: 0.2                  # m: its coarse cell
search_hypotheses: 8
min_hit_share: 0.8                # a searched placement: walls on walls both ways, at most weak_max_conflict in
surface_cells: 2                  # open space, 4x min_overlap_walls and min_overlap_share of one map's walls;
min_overlap_share: 0.25           # refused when another place agrees over half as much (ambiguous)
changed_min_hit_share: 0.7        # or, maps of a changed building (another run or sensor): this share both ways, at most
min_distinctness: 1.5             # max_conflict, and net agreement this many times any other place's with half its overlap
changed_building: true            # false: the changed-building rule places nothing
changed_overlap_factor: 1.0       # the changed-building rule needs this many times the strict rule's overlap
strict_overlap_factor: 1.0        # and the strict rule this many times 4 x min_overlap_walls
strict_first_placement: true      # a pair not both placed before (a first placement is kept): the changed-building
first_placement_overlap: 0.0      # rule places it only with this many times its overlap (0: not at all; at 2, 1 of 4
                                  # quick runs placed robot2 2.3 m / 17.5 deg off, and merge_unknown.test, with the hold
                                  # below, turned round)
first_placement_strict_overlap: 1.0  # and the strict rule only with this many times its overlap (1: as any pair; at
                                  # 1.5 quick run q19h placed nothing wrongly, and robot2 not at all)
first_placement_evidence_range: 1.0  # m: a first placement online: walls in the other map's open space conflict this
                                  # near its walls (<= 0: anywhere; 0 with the hold below stopped the turned-round
                                  # placements in replays, but merge_unknown.test then never placed robot2: off)
confirm_first_placement: false     # a first placement is taken only when found again at the same place once its
confirm_growth: 0.5               # overlap grew by this share, in confirm_finds estimates in a row on maps whose walls
confirm_finds: 3                  # changed by at most confirm_still_share between them, or when neither map changed,
confirm_still_share: 0.01         # within confirm_tolerance (m)
confirm_tolerance: 0.3
confirm_tolerance_angle: 0.0524   # and this (rad, 3 deg) of where it was first found
min_wall_across: 1.5              # m of agreeing wall across the weakest direction, both ways
keep_placements: true             # a placement stays unless the walls contradict it: a pair that would move two
kept_tolerance: 1.0               # kept maps more than this (m) or kept_tolerance_angle (rad, 5 deg) from each
kept_tolerance_angle: 0.0873      # other is refused
occupied_threshold: 50
crop_padding: 32                  # cells of unknown kept round each map's known area

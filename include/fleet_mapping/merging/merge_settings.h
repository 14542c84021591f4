#pragma once
// Settings of the map merger, with defaults and validation. Cells are grid cells at the common resolution.
#include <string>

namespace fleet_mapping {
namespace merging {

struct MergeSettings {
  double resolution = 0.0;            // m of the merged grid; 0: the first grid's. Others are resampled.
  double estimation_resolution = 0.025;  // m: finer grids are matched on a max-pooled copy (composed at full)
  int crop_padding = 32;              // cells of unknown kept round the known area (ORB ignores a 31-cell border)
  int orb_features = 3000;            // per grid
  int orb_levels = 4;                 // pyramid levels (grids share one scale: few are needed)
  double match_ratio = 0.8;           // Lowe's ratio test on Hamming distances
  double ransac_threshold = 2.0;      // cells: a match further off the transform is an outlier
  int ransac_iterations = 5000;
  double max_scale_error = 0.03;      // |scale - 1| of the similarity fit above which a pair is refused
  double max_scale_estimate = 0.0;    // > 0: grids of uncertain resolution (images without a yaml): a fit's scale
                                      // within 1 +- this is estimated (the grid placed at that scale), else refused
  double confidence_threshold = 1.0;  // inliers / (8 + 0.3 * matches), as m-explore's map_merge
  double weak_confidence = 0.5;       // below the threshold down to this, a pair is kept only when the walls
  double weak_max_conflict = 0.1;     // confirm it this well (and 4x min_overlap_walls overlap)
  int min_inliers = 12;
  double max_conflict = 0.3;          // share of one grid's walls landing in the other's open space
  double conflict_margin = 0.15;      // m (at least one cell) a wall may be off and still agree: maps of two runs bend
  double evidence_range = 1.0;        // m: a wall in the other grid's open space conflicts only this near that grid's
                                      // own walls (open space far from all walls is often filled in: fr079's
                                      // freeform crops are white outside what was mapped); <= 0: anywhere
  int min_overlap_walls = 50;         // wall cells in the overlap needed to confirm a merge
  bool search = true;                 // a pair ORB cannot place: the correlative search's hypotheses (see searchPair)
  double search_cell = 0.2;           // m: its coarse cell (larger on big grids: at most 256 cells a side)
  int search_hypotheses = 8;
  double min_hit_share = 0.8;         // a searched placement: this share of each grid's walls on the other's, both
                                      // ways, at most weak_max_conflict in open space, 4x min_overlap_walls overlap
  double changed_min_hit_share = 0.7;  // or, maps of a changed building (another run or sensor: furniture moved, a
                                       // door shut), this share both ways, at most max_conflict in open space, and
  double min_distinctness = 1.5;       // standing out: its net agreement (walls on walls less walls in open space,
                                       // the weaker way) this many times that of every other place
  bool changed_building = true;        // false: the changed-building rule places nothing
  double changed_overlap_factor = 1.0; // it needs this many times the strict rule's overlap
  double strict_overlap_factor = 1.0;  // and the strict rule this many times 4 x min_overlap_walls
  int surface_cells = 2;              // there walls are cells this near a free cell (a filled-in solid is no wall)
  double min_overlap_share = 0.25;    // and of one grid's walls at least this share in the overlap
  double min_wall_across = 1.5;       // m of agreeing wall across the weakest direction, both ways (a straight
                                      // corridor or one room corner pins nothing down: small early maps fit anywhere)
  bool strict_first_placement = true;  // online (grids with ids): a pair not both placed before (a placement is kept,
  double first_placement_overlap = 0.0;  // hard to undo) is placed by the changed-building rule only with this many
                                         // times its overlap (0: not at all): the quick demo's robot2 was placed 7 m
                                         // off by it from small early maps (201 walls, the least it takes is 200),
                                         // and at 2x 2.3 m / 17.5 deg off (522 walls) in 1 of 4 quick runs; with the
                                         // hold and the evidence below, 5 quick runs' maps replayed at 2x placed
                                         // robot2 in 5 (off: 1), none turned round, but merge_unknown.test on a fresh
                                         // clone placed it turned round at 159.5 s (confidence 0.77, 23 % conflict)
  double first_placement_strict_overlap = 1.0;  // and by the strict rule with this many times its overlap (1: as
                                                // any pair): quick runs q19f and q19g placed robot2 turned 90 deg at
                                                // 31.9 s from 224 and 204 walls (200 the least)
  double first_placement_evidence_range = 1.0;  // m: and its walls in the other grid's open space conflict this near
                                         // that grid's walls (<= 0: anywhere; evidence_range otherwise): a robot's map
                                         // is evidence wherever it saw free space (the office's partition and door,
                                         // seen from both rooms, fit turned round until robot2's east wall lands on
                                         // room 1's open floor 2 m from robot1's walls; 0 and the hold below
                                         // stopped that in replays, but on a fresh clone merge_unknown.test then
                                         // never placed robot2: both off by default)
  bool confirm_first_placement = false;  // online: a first placement is taken only when found again at the same place
  double confirm_growth = 0.5;          // once its overlap grew by this share, in confirm_finds estimates in a row
  int confirm_finds = 3;                // on maps whose walls changed by at most confirm_still_share between them,
  double confirm_still_share = 0.01;    // or on grids that stopped changing (no more evidence is coming),
  double confirm_tolerance = 0.3;       // within this (m)
  double confirm_tolerance_angle = 0.0524;  // and this (rad, 3 deg) of where it was first found
  bool keep_placements = true;        // online (grids with ids): a placement stays unless the walls contradict it; a
  double kept_tolerance = 1.0;        // pair that would move two kept grids more than this (m) or
  double kept_tolerance_angle = 0.0873;  // this (rad, 5 deg) from each other is refused
  int occupied_threshold = 50;        // cells at or above are walls (0..100)
  std::string composition = "mean";   // mean | median | max: how cells of several grids combine

  void validate() const;  // throws SettingsError naming the field
};

}  // namespace merging
}  // namespace fleet_mapping

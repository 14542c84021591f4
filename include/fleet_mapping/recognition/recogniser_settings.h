#pragma once
// Settings of the depth-only recogniser, with defaults and validation. Metres, camera optical frame (z ahead).
// The thesis' values are noted where ours differ; docs/architecture.md says why.
#include <string>

namespace fleet_mapping {
namespace recognition {

struct SegmentationSettings {
  double z_min = 0.35, z_max = 3.2;    // pass-through on depth (thesis: same)
  std::string downsample = "stride";   // stride: every pixel_stride-th pixel of an organised cloud (voxel when not
  int pixel_stride = 5;                //   organised); voxel: PCL's VoxelGrid at leaf_size
  double leaf_size = 0.01;             // m (voxel)
  double plane_distance = 0.015;       // m to count as on a plane (thesis 0.06: it ate the mug's lower half)
  int plane_iterations = 60;           // RANSAC iterations per plane (thesis: same)
  double keep_fraction = 0.3;          // planes are removed until this share of the points remains (thesis: same)
  int min_plane_points = 500;          // a smaller "plane" is left alone (it is likely an object's side)
  double min_plane_size = 0.3;         // m: a plane narrower than this both ways is an object's top or side;
  double min_wall_size = 0.5;          //   one not level (a wall) must also be this long
  double cluster_tolerance = 0.04;     // m between neighbours of one cluster (thesis: same)
  int min_cluster_points = 40;         // (thesis: same)
  int max_cluster_points = 8000;       // (thesis 600 at its leaf size: dropped a 684-point carton)
  void validate() const;
};

struct DescriptorSettings {
  double normal_radius = 0.03;   // m (thesis 0.05: on 1 cm samples that smooths a mug's rim away)
  double max_object_size = 0.6;  // m: a cluster longer than this is furniture or wall, not described
  void validate() const;
};

}  // namespace recognition
}  // namespace fleet_mapping

#include "fleet_mapping/recognition/recogniser_settings.h"

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace recognition {

void SegmentationSettings::validate() const {
  require(z_min >= 0.0 && z_max > z_min, "z_min/z_max", "must be 0 <= z_min < z_max (m)");
  require(downsample == "stride" || downsample == "voxel", "downsample", "must be stride or voxel, not '" + downsample + "'");
  require(pixel_stride >= 1, "pixel_stride", "must be >= 1");
  require(leaf_size > 0.0, "leaf_size", "must be > 0 m");
  require(plane_distance > 0.0, "plane_distance", "must be > 0 m");
  require(plane_iterations >= 1, "plane_iterations", "must be >= 1");
  require(keep_fraction > 0.0 && keep_fraction <= 1.0, "keep_fraction", "must be in (0, 1]");
  require(min_plane_points >= 3, "min_plane_points", "must be >= 3");
  require(min_plane_size >= 0.0 && min_wall_size >= 0.0, "min_plane_size/min_wall_size", "must be >= 0 m");
  require(cluster_tolerance > 0.0, "cluster_tolerance", "must be > 0 m");
  require(min_cluster_points >= 1 && max_cluster_points >= min_cluster_points, "min_cluster_points/max_cluster_points",
          "must be 1 <= min <= max");
}

void DescriptorSettings::validate() const {
  require(normal_radius > 0.0, "normal_radius", "must be > 0 m");
  require(max_object_size > 0.0, "max_object_size", "must be > 0 m");
}

}  // namespace recognition
}  // namespace fleet_mapping

#include "fleet_mapping/recognition/recogniser_params.h"

namespace fleet_mapping {
namespace recognition {

SegmentationSettings readSegmentationSettings(const ParamSource& p) {
  SegmentationSettings s;
  p.read("z_min", s.z_min);
  p.read("z_max", s.z_max);
  p.read("downsample", s.downsample);
  p.read("pixel_stride", s.pixel_stride);
  p.read("leaf_size", s.leaf_size);
  p.read("plane_distance", s.plane_distance);
  p.read("plane_iterations", s.plane_iterations);
  p.read("keep_fraction", s.keep_fraction);
  p.read("min_plane_points", s.min_plane_points);
  p.read("min_plane_size", s.min_plane_size);
  p.read("min_wall_size", s.min_wall_size);
  p.read("cluster_tolerance", s.cluster_tolerance);
  p.read("min_cluster_points", s.min_cluster_points);
  p.read("max_cluster_points", s.max_cluster_points);
  s.validate();
  return s;
}

DescriptorSettings readDescriptorSettings(const ParamSource& p) {
  DescriptorSettings s;
  p.read("normal_radius", s.normal_radius);
  p.read("max_object_size", s.max_object_size);
  s.validate();
  return s;
}

BeliefSettings readBeliefSettings(const ParamSource& p) {
  BeliefSettings s;
  p.read("belief_rise", s.rise);
  p.read("belief_decay", s.decay);
  p.read("same_place", s.same_place);
  p.read("position_gain", s.position_gain);
  p.read("forget_below", s.forget_below);
  s.validate();
  return s;
}

}  // namespace recognition
}  // namespace fleet_mapping

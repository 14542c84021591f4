#pragma once
// Which detections in different cameras are one object: the same class, and centre rays that pass within
// max_ray_distance of each other in front of both cameras. Pairs are joined nearest first, a group holding at
// most one detection per camera; a detection no other camera matches stays a group of its own (one camera: the
// floor fallback).
#include <string>
#include <vector>

#include "fleet_mapping/infrastructure/camera_model.h"

namespace fleet_mapping {
namespace infrastructure {

struct Detection {
  int camera = 0;  // index into the cameras
  std::string label;
  Ray centre;      // through keypoint 0
};

// Shortest distance between two rays (points at or ahead of each origin).
double rayDistance(const Ray& a, const Ray& b);
// Groups of indices into detections.
std::vector<std::vector<int>> associate(const std::vector<Detection>& detections, double max_ray_distance);

}  // namespace infrastructure
}  // namespace fleet_mapping

#pragma once
// One frame through the whole recogniser: segmentation, a VFH signature per cluster, the nearest recorded
// view. Detections are in the cloud's (camera) frame; unknown clusters are kept too, for the record UX.
#include <string>
#include <vector>

#include "fleet_mapping/recognition/segmentation.h"
#include "fleet_mapping/recognition/signature_library.h"

namespace fleet_mapping {
namespace recognition {

struct Detection {
  Match match;                                          // object, distance, confidence, known
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();   // camera frame, metres
  Eigen::Vector3f extent = Eigen::Vector3f::Zero();     // axis-aligned size in the camera frame
  std::vector<Eigen::Vector3f> points;                  // the cluster
  Signature vfh{};
};

struct FrameResult {
  std::vector<Detection> detections;  // one per cluster with a signature, largest cluster first
  StageTimes times;
  double describe_ms = 0, normals_ms = 0, vfh_ms = 0, match_ms = 0, total_ms = 0;  // describe = normals + vfh + copies
  std::string status;  // segmentation status, or "no signatures recorded" when the library is empty
};

// Where the object stands (camera frame): the camera sees only its near side, so the cluster's centroid is
// moved away from the camera, level, by pi/8 of the cluster's width: exact for an upright cylinder's visible
// half, within a tenth of the width for a box seen face on.
Eigen::Vector3d objectCentre(const Detection& d);

FrameResult recogniseFrame(const Cloud& cloud, const SegmentationSettings& seg, const DescriptorSettings& desc,
                           const SignatureLibrary& library);

}  // namespace recognition
}  // namespace fleet_mapping

#include "fleet_mapping/recognition/recogniser.h"

#include <cmath>

#include "fleet_mapping/common/stopwatch.h"

namespace fleet_mapping {
namespace recognition {

Eigen::Vector3d objectCentre(const Detection& d) {
  // Optical frame: z ahead, x right, y down; "level" is the x-z plane for a level camera.
  const Eigen::Vector3d c = d.centroid.cast<double>();
  Eigen::Vector3d ahead(c.x(), 0.0, c.z());
  if (ahead.norm() < 1e-6) return c;
  ahead.normalize();
  const double width = d.extent.x();  // across the view
  return c + ahead * (M_PI / 8.0 * width);
}

FrameResult recogniseFrame(const Cloud& cloud, const SegmentationSettings& seg, const DescriptorSettings& desc,
                           const SignatureLibrary& library) {
  const auto t0 = SteadyClock::now();
  FrameResult out;
  Segmentation s = segment(cloud, seg);
  out.times = s.times;
  out.status = s.status;
  for (auto& cluster : s.clusters) {
    const Eigen::Vector3f extent = extentOf(cluster);
    if (extent.maxCoeff() > desc.max_object_size) continue;  // furniture or wall
    auto t1 = SteadyClock::now();
    const Description d = describe(cluster, desc);
    out.describe_ms += msSince(t1), out.normals_ms += d.normals_ms, out.vfh_ms += d.vfh_ms;
    if (!d.ok) continue;
    Detection det;
    t1 = SteadyClock::now();
    det.match = library.match(d.vfh, extent.norm());
    out.match_ms += msSince(t1);
    for (const auto& p : cluster) det.centroid += p;
    det.centroid /= static_cast<float>(cluster.size());
    det.extent = extent;
    det.vfh = d.vfh;
    det.points = std::move(cluster);
    out.detections.push_back(std::move(det));
  }
  if (library.views().empty() && out.status == "ok") out.status = "no signatures recorded";
  out.total_ms = msSince(t0);
  return out;
}

}  // namespace recognition
}  // namespace fleet_mapping

#include "fleet_mapping/eval/vfh_views.h"

#include <filesystem>

#include "fleet_mapping/io/pcd_file.h"

namespace fleet_mapping {
namespace eval {

std::vector<recognition::View> loadVfhViews(const std::string& dir, std::vector<std::string>* problems) {
  std::vector<recognition::View> views;
  std::error_code ec;
  for (const auto& o : std::filesystem::directory_iterator(dir, ec))
    for (const auto& f : std::filesystem::directory_iterator(o.path(), ec)) {
      io::XyzCloud c;
      std::string why;
      if (io::loadPcdXyz(f.path().string(), c, why)) {
        const recognition::Description d = recognition::describe(c.points, {});
        if (d.ok) {
          Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
          for (const auto& p : c.points)
            if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
          views.push_back({o.path().filename().string(), f.path().string(), d.vfh, (hi - lo).norm()});
          continue;
        }
        why = d.why;
      }
      if (problems) problems->push_back(f.path().string() + ": " + why);
    }
  return views;
}

}  // namespace eval
}  // namespace fleet_mapping

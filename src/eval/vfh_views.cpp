#include "fleet_mapping/eval/vfh_views.h"

#include <filesystem>

#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/recognition/segmentation.h"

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
          views.push_back({o.path().filename().string(), f.path().string(), d.vfh, recognition::extentOf(c.points).norm()});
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

#pragma once
// The real VFH views of ../shared/data/pcd/vfh_views (one folder per object, one PCD per view), described
// with the recogniser's own signature: for the evaluation and the benchmark.
#include <string>
#include <vector>

#include "fleet_mapping/recognition/signature_library.h"

namespace fleet_mapping {
namespace eval {

// Every readable view under dir; unreadable or undescribable files go to problems (path: why).
std::vector<recognition::View> loadVfhViews(const std::string& dir, std::vector<std::string>* problems = nullptr);

}  // namespace eval
}  // namespace fleet_mapping

// libFuzzer target: a robot description (URDF text). parseRobotModel must give a model with a finite
// footprint, height and track width, or throw RobotModelError: nothing else.
#include <cmath>
#include <cstdlib>

#include "fleet_mapping/robot/robot_model.h"

namespace fr = fleet_mapping::robot;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const fr::RobotModel m = fr::parseRobotModel(std::string(reinterpret_cast<const char*>(data), size));
    if (m.footprint.size() < 3 || !std::isfinite(m.height) || !(m.track_width > 0.0) || !std::isfinite(m.track_width)) std::abort();
    for (const auto& p : m.footprint)
      if (!p.allFinite()) std::abort();
  } catch (const fr::RobotModelError&) {
  }
  return 0;
}

#pragma once
// Notices a stalled robot: it has been told to move for `window` seconds but has neither moved nor turned
// (tracks pushing against something the camera never saw, e.g. inside its 0.4 m blind range).
#include <deque>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace planning {

struct StallSettings {
  double window = 2.0;        // s of commanded motion looked back over (0: never stalls)
  double min_travel = 0.03;   // m: less translation than this over the window is a stall...
  double min_turn = 0.1;      // rad: ...when it also turned less than this
  void validate() const;
};

class StallMonitor {
 public:
  explicit StallMonitor(const StallSettings& s) : s_(s) {}
  // One sample: time (s), pose, and whether the robot was being told to move.
  void add(double t, const Pose2D& pose, bool commanded);
  bool stalled() const { return stalled_; }
  void reset() { samples_.clear(), stalled_ = false; }

 private:
  struct Sample {
    double t;
    Pose2D pose;
  };
  StallSettings s_;
  std::deque<Sample> samples_;  // the commanded stretch, oldest first, trimmed to the window
  bool stalled_ = false;
};

}  // namespace planning
}  // namespace fleet_mapping

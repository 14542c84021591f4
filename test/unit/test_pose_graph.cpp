// The pose graph: a drifted loop closed by one loop constraint, and bad edges refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/mapping/pose_graph.h"

namespace fm = fleet_mapping;
namespace fmap = fleet_mapping::mapping;

namespace {

// A 5 m x 5 m square walked in 0.5 m steps (40 poses, back at the start), its odometry turning 1 % too far at
// each corner and drifting 0.2 deg a step: the graph's initial poses, the true ones and the steps.
struct Loop {
  std::vector<fm::Pose2D> truth, drifted, steps;
};

Loop squareLoop() {
  Loop l;
  fm::Pose2D t{0, 0, 0.3}, d{0, 0, 0.3};  // not along the axes: every term of the residual counts
  for (int k = 0; k < 40; ++k) {
    l.truth.push_back(t), l.drifted.push_back(d);
    const bool corner = k % 10 == 9;
    const fm::Pose2D step{0.5, 0.0, corner ? M_PI / 2 : 0.0};
    const fm::Pose2D measured{0.5, 0.0, step.yaw * 1.01 + 0.2 * M_PI / 180.0};
    l.steps.push_back(measured);
    t = fm::compose(t, step), d = fm::compose(d, measured);
  }
  return l;
}

fmap::PoseGraph graphOf(const Loop& l) {
  fmap::PoseGraph g;
  for (const auto& p : l.drifted) g.addPose(p);
  for (size_t k = 0; k + 1 < l.drifted.size(); ++k) g.addEdge({k, k + 1, l.steps[k], 0.05, 0.02, false});
  return g;
}

double worstError(const std::vector<fm::Pose2D>& a, const std::vector<fm::Pose2D>& b) {
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::hypot(a[k].x - b[k].x, a[k].y - b[k].y));
  return worst;
}

}  // namespace

TEST(PoseGraph, OneLoopConstraintClosesADriftedSquare) {
  const Loop l = squareLoop();
  fmap::PoseGraph g = graphOf(l);
  // The last pose seen again from the first: it is the step before the start.
  g.addEdge({0, 39, fm::inverse(fm::Pose2D{0.5, 0.0, M_PI / 2}), 0.02, 0.01, true});
  const double before = worstError(l.drifted, l.truth);
  const fmap::PoseGraphReport r = g.optimise();
  const double after = worstError(g.poses(), l.truth);
  std::printf("square loop: worst pose error %.3f m drifted, %.3f m optimised (%d iterations)\n", before, after, r.iterations);
  EXPECT_TRUE(r.converged) << r.why;
  EXPECT_GT(before, 0.5);
  EXPECT_LT(after, 0.1);
  const fm::Pose2D end = fm::compose(g.poses()[39], fm::Pose2D{0.5, 0.0, M_PI / 2});
  EXPECT_LT(std::hypot(end.x, end.y), 0.05) << "the loop's ends meet";
  EXPECT_NEAR(g.poses()[0].x, 0.0, 1e-12) << "the first pose is the graph's frame";
}

TEST(PoseGraph, BadEdgesAreRefused) {
  fmap::PoseGraph g;
  g.addPose({});
  g.addPose({1, 0, 0});
  EXPECT_THROW(g.addEdge({0, 2, {}, 0.05, 0.02, false}), fm::SettingsError);
  EXPECT_THROW(g.addEdge({0, 0, {}, 0.05, 0.02, false}), fm::SettingsError);
  EXPECT_THROW(g.addEdge({0, 1, {}, 0.0, 0.02, false}), fm::SettingsError);
  EXPECT_THROW(g.addEdge({0, 1, {NAN, 0, 0}, 0.05, 0.02, false}), fm::SettingsError);
  EXPECT_EQ(g.optimise().why, "nothing to optimise");
}

// Loop closure against the simulator: round a 38 m ring corridor (config/worlds/loop.yaml) and 5 m on, the
// wheels drifting as config/sim.yaml says; where the loop closes the second pass's walls must lie on the first's.
#include <gtest/gtest.h>

#include <cstdio>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/mapping/loop_closure.h"
#include "fleet_mapping/sim/sim_params.h"
#include "helpers/sim_helpers.h"

namespace fe = fleet_mapping::eval;
namespace fs = fleet_mapping::sim;

TEST(LoopClosureInSim, WallsMeetWhereARingCorridorCloses) {
  fe::MappingRunOptions o;
  o.urdf_xml = fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf"));
  o.sim = fs::readSimSettings(fleet_mapping::YamlParamSource::fromFile(fm_test::sourcePath("config/sim.yaml")));
  o.waypoints = {{2.0, 0.75}, {13.25, 0.75}, {13.25, 7.25}, {0.75, 7.25}, {0.75, 0.75}, {7.0, 0.75}};
  o.frame_stride = 3;
  o.loop_closure = true;
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/loop.yaml"));
  const fe::MappingRunResult r = fe::runMappingInSim(world, o);
  const fe::WallError w = fe::wallErrorIn(r.mapper.occupancy(), r.truth, {1.0, -0.2}, {7.5, 1.6});
  std::printf("%zu nodes, %zu loops; walls at the loop %.3f m (p95 %.3f m) from the truth; final pose error %.3f m, "
              "raw odometry %.3f m; IoU %.3f\n", r.nodes, r.loops_closed, w.mean, w.p95, r.final_position_error,
              r.odom_position_error, r.accuracy.iou);
  for (const auto& kv : r.loop_searches) std::printf("  loop search: %s: %zu\n", kv.first.c_str(), kv.second);
  ASSERT_TRUE(r.reached_last_waypoint);
  ASSERT_GT(r.odom_position_error, 1.0) << "the wheels must drift for the loop to mean anything";
  EXPECT_GE(r.loops_closed, 1u);
  EXPECT_LE(w.mean, 0.05);
  EXPECT_LE(w.p95, 0.10);
  EXPECT_LE(r.final_position_error, 0.15);
}

TEST(LoopClosure, RefusesBadSettings) {
  fleet_mapping::mapping::LoopClosureSettings s;
  s.submap_nodes = 1;
  EXPECT_THROW(s.validate(), fleet_mapping::SettingsError);
  s = {};
  s.skip_recent_submaps = 0;
  EXPECT_THROW(s.validate(), fleet_mapping::SettingsError);
}

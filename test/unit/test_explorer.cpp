// The explorer's cycle (the core exploration_node runs): robots get different frontiers, a failed goal is replaced,
// a robot without a pose gives its goal to another, and a closed map is "explored" (an all-unknown one is not).
#include <gtest/gtest.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/exploration/explorer.h"
#include "fleet_mapping/exploration/fleet_explorer.h"

namespace fm = fleet_mapping;
namespace fe = fleet_mapping::exploration;

namespace {

// 10 m x 10 m at 5 cm, walls round it; free for x < 4 m, a wall at x = 4 m with a door at y in [door_y, door_y +
// door) (0 m: no door; 10 m: no wall), unknown beyond it.
fm::OccupancyGridData room(double door_y, double door) {
  fm::OccupancyGridData g;
  g.width = g.height = 200, g.resolution = 0.05;
  g.data.assign(g.cells(), -1);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const Eigen::Vector2d c = g.centreOf({x, y});
      const bool border = x < 2 || y < 2 || x >= 198 || y >= 198;
      const bool wall = c.x() >= 4.0 && c.x() < 4.1 && !(c.y() >= door_y && c.y() < door_y + door);
      int8_t& v = g.data[static_cast<size_t>(y) * 200 + x];
      if (border || wall) v = 100;
      else if (c.x() < 4.1) v = 0;
    }
  return g;
}

fe::ExplorerSettings wavefront() {
  fe::ExplorerSettings s;
  s.rrt = false;  // deterministic frontiers
  s.start_time = 0.0;
  return s;
}

}  // namespace

TEST(Explorer, RobotsGetDifferentFrontiersAndAFailedGoalIsReplaced) {
  const fm::OccupancyGridData g = room(0.0, 10.0);  // the whole line x = 4 m is frontier
  fe::Explorer e(wavefront(), 2);
  const auto& goals = e.update(g, {{{1.0, 2.0}, true}, {{1.0, 8.0}, true}}, 0.0);
  ASSERT_TRUE(goals[0].has_goal && goals[1].has_goal);
  EXPECT_TRUE(goals[0].changed && goals[1].changed);
  EXPECT_GT((goals[0].frontier - goals[1].frontier).norm(), 2.0);
  for (const fe::RobotGoal& goal : goals) {
    EXPECT_LE(goal.approach.x(), 4.1 - 0.45);  // stands in the known room (to x = 4.1 m), clear of the unknown
    EXPECT_LT(std::abs(goal.facing), 1.2);     // and looks towards x = 4 m
    EXPECT_EQ(goal.state, "exploring");
  }
  const Eigen::Vector2d failed = goals[0].frontier;
  e.goalDone(0, true, 1.0);  // its planner found no path
  EXPECT_FALSE(e.goals()[0].has_goal);
  e.update(g, {{{1.0, 2.0}, true}, {{1.0, 8.0}, true}}, 2.0);
  ASSERT_TRUE(e.goals()[0].has_goal);
  EXPECT_TRUE(e.goals()[0].changed);
  EXPECT_GT((e.goals()[0].frontier - failed).norm(), fe::AssignerSettings{}.blacklist_radius);
  EXPECT_EQ(e.goalsFailed(), 1u);
}

// A room seen through a 0.9 m door whose frame is still unseen: with unknown_clearance the robot is sent to a point
// on its own side (it could not get through yet), without it into the room.
TEST(Explorer, WithUnknownClearanceApproachPointsAreWhereTheRobotGetsThroughSeenSpace) {
  fm::OccupancyGridData g = room(4.55, 0.9);
  for (int y = 0; y < 200; ++y)
    for (int x = 80; x < 140; ++x) {
      const Eigen::Vector2d c = g.centreOf({x, y});
      int8_t& v = g.data[static_cast<size_t>(y) * 200 + x];
      if (c.x() >= 4.1 && c.y() > 3.0 && c.y() < 7.0) v = 0;                    // seen through the door
      else if (c.x() < 4.1 && std::abs(c.y() - 5.0) < 1.2 && v == 100) v = -1;  // its frame not seen yet
    }
  fe::ExplorerSettings s = wavefront();
  fe::Explorer anywhere(s, 1);
  anywhere.update(g, {{{1.0, 5.0}, true}}, 0.0);
  ASSERT_TRUE(anywhere.goals()[0].has_goal);
  EXPECT_GT(anywhere.goals()[0].approach.x(), 4.1) << "the room's far edge is approached from inside it";
  s.unknown_clearance = 0.5;
  fe::Explorer seen(s, 1);
  seen.update(g, {{{1.0, 5.0}, true}}, 0.0);
  ASSERT_TRUE(seen.goals()[0].has_goal);
  EXPECT_LT(seen.goals()[0].approach.x(), 4.0) << "sent through a door it cannot pass yet";
}

TEST(Explorer, ARobotWithoutAPoseGivesItsGoalToAnother) {
  const fm::OccupancyGridData g = room(4.4, 1.2);  // one door: one frontier
  fe::Explorer e(wavefront(), 2);
  e.update(g, {{{3.0, 5.0}, true}, {{1.0, 1.0}, true}}, 0.0);
  ASSERT_TRUE(e.goals()[0].has_goal);
  EXPECT_FALSE(e.goals()[1].has_goal) << "two robots sent to one door";
  EXPECT_EQ(e.goals()[1].state, "idle");
  const Eigen::Vector2d door = e.goals()[0].frontier;
  e.update(g, {{{3.0, 5.0}, false}, {{1.0, 1.0}, true}}, 1.0);  // robot 0's TF stopped
  EXPECT_FALSE(e.goals()[0].has_goal);
  EXPECT_EQ(e.goals()[0].state, "no pose");
  ASSERT_TRUE(e.goals()[1].has_goal);
  EXPECT_LT((e.goals()[1].frontier - door).norm(), 0.6);
  EXPECT_FALSE(e.explored());
}

TEST(Explorer, AClosedMapIsExploredAnAllUnknownOneIsNot) {
  fe::Explorer closed(wavefront(), 1);
  const fm::OccupancyGridData g = room(0.0, 0.0);  // wall with no door: nothing unknown reachable
  for (int i = 0; i < 3; ++i) closed.update(g, {{{1.0, 1.0}, true}}, i);
  EXPECT_TRUE(closed.explored());
  EXPECT_EQ(closed.goals()[0].state, "explored");
  fm::OccupancyGridData unknown = g;
  std::fill(unknown.data.begin(), unknown.data.end(), -1);
  fe::Explorer waiting(wavefront(), 1);
  for (int i = 0; i < 5; ++i) waiting.update(unknown, {{{1.0, 1.0}, true}}, i);
  EXPECT_FALSE(waiting.explored());
  EXPECT_FALSE(waiting.goals()[0].has_goal);
  fe::Explorer nobody(wavefront(), 1);  // every robot without a pose: nothing was reached
  for (int i = 0; i < 5; ++i) nobody.update(g, {{{1.0, 1.0}, false}}, i);
  EXPECT_FALSE(nobody.explored());
}

TEST(FleetExplorer, ARobotNotPlacedExploresItsOwnMapUntilPlaced) {
  const fm::OccupancyGridData merged = room(0.0, 10.0), own = room(4.4, 1.2);  // own: one door at y 4.4..5.6
  fe::FleetExplorer e(wavefront(), 2);
  std::vector<fe::FleetRobotInput> in(2);
  in[0].merged = {{1.0, 2.0}, true};
  in[1].merged = {{0.0, 0.0}, false}, in[1].own = {{1.0, 1.0}, true}, in[1].own_map = &own;
  e.update(nullptr, in, 0.0);  // no merged map yet: robot 1 explores alone all the same
  ASSERT_TRUE(e.goals()[1].has_goal);
  EXPECT_FALSE(e.goals()[0].has_goal);
  e.update(&merged, in, 1.0);
  ASSERT_TRUE(e.goals()[0].has_goal && e.goals()[1].has_goal);
  EXPECT_FALSE(e.onOwnMap(0));
  EXPECT_TRUE(e.onOwnMap(1));
  EXPECT_EQ(e.goals()[1].state, "alone: exploring");
  EXPECT_LT((e.goals()[1].frontier - Eigen::Vector2d(4.0, 5.0)).norm(), 0.8) << "its own map's door";
  in[1].merged = {{1.0, 8.0}, true};  // the merger placed it
  e.update(&merged, in, 2.0);
  EXPECT_FALSE(e.onOwnMap(1));
  ASSERT_TRUE(e.goals()[1].has_goal);
  EXPECT_TRUE(e.goals()[1].changed);
  EXPECT_GT(e.goals()[1].frontier.y(), 5.0) << "the merged map's frontier near it, not robot 0's";
  EXPECT_EQ(e.goals()[1].state, "exploring");
  EXPECT_FALSE(e.explored());
}

TEST(FleetExplorer, ExploredOnlyWhenTheRobotsAloneAreDoneToo) {
  const fm::OccupancyGridData closed = room(0.0, 0.0), open = room(4.4, 1.2);
  fe::FleetExplorer e(wavefront(), 2);
  std::vector<fe::FleetRobotInput> in(2);
  in[0].merged = {{1.0, 1.0}, true};
  in[1].merged.available = false, in[1].own = {{1.0, 1.0}, true}, in[1].own_map = &open;
  for (int i = 0; i < 5; ++i) e.update(&closed, in, i);
  EXPECT_TRUE(e.fleet().explored());
  EXPECT_FALSE(e.explored()) << "robot 1's own map still has a door";
  in[1].own_map = &closed;  // the door was closed: robot 1 reaches its goal, and its own map has no frontier left
  e.goalDone(1, false, 5.0);
  for (int i = 5; i < 10; ++i) e.update(&closed, in, i);
  EXPECT_TRUE(e.explored());
}

TEST(FleetExplorer, ARobotPlacedAfterEveryoneFinishedGetsTheMergedMapLookedAtAgain) {
  // Both done (robot 0 in the merged map, robot 1 alone in its own): explored. Then the merger places robot 1: not
  // explored again until finish_cycles cycles on the merged map (which now holds its part) found nothing.
  const fm::OccupancyGridData closed = room(0.0, 0.0);
  fe::FleetExplorer e(wavefront(), 2);
  std::vector<fe::FleetRobotInput> in(2);
  in[0].merged = {{1.0, 1.0}, true};
  in[1].merged.available = false, in[1].own = {{1.0, 1.0}, true}, in[1].own_map = &closed;
  for (int i = 0; i < 5; ++i) e.update(&closed, in, i);
  ASSERT_TRUE(e.explored());
  in[1].merged = {{2.0, 2.0}, true};
  for (int i = 5; i < 5 + fe::ExplorerSettings{}.finish_cycles; ++i) {
    e.update(&closed, in, i);
    EXPECT_FALSE(e.explored()) << "cycle " << i;
  }
  e.update(&closed, in, 10);
  EXPECT_TRUE(e.explored());
}

TEST(Explorer, BadSettingsAndInputsAreRefused) {
  fe::ExplorerSettings s = wavefront();
  s.no_progress_time = 0.0;
  EXPECT_THROW(fe::Explorer(s, 1), fm::SettingsError);
  fe::Explorer e(wavefront(), 2);
  EXPECT_THROW(e.update(room(0.0, 10.0), {{{1.0, 1.0}, true}}, 0.0), fm::SettingsError);  // one input, two robots
}

TEST(Explorer, ASmallFrontierTheTreesMissIsFoundByTheWavefrontSweep) {
  // A closed room but for a 1 m door at y 4.5..5.5 m; trees given no steps find nothing: without the sweep the
  // room is "explored" after finish_cycles, with it the robot is sent to the door.
  const fm::OccupancyGridData g = room(4.5, 1.0);
  fe::ExplorerSettings s;
  s.start_time = 0.0, s.global_iterations = 0, s.local_iterations = 0;
  for (bool sweep : {false, true}) {
    s.wavefront_sweep = sweep;
    fe::Explorer e(s, 1);
    for (int i = 0; i < 4; ++i) e.update(g, {{{1.0, 1.0}, true}}, i);
    EXPECT_EQ(e.explored(), !sweep) << "sweep " << sweep;
    EXPECT_EQ(e.goals()[0].has_goal, sweep);
    if (sweep) EXPECT_NEAR(e.goals()[0].frontier.y(), 5.0, 0.6);
    EXPECT_EQ(e.sweepsThatFoundFrontiers() > 0, sweep);
  }
}

// keep_approach: the frontier's point moves along it from cycle to cycle (here the door moves 0.4 m); the robot keeps
// the place it was sent to see it from while it still sees the frontier there, and is not sent again. Without it
// the approach point follows the point.
TEST(Explorer, AGoalKeepsItsApproachPointWhileItStillSeesTheFrontierFromThere) {
  for (const bool keep : {true, false}) {
    fe::ExplorerSettings s = wavefront();
    s.keep_approach = keep;
    fe::Explorer e(s, 1);
    const fe::RobotGoal first = e.update(room(4.5, 1.0), {{{1.0, 5.0}, true}}, 0.0)[0];
    ASSERT_TRUE(first.has_goal);
    const fe::RobotGoal next = e.update(room(4.9, 1.0), {{{1.0, 5.0}, true}}, 1.0)[0];
    ASSERT_TRUE(next.has_goal);
    EXPECT_GT((next.frontier - first.frontier).norm(), 0.1) << "the frontier point should have moved";
    if (keep) {
      EXPECT_EQ((next.approach - first.approach).norm(), 0.0) << keep;
      EXPECT_FALSE(next.changed);
    } else {
      EXPECT_GE((next.approach - first.approach).norm(), fe::ExplorerSettings{}.approach_moved);
      EXPECT_TRUE(next.changed);
    }
  }
}

// A goal that ended with its frontier still there (reached, and the shadow behind a low table still unseen) is tried
// again only when nothing else is left, each time from at least retry_elsewhere from where it was seen before, and
// after max_attempts no more: then the map is explored.
TEST(Explorer, AFrontierTriedBeforeIsApproachedFromElsewhereThenGivenUp) {
  const fm::OccupancyGridData g = room(4.5, 1.0);  // the door is the only frontier
  const fe::ExplorerSettings s = wavefront();
  fe::Explorer e(s, 1);
  std::vector<Eigen::Vector2d> approaches;
  double t = 0.0;
  for (int attempt = 0; attempt < s.max_attempts; ++attempt) {
    const fe::RobotGoal goal = e.update(g, {{{1.0, 5.0}, true}}, t += 1.0)[0];
    ASSERT_TRUE(goal.has_goal) << "attempt " << attempt;
    for (const Eigen::Vector2d& before : approaches)
      EXPECT_GE((goal.approach - before).norm(), s.retry_elsewhere) << "attempt " << attempt;
    approaches.push_back(goal.approach);
    e.goalDone(0, false, t);  // reached, the frontier still there
  }
  for (int k = 0; k < s.finish_cycles; ++k) EXPECT_FALSE(e.update(g, {{{1.0, 5.0}, true}}, t += 1.0)[0].has_goal);
  EXPECT_TRUE(e.explored());
}

#include "fleet_mapping/planning/ompl_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/planning/cost_window.h"

namespace fleet_mapping {
namespace planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

OmplPlanner::OmplPlanner(const PlannerSettings& s) : s_(s) {
  s_.validate();
  require(s_.backend == "ompl_rrtconnect" || s_.backend == "ompl_rrtstar", "backend", "not an OMPL backend");
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

Plan OmplPlanner::plan(const OccupancyGridData& g, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const {
  Plan plan;
  auto fail = [&](PlanStatus st) {
    plan.status = st;
    plan.message = toString(st);
    return plan;
  };
  if (g.width <= 0 || g.height <= 0 || g.data.size() != static_cast<size_t>(g.width) * g.height)
    return fail(PlanStatus::NoMap);
  const CostWindow w(g, 0, 0, g.width, g.height, s_);
  auto cellX = [&](double x) { return static_cast<int>(std::floor((x - g.origin.x()) / g.resolution)); };
  auto cellY = [&](double y) { return static_cast<int>(std::floor((y - g.origin.y()) / g.resolution)); };
  auto freeAt = [&](double x, double y) {
    const int cx = cellX(x), cy = cellY(y);
    return w.contains(cx, cy) && !CostWindow::blocked(w.cost(cx, cy));
  };
  if (!w.contains(cellX(start.x()), cellY(start.y()))) return fail(PlanStatus::StartOutsideMap);
  if (!w.contains(cellX(goal.x()), cellY(goal.y()))) return fail(PlanStatus::GoalOutsideMap);
  if (!freeAt(goal.x(), goal.y())) return fail(PlanStatus::GoalInObstacle);
  if (!freeAt(start.x(), start.y())) return fail(PlanStatus::StartInObstacle);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin.x()), bounds.setHigh(0, g.origin.x() + g.width * g.resolution);
  bounds.setLow(1, g.origin.y()), bounds.setHigh(1, g.origin.y() + g.height * g.resolution);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* st) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    return freeAt(v->values[0], v->values[1]);
  });
  // Check motions every half cell.
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * g.resolution / space->getMaximumExtent());
  ob::ScopedState<> a(space), b(space);
  a[0] = start.x(), a[1] = start.y(), b[0] = goal.x(), b[1] = goal.y();
  ss.setStartAndGoalStates(a, b);
  if (s_.backend == "ompl_rrtstar") ss.setPlanner(std::make_shared<og::RRTstar>(ss.getSpaceInformation()));
  else ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  const ob::PlannerStatus solved = ss.solve(s_.ompl_time_limit);
  if (solved != ob::PlannerStatus::EXACT_SOLUTION) return fail(PlanStatus::NoPath);
  ss.simplifySolution();
  for (const ob::State* st : ss.getSolutionPath().getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    plan.path.emplace_back(v->values[0], v->values[1]);
  }
  plan.length = pathLength(plan.path);
  plan.status = PlanStatus::Ok;
  plan.message = "ok";
  return plan;
}

}  // namespace planning
}  // namespace fleet_mapping

#include "fleet_mapping/planning/ompl_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/planning/map_inflater.h"
#include "fleet_mapping/planning/search_grid.h"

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
  if (g.width <= 0 || g.height <= 0 || g.data.size() != g.cells()) {
    Plan plan;
    plan.status = PlanStatus::NoMap;
    plan.message = toString(plan.status);
    return plan;
  }
  MapInflater inflater(s_);
  inflater.setMap(g);
  SearchGrid w;
  w.rebuild(inflater.costmap(), s_);
  return plan(w, start, goal);
}

Plan OmplPlanner::plan(const SearchGrid& w, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const {
  const GridGeometry& g = w.geometry();
  Plan plan;
  auto fail = [&](PlanStatus st) {
    plan.status = st;
    plan.message = toString(st);
    return plan;
  };
  if (g.width <= 0 || g.height <= 0) return fail(PlanStatus::NoMap);
  auto inside = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = g.cellOf(p);
    return w.contains(c.x(), c.y());
  };
  auto freeAt = [&](double x, double y) {
    const Eigen::Vector2i c = g.cellOf({x, y});
    return w.contains(c.x(), c.y()) && !SearchGrid::blocked(w.cost(c.x(), c.y()));
  };
  if (!inside(start)) return fail(PlanStatus::StartOutsideMap);
  if (!inside(goal)) return fail(PlanStatus::GoalOutsideMap);
  if (!freeAt(goal.x(), goal.y())) return fail(PlanStatus::GoalInObstacle);
  if (!freeAt(start.x(), start.y())) return fail(PlanStatus::StartInObstacle);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  Eigen::Vector2d lo = g.origin, hi = g.origin;  // the grid's corners in the map frame (it may be rotated)
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(g.width, 0), Eigen::Vector2d(0, g.height), Eigen::Vector2d(g.width, g.height)}) {
    const Eigen::Vector2d c = g.fromGrid(g.resolution * q);
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
  bounds.setLow(0, lo.x()), bounds.setHigh(0, hi.x());
  bounds.setLow(1, lo.y()), bounds.setHigh(1, hi.y());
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

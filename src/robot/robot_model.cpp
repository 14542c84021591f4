#include "fleet_mapping/robot/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include "description_check.h"

#include <cmath>
#include <limits>

namespace fleet_mapping {
namespace robot {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

// Pose of link in root_name, walking the fixed joints (other joints are taken at zero).
Eigen::Isometry3d linkInRoot(const urdf::ModelInterface& model, const std::string& link, const std::string& root) {
  urdf::LinkConstSharedPtr l = model.getLink(link);
  if (!l) throw RobotModelError("robot_description has no link '" + link + "'");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (size_t steps = 0; l && l->name != root; ++steps) {
    if (!l->parent_joint) throw RobotModelError("link '" + link + "' is not below '" + root + "'");
    if (steps > model.links_.size()) throw RobotModelError("the joints above link '" + link + "' form a loop");
    t = toEigen(l->parent_joint->parent_to_joint_origin_transform) * t;
    l = model.getLink(l->parent_joint->parent_link_name);
  }
  return t;
}

// Corners of one collision shape, in its link frame (boxes and cylinders; meshes are skipped).
std::vector<Eigen::Vector3d> shapeCorners(const urdf::Geometry& g) {
  std::vector<Eigen::Vector3d> c;
  Eigen::Vector3d half;
  if (g.type == urdf::Geometry::BOX) {
    const auto& b = static_cast<const urdf::Box&>(g);
    half = 0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
  } else if (g.type == urdf::Geometry::CYLINDER) {
    const auto& y = static_cast<const urdf::Cylinder&>(g);
    half = Eigen::Vector3d(y.radius, y.radius, 0.5 * y.length);
  } else if (g.type == urdf::Geometry::SPHERE) {
    half = Eigen::Vector3d::Constant(static_cast<const urdf::Sphere&>(g).radius);
  } else {
    return c;
  }
  for (int i = 0; i < 8; ++i)
    c.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
  return c;
}

}  // namespace

double RobotModel::footprintRadius() const {
  double r = 0.0;
  for (const auto& p : footprint) r = std::max(r, p.norm());
  return r;
}

RobotModel parseRobotModel(const std::string& urdf_xml, const RobotModelOptions& o) {
  const std::string problem = descriptionProblem(urdf_xml);
  if (!problem.empty()) throw RobotModelError(problem);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw RobotModelError("robot_description is not valid URDF");
  // urdfdom's links hold their children by shared_ptr: joints in a loop would keep the model alive for ever.
  struct Untangle {
    urdf::ModelInterface& m;
    ~Untangle() {
      for (auto& kv : m.links_) kv.second->child_links.clear(), kv.second->child_joints.clear();
    }
  } untangle{*model};
  const std::string base = o.prefix + o.base_link;
  RobotModel m;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    const Eigen::Isometry3d base_T_link = linkInRoot(*model, link->name, base);
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      for (const auto& c : shapeCorners(*col->geometry)) {
        const Eigen::Vector3d p = base_T_link * toEigen(col->origin) * c;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
  }
  if (lo.x() > hi.x()) throw RobotModelError("robot_description has no box/cylinder collision shapes");
  m.footprint = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  m.height = hi.z();
  m.track_width = std::abs(linkInRoot(*model, o.prefix + o.left_track, base).translation().y() -
                           linkInRoot(*model, o.prefix + o.right_track, base).translation().y());
  if (m.track_width <= 0.0) throw RobotModelError("left and right tracks are at the same y");
  m.base_T_camera = linkInRoot(*model, o.prefix + o.camera_frame, base);
  return m;
}

}  // namespace robot
}  // namespace fleet_mapping

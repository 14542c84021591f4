#include "fleet_mapping/ros/mapper_node.h"

#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/MapMetaData.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/mapping/map_objects_file.h"
#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/mapping/mapper_params.h"
#include "fleet_mapping/mapping/mapper_state_file.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {

MapperNode::MapperNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_("mapper", nh, pnh, {0.2, 1.0, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh_);
  mapping::MapperSettings ms = mapping::readMapperSettings(params);
  ms.robot_height = robotHeight(ms.robot_height);
  bool loop_closure = false;
  params.read("loop_closure/enabled", loop_closure);
  if (loop_closure) {
    loops_ = std::make_unique<mapping::LoopClosingMapper>(ms, mapping::readMatcherSettings(params),
                                                          mapping::readLoopClosureSettings(params));
    mapper_ = &loops_->live();
  } else {
    own_mapper_ = std::make_unique<mapping::Mapper>(ms, mapping::readMatcherSettings(params));
    mapper_ = own_mapper_.get();
  }
  std::string prefix = ros_conv::tfPrefixForNamespace(nh_.getNamespace());
  params.read("tf_prefix", prefix);
  map_frame_ = prefix + "map", odom_frame_ = prefix + "odom";
  params.read("map_frame", map_frame_);
  params.read("odom_frame", odom_frame_);
  params.read("transform_tolerance", transform_tolerance_);
  params.read("publish_band_scan", publish_band_scan_);
  std::vector<double> initial{0.0, 0.0, 0.0};
  params.read("initial_pose", initial);
  require(initial.size() == 3, "~initial_pose", "expected [x, y, yaw]");
  mapper_->setMapToOdom({initial[0], initial[1], initial[2]});
  std::string initial_map;
  params.read("initial_map", initial_map);
  if (!initial_map.empty()) mapper_->loadMap(loadMapFile(initial_map));
  readAutosave(params);
  params.read("cloud_timeout", cloud_timeout_);
  require(cloud_timeout_ > 0.0, "~cloud_timeout", "must be > 0 s");
  last_cloud_ = ros::WallTime::now();
  tf_.diagnostics().add("clouds", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { reportClouds(s); });
  bool point_map = false;
  double voxel = 0.05;
  int stride = 4;
  params.read("publish_point_map", point_map);
  params.read("point_map_voxel", voxel);
  params.read("point_map_stride", stride);
  if (point_map) point_map_ = std::make_unique<mapping::VoxelPointMap>(voxel, stride, ms.max_range);
  double publish_rate = 1.0, tf_rate = 20.0;
  params.read("publish_rate", publish_rate);
  params.read("tf_rate", tf_rate);
  require(publish_rate > 0.0 && tf_rate > 0.0, "~publish_rate/~tf_rate", "must be > 0 Hz");
  params.read("publish_updates", publish_updates_);
  params.read("full_map_period", full_map_period_);
  params.read("min_resize_period", min_resize_period_);
  require(min_resize_period_ >= 0.0, "~min_resize_period", "must be >= 0 s");
  int growth_tiles = 4;
  params.read("map_growth_tiles", growth_tiles);
  require(growth_tiles >= 0, "~map_growth_tiles", "must be >= 0");
  canvas_ = mapping::MapCanvas(growth_tiles * mapping::TiledGrid::kTileSize);
  int update_tile = 16, updates_per_publish = 8;
  params.read("update_tile", update_tile);
  params.read("updates_per_publish", updates_per_publish);
  require(update_tile >= 1, "~update_tile", "must be >= 1 cell");
  require(updates_per_publish >= 1, "~updates_per_publish", "must be >= 1");
  changes_ = MapChanges(update_tile, updates_per_publish);
  require(full_map_period_ > 0.0, "~full_map_period", "must be > 0 s");
  // Every new reader gets the map whole and current at once (what latching gives, but a latched copy could be
  // older than the updates that follow it), as costmap_2d's publisher does.
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, [this](const ros::SingleSubscriberPublisher& p) { sendWholeTo(p); });
  update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("map_updates", 50);
  meta_pub_ = nh_.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
  scan_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("band_scan", 2);
  objects_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("map_objects", 1, true);
  if (point_map_) points_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("point_map", 1, true);
  cloud_sub_ = nh_.subscribe("cloud", 1, &MapperNode::onCloud, this);
  object_sub_ = nh_.subscribe("objects_in", 10, &MapperNode::onObject, this);
  save_srv_ = pnh_.advertiseService("save_map", &MapperNode::onSave, this);
  load_srv_ = pnh_.advertiseService("load_map", &MapperNode::onLoad, this);
  get_srv_ = nh_.advertiseService("dynamic_map", &MapperNode::onGetMap, this);
  // By the wall clock: what was mapped goes out even when a replayed bag's clock has stopped.
  map_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / publish_rate), [this](const ros::WallTimerEvent&) {
    publishMap(false);
    publishObjectsAndPoints();
  });
  tf_timer_ = nh_.createTimer(ros::Duration(1.0 / tf_rate), [this](const ros::TimerEvent&) { publishTf(); });
  ROS_INFO("mapper: %.3f m cells, band %.2f..%.2f m, frames %s -> %s, drift correction %s", ms.resolution,
           ms.floor_clearance, ms.robot_height, map_frame_.c_str(), odom_frame_.c_str(),
           mapping::readMatcherSettings(params).enabled ? "on" : "off");
}

// ~autosave_path: the state saved every ~autosave_period (wall) when it changed; ~resume: start from it.
void MapperNode::readAutosave(const ParamSource& params) {
  double period = 30.0;
  bool resume = false;
  params.read("autosave_path", autosave_path_);
  params.read("autosave_period", period);
  params.read("resume", resume);
  require(period > 0.0, "~autosave_period", "must be > 0 s");
  require(!resume || !autosave_path_.empty(), "~resume", "needs ~autosave_path");
  if (resume) resumeFrom(autosave_path_);
  if (!autosave_path_.empty())
    autosave_timer_ = nh_.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) { autosave(); });
}

// A bad or missing saved state is said and the mapper starts empty: a node that respawns must not die on it.
void MapperNode::resumeFrom(const std::string& base) {
  try {
    const auto s = mapping::loadMapperState(base);
    if (!s) {
      ROS_INFO("mapper: nothing saved at %s yet: starting empty", base.c_str());
      return;
    }
    mapper_->loadMap(s->map);
    mapper_->setMapToOdom(s->map_to_odom);
    for (const auto& o : s->objects) mapper_->placeObject(o);
    ROS_INFO("mapper: resumed from %s.yaml (%dx%d cells, %zu objects, map -> odom %.3f %.3f %.3f)", base.c_str(),
             s->map.width, s->map.height, s->objects.size(), s->map_to_odom.x, s->map_to_odom.y, s->map_to_odom.yaw);
  } catch (const std::exception& e) {
    ROS_ERROR("mapper: cannot resume from %s (%s): starting empty", base.c_str(), e.what());
  }
}

void MapperNode::autosave() {
  mapping::MapperState s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!unsaved_) return;
    s = {mapper_->occupancy(), mapper_->objects(), mapper_->mapToOdom()};
    unsaved_ = false;
  }
  if (s.map.width <= 0) return;  // nothing mapped yet
  try {
    saveMapperState(s, autosave_path_);
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(60.0, "mapper: autosave to %s failed: %s", autosave_path_.c_str(), e.what());
  }
}

// The robot's height from its URDF (robot_description in this namespace) when there is one.
double MapperNode::robotHeight(double fallback) const {
  const auto model = ros_conv::robotModelOf(nh_);
  if (!model) ROS_WARN("mapper: no robot_description; using robot_height %.2f m", fallback);
  return model ? model->height : fallback;
}

bool MapperNode::lookupSensor(const sensor_msgs::PointCloud2& msg, Eigen::Isometry3d& odom_T_sensor) {
  std::string why;
  const auto t = tf_.atStamp(odom_frame_, msg.header.frame_id, msg.header.stamp, why);
  if (!t) ROS_WARN_THROTTLE(5.0, "mapper: cloud in %s skipped: %s", msg.header.frame_id.c_str(), why.c_str());
  if (t) odom_T_sensor = *t;
  return t.has_value();
}

// Clouds from two publishers are two robots under one name (or a bag played beside the camera): one robot's
// TF would place the other's clouds, so none is mapped until one of them is gone.
bool MapperNode::oneCloudSource() {
  if (cloud_sub_.getNumPublishers() <= 1) return true;
  ++clouds_refused_;
  ROS_ERROR_THROTTLE(5.0, "mapper: %u publishers on %s: two robots named %s? Not mapping until one is gone",
                     cloud_sub_.getNumPublishers(), cloud_sub_.getTopic().c_str(), nh_.getNamespace().c_str());
  return false;
}

// The camera's health: when the last cloud came (wall clock) and whether two sources are mixed.
void MapperNode::reportClouds(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const double age = (ros::WallTime::now() - last_cloud_).toSec();
  const unsigned publishers = cloud_sub_.getNumPublishers();
  if (publishers > 1) stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "two cloud sources: not mapping");
  else if (age > cloud_timeout_) stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "no cloud for %.1f s", age);
  else stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "clouds arriving");
  stat.add("last cloud (s ago)", age);
  stat.add("publishers", publishers);
  stat.add("refused: two sources", clouds_refused_);
  stat.add("skipped: malformed", clouds_malformed_);
  stat.add("skipped: nothing to insert", clouds_not_inserted_);
}

void MapperNode::onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  last_cloud_ = ros::WallTime::now();
  if (!oneCloudSource()) return;
  PointView view;
  std::string why;
  Eigen::Isometry3d odom_T_sensor;
  if (!ros_conv::pointViewOf(*msg, view, why) || view.count == 0) {
    ++clouds_malformed_;
    ROS_WARN_THROTTLE(5.0, "mapper: skipping cloud: %s", view.count == 0 && why.empty() ? "empty" : why.c_str());
    return;
  }
  if (!lookupSensor(*msg, odom_T_sensor)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto t0 = SteadyClock::now();
  const mapping::InsertReport rep = loops_ ? loops_->insert(view, odom_T_sensor) : mapper_->insert(view, odom_T_sensor);
  timings_.since("insert", t0);
  if (loops_ && loops_->lastLoopReport().loop_closed) {
    const mapping::LoopClosureReport& lr = loops_->lastLoopReport();
    ROS_INFO("mapper: loop closed (submap %zu, score %.2f, %zu loops): the newest pose moved %.3f m, %.2f deg; "
             "map drawn again from %zu scans in %.0f ms", lr.submap, lr.score, loops_->loopsClosed(),
             std::hypot(lr.correction.x, lr.correction.y), lr.correction.yaw * 180.0 / M_PI, loops_->nodes(), lr.render_ms);
  }  // the re-drawn tiles go out as map updates like any others
  if (!rep.inserted) {
    ++clouds_not_inserted_;
    ROS_WARN_THROTTLE(5.0, "mapper: cloud not inserted: %s", rep.why.c_str());
    return;
  }
  dirty_ = unsaved_ = true;
  const Eigen::Isometry3d map_T_sensor = liftPose(mapper_->mapToOdom()) * odom_T_sensor;
  const double res = mapper_->settings().resolution;
  sensor_cell_ = {static_cast<int>(std::floor(map_T_sensor.translation().x() / res)),
                  static_cast<int>(std::floor(map_T_sensor.translation().y() / res))};
  have_sensor_ = true;
  if (point_map_) point_map_->insert(view, map_T_sensor);
  if (publish_band_scan_) publishBandScan(msg->header.stamp);
}

// The tiles that changed on map_updates; the whole map when it grew, when forced, at full_map_period, or
// always without ~publish_updates.
void MapperNode::publishMap(bool force) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!dirty_ && !force) return;
  // A new size at most every min_resize_period (what lies beyond the grid waits), unless the camera came within
  // half the growth margin of its edge: a robot exploring grows its map in bursts, and every new size is a whole map
  // for every reader, so one new size takes in the growth of several sides.
  const ros::WallTime wall = ros::WallTime::now();
  const bool near_edge = have_sensor_ && !canvas_.holds(sensor_cell_.x(), sensor_cell_.y(), canvas_.margin() / 2);
  const bool may_resize =
      canvas_.cells().empty() || near_edge || wall - last_resize_ >= ros::WallDuration(min_resize_period_);
  if (may_resize && canvas_.cover(mapper_->grid().bounds())) {
    last_resize_ = wall;
    if (publish_updates_) ROS_INFO("mapper: the map grew to %d x %d cells: sending it whole", canvas_.cells().width(), canvas_.cells().height());
  }
  const OccupancyGridData map = mapper_->occupancy(&canvas_.cells());
  if (map.data.empty()) return;
  dirty_ = false;
  const ros::Time now = ros::Time::now();
  const MapDelta delta = changes_.take(map);
  const bool whole = force || delta.whole || !publish_updates_ || now < last_whole_ ||
                     now - last_whole_ >= ros::Duration(full_map_period_);
  if (!whole) {
    for (const GridPatch& p : delta.patches) update_pub_.publish(ros_conv::toOccupancyGridUpdateMsg(p, map_frame_, now));
    return;
  }
  const auto msg = ros_conv::toOccupancyGridMsg(map, map_frame_, now);
  map_pub_.publish(msg);
  meta_pub_.publish(msg.info);
  last_whole_ = now;
}

void MapperNode::sendWholeTo(const ros::SingleSubscriberPublisher& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (canvas_.cells().empty()) canvas_.cover(mapper_->grid().bounds());  // else the size the updates follow
  const OccupancyGridData map = mapper_->occupancy(&canvas_.cells());
  if (!map.data.empty()) p.publish(ros_conv::toOccupancyGridMsg(map, map_frame_, ros::Time::now()));
}

void MapperNode::publishTf() {
  const ros::Time stamp = ros::Time::now() + ros::Duration(transform_tolerance_);
  if (stamp <= last_tf_stamp_) return;  // sim time may not have moved since the last tick
  last_tf_stamp_ = stamp;
  Pose2D c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = mapper_->mapToOdom();
  }
  tf_broadcaster_.sendTransform(ros_conv::toTransform(c, map_frame_, odom_frame_, stamp));
}

void MapperNode::publishBandScan(const ros::Time& stamp) {
  if (scan_pub_.getNumSubscribers() == 0) return;
  const auto pts = mapper_->lastScan().hitPoints(mapper_->settings().max_range);
  std::vector<Eigen::Vector3f> xyz;
  for (const auto& p : pts) xyz.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.05f);
  scan_pub_.publish(ros_conv::toPointCloud2(xyz, map_frame_, stamp));
}

// A recognised object: into the map frame (through odom and the current correction), then kept.
void MapperNode::onObject(const MapObject::ConstPtr& msg) {
  if (msg->name.empty() || !std::isfinite(msg->belief)) {
    ROS_WARN_THROTTLE(5.0, "mapper: ignoring an object without a name or with a non-finite belief");
    return;
  }
  std::string why;
  const auto in_odom = tf_.pose(msg->pose, odom_frame_, why);
  if (!in_odom) {
    ROS_WARN_THROTTLE(5.0, "mapper: object '%s' not placed: %s", msg->name.c_str(), why.c_str());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Pose2D c = mapper_->mapToOdom();
    const auto& p = in_odom->pose.position;
    const double x = std::cos(c.yaw) * p.x - std::sin(c.yaw) * p.y + c.x;
    const double y = std::sin(c.yaw) * p.x + std::cos(c.yaw) * p.y + c.y;
    mapper_->placeObject({msg->name, Eigen::Vector3d(x, y, p.z), msg->belief});
    unsaved_ = true;
  }
  publishObjectsAndPoints();  // at once: with a stopped clock (a finished bag) the timer would not tick
}

// Objects as markers (green = high belief, red = low, as in the thesis) and the 3D point map.
void MapperNode::publishObjectsAndPoints() {
  std::lock_guard<std::mutex> lock(mutex_);
  visualization_msgs::MarkerArray markers;
  for (size_t i = 0; i < mapper_->objects().size(); ++i) {
    const mapping::MapObject& o = mapper_->objects()[i];
    visualization_msgs::Marker m;
    m.header = ros_conv::header(map_frame_, ros::Time::now());
    m.ns = o.name;
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::CYLINDER;
    m.pose.position.x = o.position.x(), m.pose.position.y = o.position.y(), m.pose.position.z = o.position.z();
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 0.2, m.scale.z = 0.1;
    const double b = std::max(0.0, std::min(1.0, o.belief));
    m.color.r = static_cast<float>(1.0 - b), m.color.g = static_cast<float>(b), m.color.a = 0.8f;
    markers.markers.push_back(m);
  }
  if (!markers.markers.empty()) objects_pub_.publish(markers);
  if (point_map_ && points_pub_.getNumSubscribers() > 0)
    points_pub_.publish(ros_conv::toPointCloud2(point_map_->centres(), map_frame_, ros::Time::now()));
}

bool MapperNode::onSave(SaveMap::Request& req, SaveMap::Response& res) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    res.message = saveMapFile(mapper_->occupancy(), req.path) + ", " + mapping::saveMapObjects(mapper_->objects(), req.path) +
                  " (" + std::to_string(mapper_->objects().size()) + " objects)";
    res.success = true;
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
  }
  ROS_INFO("mapper: save_map %s: %s", req.path.c_str(), res.message.c_str());
  return true;
}

bool MapperNode::onLoad(nav_msgs::LoadMap::Request& req, nav_msgs::LoadMap::Response& res) {
  try {
    const OccupancyGridData map = loadMapFile(req.map_url);
    std::lock_guard<std::mutex> lock(mutex_);
    mapper_->loadMap(map);
    canvas_.reset();
    dirty_ = unsaved_ = true;
    res.map = ros_conv::toOccupancyGridMsg(map, map_frame_, ros::Time::now());
    res.result = nav_msgs::LoadMap::Response::RESULT_SUCCESS;
  } catch (const MapFileError& e) {
    ROS_ERROR("mapper: load_map: %s", e.what());
    res.result = nav_msgs::LoadMap::Response::RESULT_MAP_DOES_NOT_EXIST;
  } catch (const std::exception& e) {
    ROS_ERROR("mapper: load_map: %s", e.what());
    res.result = nav_msgs::LoadMap::Response::RESULT_INVALID_MAP_DATA;
  }
  return true;
}

bool MapperNode::onGetMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.map = ros_conv::toOccupancyGridMsg(mapper_->occupancy(), map_frame_, ros::Time::now());
  return true;
}

}  // namespace fleet_mapping

// hip_costmap_node: feeds LiDAR clouds to hip_costmap::TraversabilityMap and
// publishes its layers. Message conversion and timing only.
//
// Subscribes lidar/points (sensor_msgs/PointCloud2, any frame tf knows).
// Publishes ~grid (nav_msgs/OccupancyGrid: C' scaled to 0..100, -1 unknown, for
// rviz), ~cost (hip_msgs/CostGrid: the normalised C the planner reads) and
// ~occupied_voxels (visualization_msgs/MarkerArray). Service ~reset
// (std_srvs/Empty) forgets the map; so do a message on ~reset_topic (std_msgs/Header;
// default /husky_sim/episode_start, "" for none) and a jump of the robot in the odom frame
// faster than ~reset_jump_speed (a simulator reset or a restarted odometry: the old
// voxels would stand in the wrong place). Parameters: the core's, by name
// (hip_bringup/config/hip_costmap.yaml), plus the node's own below. Publishes
// /diagnostics (every wall second): the cloud rate and age, clouds refused, the grid rate.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/TransformStamped.h>
#include <hip_msgs/CostGrid.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cstdlib>
#include <set>

#include "hip_costmap/conversions.hpp"
#include "hip_costmap/traversability_map.hpp"
#include "hip_costmap/warning_throttle.hpp"
#include "hip_grid/rate_counter.hpp"

namespace {

using hip_costmap::CostmapParams;
using hip_costmap::TraversabilityMap;

using hip_costmap::cloudPoints;
using hip_costmap::costGridMsg;
using hip_costmap::MalformedCloud;
using hip_costmap::occupancyGridMsg;
using hip_costmap::toEigen;

class HipCostmapNode {
 public:
  // tf without Nagle: a cloud waits for its transform (see onCloud).
  HipCostmapNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : tf_listener_(tf_, nh, true, ros::TransportHints().tcpNoDelay()) {
    CostmapParams params;
    hip_costmap::CostmapNodeParams node;
    const auto& table = hip_costmap::nodeParamTable();
    table.forEach(node, [&](const std::string& key, auto& value) { pnh.param(key, value, value); });
    const std::vector<std::string> node_keys = table.names();
    std::set<std::string> known(node_keys.begin(), node_keys.end());
    for (const std::string& name : hip_costmap::paramNames()) {
      known.insert(name);
      double value;
      if (pnh.getParam(name, value)) {
        hip_costmap::setParam(params, name, value);
      } else {
        int as_int;
        if (pnh.getParam(name, as_int)) hip_costmap::setParam(params, name, as_int);
      }
    }
    std::vector<std::string> names;
    pnh.getParamNames(names);
    const std::string prefix = pnh.getNamespace() + "/";
    for (const std::string& full : names) {
      if (full.rfind(prefix, 0) != 0) continue;
      const std::string name = full.substr(prefix.size());
      if (name.find('/') == std::string::npos && !known.count(name)) {
        ROS_WARN("hip_costmap: unknown parameter '%s' is ignored", name.c_str());
      }
    }
    map_ = std::make_unique<TraversabilityMap>(params);  // validates
    if (!node.grass_model.empty()) loadGrassModel(node.grass_model, node.grass_threshold);
    odom_frame_ = node.odom_frame;
    base_frame_ = node.base_frame;
    tf_timeout_ = node.tf_timeout;
    reset_jump_speed_ = node.reset_jump_speed;
    reset_srv_ = pnh.advertiseService("reset", &HipCostmapNode::onReset, this);
    if (!node.reset_topic.empty()) {
      reset_sub_ = nh.subscribe(node.reset_topic, 1, &HipCostmapNode::onEpisodeStart, this);
    }
    grid_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("grid", 1);
    cost_pub_ = pnh.advertise<hip_msgs::CostGrid>("cost", 1);
    voxels_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("occupied_voxels", 1);
    passable_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("passable", 1);
    cloud_sub_ = nh.subscribe("lidar/points", 2, &HipCostmapNode::onCloud, this,
                              ros::TransportHints().tcpNoDelay());
    publish_timer_ =
        nh.createTimer(ros::Duration(1.0 / node.publish_rate), &HipCostmapNode::publishGrid, this);
    marker_timer_ =
        nh.createTimer(ros::Duration(1.0 / node.marker_rate), &HipCostmapNode::publishVoxels, this);
    report_timer_ = nh.createWallTimer(ros::WallDuration(10.0), &HipCostmapNode::report, this);
    diagnostics_.setHardwareID("hip_costmap");
    diagnostics_.add("clouds", this, &HipCostmapNode::diagnoseClouds);
    diagnostics_.add("grid", this, &HipCostmapNode::diagnoseGrid);
    if (!node.grass_model.empty()) {
      diagnostics_.add("grass classifier", this, &HipCostmapNode::diagnoseGrass);
    }
    diagnostics_timer_ =
        nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
          diagnostics_.force_update();
          counted_ = {};
          rates_.restart(ros::WallTime::now().toSec());
        });
    ROS_INFO("hip_costmap: %.0f m grid at %.2f m, height band [%.2f, %.2f] m, alpha %.2f",
             params.size, params.resolution, params.band_min, params.band_max,
             params.normalization.alpha);
  }

 private:
  void onCloud(const sensor_msgs::PointCloud2& cloud) {
    if (cloud.header.stamp < episode_start_) return;
    geometry_msgs::TransformStamped sensor, base;
    try {
      // The cloud can arrive before the tf of its own frame (another connection):
      // wait for it (simulated time in lockstep, which the simulator keeps advancing).
      sensor = tf_.lookupTransform(odom_frame_, cloud.header.frame_id, cloud.header.stamp,
                                   ros::Duration(tf_timeout_));
      base = tf_.lookupTransform(odom_frame_, base_frame_, cloud.header.stamp,
                                 ros::Duration(tf_timeout_));
    } catch (const tf2::TransformException& e) {
      warn("cloud skipped, no transform: " + std::string(e.what()));
      return;
    }
    const Eigen::Isometry3d to_odom = toEigen(sensor.transform);
    std::vector<Eigen::Vector3f> points;
    try {
      points = cloudPoints(cloud, to_odom);
    } catch (const MalformedCloud& e) {
      warn("cloud skipped: " + std::string(e.what()));
      return;
    }
    const Eigen::Isometry3d robot = toEigen(base.transform);
    if (jumped(robot.translation(), cloud.header.stamp)) {
      map_->clear();
      ROS_INFO("hip_costmap: the robot jumped %.1f m in the odom frame: map cleared (a reset)",
               (robot.translation() - last_robot_).norm());
    }
    last_robot_ = robot.translation();
    last_robot_stamp_ = cloud.header.stamp;
    const auto start = std::chrono::steady_clock::now();
    const hip_costmap::ScanStats stats = map_->insertScan(points, to_odom.translation(), robot);
    ++counted_.inserted;
    last_cloud_ = ros::WallTime::now();
    insert_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++scans_;
    if (stats.dropped_invalid) {
      ROS_WARN_THROTTLE(10.0, "hip_costmap: %zu of %zu points were NaN/inf and were dropped",
                        stats.dropped_invalid, stats.points);
    }
    stamp_ = cloud.header.stamp;
    dirty_ = true;
  }

  // A warning at most once per 5 s of wall time for each kind (warning_throttle.hpp).
  using Diagnostic = diagnostic_updater::DiagnosticStatusWrapper;
  using Level = diagnostic_msgs::DiagnosticStatus;

  double perWallSecond(int count) const {
    return rates_.perSecond(count, ros::WallTime::now().toSec());
  }

  void diagnoseClouds(Diagnostic& d) {
    const double since =
        last_cloud_.isZero() ? INFINITY : (ros::WallTime::now() - last_cloud_).toSec();
    if (!(since <= 2.0)) {
      d.summaryf(Level::ERROR, "no cloud inserted for %.0f s (wall)", since);
    } else if (counted_.refused > 0) {
      d.summaryf(Level::WARN, "%d clouds refused in the last second; the last: %s",
                 counted_.refused, last_refusal_.c_str());
    } else {
      d.summary(Level::OK, "inserting");
    }
    d.add("clouds inserted per wall second", perWallSecond(counted_.inserted));
    d.add("clouds refused per wall second", perWallSecond(counted_.refused));
    d.add("last refusal", last_refusal_);
    d.add("voxels", map_->voxels());
  }

  void diagnoseGrid(Diagnostic& d) {
    if (counted_.grids == 0) {
      d.summary(Level::WARN, "no grid published in the last second");
    } else {
      d.summary(Level::OK, "publishing");
    }
    d.add("grids per wall second", perWallSecond(counted_.grids));
  }

  // With a grass model configured: ERROR while it could not be read (the node runs
  // without it), else what it does.
  void diagnoseGrass(Diagnostic& d) {
    if (!grass_) {
      d.summary(Level::ERROR, grass_error_ + "; every band cell is an obstacle");
      return;
    }
    d.summaryf(Level::OK, "cells within %.1f m passable below P(rigid) %.3g", grass_->range(),
               grass_->threshold());
    std::size_t freed = 0;
    for (std::uint8_t p : map_->passable()) freed += p;
    d.add("cells let through", freed);
  }

  void warn(const std::string& what) {
    ++counted_.refused;
    last_refusal_ = what;
    std::size_t held_back = 0;
    if (!warnings_.allow(hip_costmap::warningKind(what), ros::WallTime::now().toSec(), held_back))
      return;
    if (held_back) {
      ROS_WARN("hip_costmap: %s (%zu more of this kind since it was last logged)", what.c_str(),
               held_back);
    } else {
      ROS_WARN("hip_costmap: %s", what.c_str());
    }
  }

  // Faster than any robot drives (and more than 1 m): the odom frame restarted.
  bool jumped(const Eigen::Vector3d& robot, const ros::Time& stamp) const {
    if (last_robot_stamp_.isZero()) return false;
    const double distance = (robot - last_robot_).norm();
    const double dt = std::max(std::abs((stamp - last_robot_stamp_).toSec()), 0.1);
    return distance > 1.0 && distance / dt > reset_jump_speed_;
  }

  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    clear("~reset called");
    return true;
  }

  void onEpisodeStart(const std_msgs::Header& msg) {
    clear("a new episode started");
    episode_start_ = msg.stamp;  // clouds taken before it belong to the old odom frame
  }

  void clear(const char* why) {
    map_->clear();
    last_robot_stamp_ = ros::Time();
    dirty_ = false;
    ROS_INFO("hip_costmap: map cleared: %s", why);
  }

  void publishGrid(const ros::TimerEvent&) {
    if (!dirty_) return;
    const auto start = std::chrono::steady_clock::now();
    map_->updateGrid();
    grid_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++grids_;
    dirty_ = false;
    if (grid_pub_.getNumSubscribers()) {
      grid_pub_.publish(occupancyGridMsg(map_->cost(), map_->raw(), stamp_, odom_frame_));
    }
    cost_pub_.publish(costGridMsg(map_->cost(), map_->raw(), stamp_, odom_frame_));
    if (grass_ && passable_pub_.getNumSubscribers()) {
      // The cells the grass classifier took out of the obstacle layer, at 100.
      std::vector<std::uint8_t> marks(map_->passable().size(), hip_costmap::kFreeCost);
      for (std::size_t k = 0; k < marks.size(); ++k)
        if (map_->passable()[k]) marks[k] = hip_costmap::kLethalCost;
      passable_pub_.publish(occupancyGridMsg(map_->cost(), marks, stamp_, odom_frame_));
    }
    ++counted_.grids;
  }

  // A model that cannot be read is an error the node names and runs without: every
  // band cell stays an obstacle, as with no model (the safe side).
  void loadGrassModel(const std::string& name, double threshold) {
    std::string path = name;
    const char* dir = std::getenv("HIP_MODELS_DIR");
    if (path.front() != '/' && dir) path = std::string(dir) + "/" + path;
    try {
      grass_ = hip_costmap::GrassClassifier::load(path);
      if (threshold >= 0) grass_ = grass_->withThreshold(threshold);
      map_->setGrassClassifier(grass_);
      ROS_INFO("hip_costmap: grass classifier %s (cells within %.1f m, passable below P %.3g)",
               path.c_str(), grass_->range(), grass_->threshold());
    } catch (const std::exception& e) {
      grass_error_ = e.what();
      ROS_ERROR("hip_costmap: %s; running without it: every band cell is an obstacle", e.what());
    }
  }

  void publishVoxels(const ros::TimerEvent&) {
    if (!voxels_pub_.getNumSubscribers()) return;
    visualization_msgs::Marker m;
    m.header.stamp = stamp_;
    m.header.frame_id = odom_frame_;
    m.ns = "occupied_voxels";
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = map_->resolution();
    m.color.r = 0.9f;
    m.color.g = 0.5f;
    m.color.b = 0.1f;
    m.color.a = 0.8f;
    map_->forEachOccupied([&](const Eigen::Vector3d& c) {
      geometry_msgs::Point p;
      p.x = c.x();
      p.y = c.y();
      p.z = c.z();
      m.points.push_back(p);
    });
    visualization_msgs::MarkerArray array;
    array.markers.push_back(m);
    voxels_pub_.publish(array);
  }

  void report(const ros::WallTimerEvent&) {
    if (scans_ == 0) {
      ROS_WARN("hip_costmap: no clouds on lidar/points in the last 10 s");
      return;
    }
    ROS_INFO(
        "hip_costmap: %.1f scans/s (insert %.1f ms), %.1f grids/s (update %.1f ms), %zu voxels",
        scans_ / 10.0, insert_ms_ / scans_, grids_ / 10.0, grids_ ? grid_ms_ / grids_ : 0.0,
        map_->voxels());
    scans_ = grids_ = 0;
    insert_ms_ = grid_ms_ = 0.0;
  }

  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  hip_costmap::WarningThrottle warnings_{5.0};
  std::unique_ptr<TraversabilityMap> map_;
  std::string odom_frame_, base_frame_;
  double tf_timeout_ = 0.5;
  double reset_jump_speed_ = 5.0;  // m/s
  Eigen::Vector3d last_robot_ = Eigen::Vector3d::Zero();
  ros::Time last_robot_stamp_;  // of the last cloud inserted; zero: none since a reset
  ros::ServiceServer reset_srv_;
  ros::Subscriber reset_sub_;
  ros::Time episode_start_;
  ros::Publisher grid_pub_, cost_pub_, voxels_pub_, passable_pub_;
  std::shared_ptr<const hip_costmap::GrassClassifier> grass_;
  std::string grass_error_;  // why the configured model could not be read
  ros::Subscriber cloud_sub_;
  ros::Timer publish_timer_, marker_timer_;
  ros::WallTimer report_timer_, diagnostics_timer_;
  diagnostic_updater::Updater diagnostics_;
  struct Counts {
    int inserted = 0, refused = 0, grids = 0;
  } counted_;  // since the last diagnostics (rates_)
  hip_grid::RateCounter rates_{ros::WallTime::now().toSec()};
  ros::WallTime last_cloud_;
  std::string last_refusal_;
  ros::Time stamp_;
  bool dirty_ = false;
  int scans_ = 0, grids_ = 0;
  double insert_ms_ = 0.0, grid_ms_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hip_costmap");
  ros::NodeHandle nh, pnh("~");
  try {
    HipCostmapNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("hip_costmap: %s", e.what());
    return 1;
  }
  return 0;
}

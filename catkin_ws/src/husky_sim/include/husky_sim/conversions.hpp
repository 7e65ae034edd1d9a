// Core <-> message conversions of husky_sim_node, ROS-message types only (no master,
// no node handle), so that gtests can check what the node publishes.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <hip_msgs/CollisionEvent.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <string>

#include "husky_sim/simulator.hpp"

namespace husky_sim {

// A message header's stamp and frame, given together to every conversion below.
struct Stamp {
  ros::Time time;
  std::string frame;
};

geometry_msgs::Transform toTransform(const Eigen::Isometry3d& t);
geometry_msgs::Pose toPose(const Eigen::Isometry3d& t);
std_msgs::ColorRGBA toColor(const Eigen::Vector3f& rgb, float alpha = 1.f);

// Wheel odometry: odom -> base_link (Simulator::odomToBase) and the measured speeds.
nav_msgs::Odometry odometryMsg(const Eigen::Isometry3d& odom_base, const Odometry& odometry,
                               const Stamp& stamp, const std::string& child_frame);
// The true pose in the map frame, velocities in base_link.
nav_msgs::Odometry truthMsg(const RobotState& state, const Stamp& stamp,
                            const std::string& child_frame);
sensor_msgs::Imu imuMsg(const ImuReading& imu, const Stamp& stamp);

// rgb8 and 32FC1 (metres; +inf where nothing lies within range) images of a frame.
sensor_msgs::Image rgbImage(const CameraFrame& frame, const Stamp& stamp);
sensor_msgs::Image depthImage(const CameraFrame& frame, const Stamp& stamp);
// A pinhole without distortion (plumb_bob, D = 0) for the camera's intrinsics.
sensor_msgs::CameraInfo cameraInfo(const Camera& camera, const Stamp& stamp);

// x, y, z FLOAT32 and ring UINT16, 16 bytes a point, little-endian, one row.
sensor_msgs::PointCloud2 lidarCloud(const LidarScan& scan, const Stamp& stamp);

// 100 where the map is blocked, 0 elsewhere (the map frame's origin and cells).
nav_msgs::OccupancyGrid occupancyGrid(const ObstacleMap& map, const Stamp& stamp);

// A heuristic that fired or a contact, in the map frame (types as CollisionEvent's).
hip_msgs::CollisionEvent collisionEventMsg(const Event& event, const Stamp& stamp);

// The world for rviz, in `frame` (the map), frame-locked: the terrain as one triangle
// list (every other height sample; ns "terrain") and one marker per primitive in its
// part's colour (ns its class's name; a cone shows as a cylinder of its mean width:
// rviz has none). Unstamped (time 0: the latest transform).
visualization_msgs::MarkerArray worldMarkers(const World& world, const std::string& frame);

}  // namespace husky_sim

// Message <-> core conversions of hip_costmap_node, ROS-message types only (no
// master, no node handle), so that gtests can feed them anything a topic can.
#pragma once

#include <geometry_msgs/Transform.h>
#include <hip_msgs/CostGrid.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hip_costmap/cost_grid.hpp"

namespace hip_costmap {

// A cloud that cannot be read as it says it is laid out; the message names the field.
class MalformedCloud : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Checks that a PointCloud2 is readable as it declares: little-endian, point_step > 0,
// x, y and z FLOAT32 fields that lie inside point_step, row_step >= width * point_step,
// and data holding every one of width * height points (no multiplication overflows).
// Throws MalformedCloud naming what is wrong.
void checkCloud(const sensor_msgs::PointCloud2& cloud);

// The cloud's points (checked first) taken into another frame by `to_frame`. Points
// with NaN or infinite coordinates are passed on: the core counts and drops them.
std::vector<Eigen::Vector3f> cloudPoints(const sensor_msgs::PointCloud2& cloud,
                                         const Eigen::Isometry3d& to_frame);

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t);

// C' (0..254, 255 unknown) as an OccupancyGrid value: 0..100, -1 unknown.
std::int8_t occupancyOf(std::uint8_t c);

// A grid message that cannot be read as it says it is laid out.
class MalformedGrid : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws MalformedGrid (`what` names the grid) unless width * height == cells, the
// resolution is positive and finite and the origin finite.
void checkLayout(const nav_msgs::MapMetaData& info, std::size_t cells, const std::string& what);

// hip_msgs/CostGrid, both directions: the costmap node writes what the planner reads.
// `raw` is C' behind the cost (same layout; empty: not sent), stamped and framed.
hip_msgs::CostGrid costGridMsg(const CostGrid& cost, const std::vector<std::uint8_t>& raw,
                               const ros::Time& stamp, const std::string& frame);
// The cost grid of a message, checked as checkLayout (raw_cost aside: rawCostOf).
CostGrid costGridOf(const hip_msgs::CostGrid& msg);
// The message's C' (raw_cost), checked against its layout; empty when not sent.
const std::vector<std::uint8_t>& rawCostOf(const hip_msgs::CostGrid& msg);

// C' as rviz's nav_msgs/OccupancyGrid (occupancyOf per cell), the cost grid's layout.
nav_msgs::OccupancyGrid occupancyGridMsg(const CostGrid& layout,
                                         const std::vector<std::uint8_t>& raw,
                                         const ros::Time& stamp, const std::string& frame);

}  // namespace hip_costmap

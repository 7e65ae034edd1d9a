// Message <-> core conversions of hip_costmap_node, ROS-message types only (no
// master, no node handle), so that gtests can feed them anything a topic can.
#pragma once

#include <geometry_msgs/Transform.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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

}  // namespace hip_costmap

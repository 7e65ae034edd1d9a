#include "hip_costmap/conversions.hpp"

#include <sensor_msgs/PointField.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "hip_costmap/inflation.hpp"

namespace hip_costmap {

namespace {

std::string describe(const sensor_msgs::PointCloud2& c) {
  return " (width " + std::to_string(c.width) + ", height " + std::to_string(c.height) +
         ", point_step " + std::to_string(c.point_step) + ", row_step " +
         std::to_string(c.row_step) + ", " + std::to_string(c.data.size()) + " bytes of data)";
}

// Byte offsets of x, y, z inside a point.
std::array<std::uint32_t, 3> xyzOffsets(const sensor_msgs::PointCloud2& cloud) {
  std::array<std::uint32_t, 3> offsets{};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const sensor_msgs::PointField* found = nullptr;
    for (const auto& f : cloud.fields) {
      if (f.name == names[k]) found = &f;
    }
    if (!found) throw MalformedCloud(std::string("cloud has no '") + names[k] + "' field");
    if (found->datatype != sensor_msgs::PointField::FLOAT32) {
      throw MalformedCloud(std::string("cloud field '") + names[k] + "' has datatype " +
                           std::to_string(found->datatype) + ", expected FLOAT32 (7)");
    }
    if (std::uint64_t(found->offset) + sizeof(float) > cloud.point_step) {
      throw MalformedCloud(std::string("cloud field '") + names[k] + "' at offset " +
                           std::to_string(found->offset) + " does not fit in point_step " +
                           std::to_string(cloud.point_step));
    }
    offsets[k] = found->offset;
  }
  return offsets;
}

}  // namespace

void checkCloud(const sensor_msgs::PointCloud2& cloud) {
  if (cloud.is_bigendian) throw MalformedCloud("big-endian clouds are not supported");
  if (cloud.point_step == 0) throw MalformedCloud("cloud point_step is 0" + describe(cloud));
  xyzOffsets(cloud);
  const std::uint64_t row_bytes = std::uint64_t(cloud.width) * cloud.point_step;
  if (cloud.height > 1 && cloud.row_step < row_bytes) {
    throw MalformedCloud("cloud row_step is shorter than width * point_step" + describe(cloud));
  }
  if (cloud.width == 0 || cloud.height == 0) return;  // an empty scan is a scan
  // All 64-bit: 32-bit width, height and steps cannot overflow it.
  const std::uint64_t needed = std::uint64_t(cloud.height - 1) * cloud.row_step + row_bytes;
  if (cloud.data.size() < needed) {
    throw MalformedCloud("cloud data holds " + std::to_string(cloud.data.size()) +
                         " bytes, its layout needs " + std::to_string(needed) + describe(cloud));
  }
}

std::vector<Eigen::Vector3f> cloudPoints(const sensor_msgs::PointCloud2& cloud,
                                         const Eigen::Isometry3d& to_frame) {
  checkCloud(cloud);
  const auto offsets = xyzOffsets(cloud);
  std::vector<Eigen::Vector3f> points;
  points.reserve(std::size_t(cloud.width) * cloud.height);  // bounded by the data: checked
  const std::uint64_t row_step = cloud.height > 1 ? cloud.row_step : 0;
  for (std::uint32_t r = 0; r < cloud.height; ++r) {
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const std::uint8_t* p =
          cloud.data.data() + r * row_step + std::uint64_t(c) * cloud.point_step;
      float xyz[3];
      for (int k = 0; k < 3; ++k) std::memcpy(&xyz[k], p + offsets[k], sizeof(float));
      points.push_back((to_frame * Eigen::Vector3d(xyz[0], xyz[1], xyz[2])).cast<float>());
    }
  }
  return points;
}

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  e.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return e;
}

std::int8_t occupancyOf(std::uint8_t c) {
  if (c == kUnknownCost) return -1;
  if (c == kLethalCost) return 100;
  if (c == kInscribedCost) return 99;
  return static_cast<std::int8_t>(c * 98 / 252);
}

void checkLayout(const nav_msgs::MapMetaData& info, std::size_t cells, const std::string& what) {
  const std::size_t expected = static_cast<std::size_t>(info.width) * info.height;
  if (expected != cells) {
    throw MalformedGrid(what + ": " + std::to_string(info.width) + " x " +
                        std::to_string(info.height) + " cells but " + std::to_string(cells) +
                        " values");
  }
  if (!(info.resolution > 0.0f) || !std::isfinite(info.resolution)) {
    throw MalformedGrid(what + ": resolution must be positive");
  }
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y)) {
    throw MalformedGrid(what + ": origin is not finite");
  }
}

namespace {

nav_msgs::MapMetaData infoOf(const CostGrid& grid, const ros::Time& stamp) {
  nav_msgs::MapMetaData info;
  info.map_load_time = stamp;
  info.resolution = static_cast<float>(grid.resolution);
  info.width = grid.width;
  info.height = grid.height;
  info.origin.position.x = grid.origin.x();
  info.origin.position.y = grid.origin.y();
  info.origin.orientation.w = 1.0;
  return info;
}

}  // namespace

hip_msgs::CostGrid costGridMsg(const CostGrid& cost, const std::vector<std::uint8_t>& raw,
                               const ros::Time& stamp, const std::string& frame) {
  hip_msgs::CostGrid msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.info = infoOf(cost, stamp);
  msg.data = cost.data;
  msg.max_cost = cost.max_cost;
  msg.unknown_cost = cost.outside_cost;
  msg.raw_cost = raw;
  return msg;
}

CostGrid costGridOf(const hip_msgs::CostGrid& msg) {
  checkLayout(msg.info, msg.data.size(), "cost grid");
  CostGrid grid;
  grid.origin = Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y);
  grid.resolution = msg.info.resolution;
  grid.width = static_cast<int>(msg.info.width);
  grid.height = static_cast<int>(msg.info.height);
  grid.data = msg.data;
  grid.max_cost = msg.max_cost;
  grid.outside_cost = msg.unknown_cost;
  return grid;
}

const std::vector<std::uint8_t>& rawCostOf(const hip_msgs::CostGrid& msg) {
  if (!msg.raw_cost.empty()) checkLayout(msg.info, msg.raw_cost.size(), "cost grid's raw_cost");
  return msg.raw_cost;
}

nav_msgs::OccupancyGrid occupancyGridMsg(const CostGrid& layout,
                                         const std::vector<std::uint8_t>& raw,
                                         const ros::Time& stamp, const std::string& frame) {
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = stamp;
  grid.header.frame_id = frame;
  grid.info = infoOf(layout, stamp);
  grid.data.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) grid.data[k] = occupancyOf(raw[k]);
  return grid;
}

}  // namespace hip_costmap

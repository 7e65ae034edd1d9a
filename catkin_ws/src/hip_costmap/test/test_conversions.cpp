// Every malformed PointCloud2 a topic can carry is refused by name, never read out of
// bounds (these clouds once crashed or exhausted the node).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "hip_costmap/conversions.hpp"

using hip_costmap::checkCloud;
using hip_costmap::cloudPoints;
using hip_costmap::MalformedCloud;

namespace {

// An XYZ cloud of float32 points padded to 16 bytes, as the simulator's and many drivers'.
sensor_msgs::PointCloud2 xyzCloud(const std::vector<Eigen::Vector3f>& points) {
  sensor_msgs::PointCloud2 c;
  c.height = 1;
  c.width = points.size();
  c.point_step = 16;
  c.row_step = c.width * c.point_step;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = names[k];
    f.offset = 4 * k;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.data.resize(c.row_step);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::memcpy(&c.data[i * 16], points[i].data(), 12);
  }
  return c;
}

void expectRefused(const sensor_msgs::PointCloud2& c, const std::string& naming) {
  try {
    cloudPoints(c, Eigen::Isometry3d::Identity());
    FAIL() << "expected MalformedCloud naming '" << naming << "'";
  } catch (const MalformedCloud& e) {
    EXPECT_NE(std::string(e.what()).find(naming), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(CloudPoints, ReadsAndTransformsAWellFormedCloud) {
  auto c = xyzCloud({{1, 2, 3}, {4, 5, 6}});
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(10, 0, 0);
  const auto points = cloudPoints(c, t);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_FLOAT_EQ(points[1].x(), 14.0f);
  EXPECT_FLOAT_EQ(points[1].z(), 6.0f);
}

TEST(CloudPoints, ReadsOrganisedCloudsWithPaddedRows) {
  auto c = xyzCloud({{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}});
  // 2 x 2 with 8 bytes of padding after each row.
  sensor_msgs::PointCloud2 o = c;
  o.width = 2;
  o.height = 2;
  o.row_step = 2 * 16 + 8;
  o.data.assign(2 * o.row_step, 0);
  std::memcpy(&o.data[0], &c.data[0], 32);
  std::memcpy(&o.data[o.row_step], &c.data[32], 32);
  const auto points = cloudPoints(o, Eigen::Isometry3d::Identity());
  ASSERT_EQ(points.size(), 4u);
  EXPECT_FLOAT_EQ(points[2].x(), 3.0f);
  EXPECT_FLOAT_EQ(points[3].x(), 4.0f);
}

TEST(CloudPoints, PassesNaNPointsOnForTheCoreToDrop) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto points =
      cloudPoints(xyzCloud({{nan, 0, 0}, {1, 1, 1}}), Eigen::Isometry3d::Identity());
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(std::isnan(points[0].x()));
}

TEST(CloudPoints, AnEmptyCloudIsAnEmptyScan) {
  EXPECT_TRUE(cloudPoints(xyzCloud({}), Eigen::Isometry3d::Identity()).empty());
}

TEST(CheckCloud, DataShorterThanItsLayoutIsRefused) {
  auto c = xyzCloud({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  c.data.resize(c.data.size() - 5);  // not a multiple of point_step (was a segfault)
  expectRefused(c, "bytes");
}

TEST(CheckCloud, AHugeDeclaredSizeWithLittleDataIsRefused) {
  auto c = xyzCloud(std::vector<Eigen::Vector3f>(75, Eigen::Vector3f::Zero()));  // 1.2 kB
  c.width = 4000000000u;  // 4e9 points declared (was bad_alloc)
  c.row_step = 0;
  expectRefused(c, "bytes");
  c.width = 65536;
  c.height = 65536;  // width * height overflows 32 bits
  expectRefused(c, "row_step");
}

TEST(CheckCloud, ZeroPointStepIsRefused) {
  auto c = xyzCloud({{1, 2, 3}});
  c.point_step = 0;  // (was unbounded memory)
  expectRefused(c, "point_step is 0");
}

TEST(CheckCloud, AFieldBeyondThePointIsRefused) {
  auto c = xyzCloud({{1, 2, 3}});
  c.fields[2].offset = 14;  // z would read 2 bytes of the next point (was read silently)
  expectRefused(c, "'z' at offset 14");
}

TEST(CheckCloud, MissingOrWrongTypedFieldsAreRefused) {
  auto c = xyzCloud({{1, 2, 3}});
  c.fields.pop_back();
  expectRefused(c, "no 'z'");
  c = xyzCloud({{1, 2, 3}});
  c.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  expectRefused(c, "'x' has datatype 8");
  c = xyzCloud({{1, 2, 3}});
  c.is_bigendian = true;
  expectRefused(c, "big-endian");
}

TEST(CheckCloud, ShortRowStepIsRefused) {
  auto c = xyzCloud({{1, 2, 3}, {4, 5, 6}});
  c.width = 1;
  c.height = 2;
  c.row_step = 8;  // rows would overlap
  expectRefused(c, "row_step");
}

namespace {

hip_costmap::CostGrid costGrid(int width, int height) {
  hip_costmap::CostGrid grid;
  grid.width = width;
  grid.height = height;
  grid.resolution = 0.1;
  grid.origin = Eigen::Vector2d(-2.0, 1.0);
  grid.data.assign(static_cast<std::size_t>(width) * height, 0.5f);
  grid.max_cost = 6.4f;
  grid.outside_cost = 0.25f;
  return grid;
}

}  // namespace

TEST(CostGridMsg, WhatTheCostmapWritesThePlannerReadsBack) {
  hip_costmap::CostGrid grid = costGrid(4, 3);
  grid.data[1 * 4 + 2] = 6.4f;  // cell (2, 1)
  std::vector<std::uint8_t> raw(12, 0);
  raw[1 * 4 + 2] = 254;
  const hip_msgs::CostGrid msg = hip_costmap::costGridMsg(grid, raw, ros::Time(12.5), "odom");
  EXPECT_EQ(msg.header.frame_id, "odom");
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  const hip_costmap::CostGrid back = hip_costmap::costGridOf(msg);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  EXPECT_DOUBLE_EQ(back.origin.x(), -2.0);
  EXPECT_NEAR(back.resolution, 0.1, 1e-7);  // float in the message
  EXPECT_EQ(back.data, grid.data);
  EXPECT_FLOAT_EQ(back.max_cost, 6.4f);
  EXPECT_FLOAT_EQ(back.at(-2.0 + 0.25, 1.0 + 0.15), 6.4f);
  EXPECT_FLOAT_EQ(back.at(-2.0 + 0.05, 1.0 + 0.05), 0.5f);
  EXPECT_FLOAT_EQ(back.at(10.0, 10.0), 0.25f);  // outside: the unknown cost
  EXPECT_EQ(hip_costmap::rawCostOf(msg), raw);
  // Without raw costs, none are read.
  EXPECT_TRUE(
      hip_costmap::rawCostOf(hip_costmap::costGridMsg(grid, {}, ros::Time(1), "odom")).empty());
}

TEST(CostGridMsg, AGridWhoseDataDoesNotMatchItsLayoutIsRefused) {
  using hip_costmap::costGridOf;
  using hip_costmap::MalformedGrid;
  const hip_costmap::CostGrid grid = costGrid(4, 3);
  hip_msgs::CostGrid bad = hip_costmap::costGridMsg(grid, {}, ros::Time(1), "odom");
  bad.data.pop_back();
  EXPECT_THROW(costGridOf(bad), MalformedGrid);
  bad = hip_costmap::costGridMsg(grid, {}, ros::Time(1), "odom");
  bad.info.width = bad.info.height = 100000;
  EXPECT_THROW(costGridOf(bad), MalformedGrid);
  bad = hip_costmap::costGridMsg(grid, {}, ros::Time(1), "odom");
  bad.info.resolution = 0.0f;
  EXPECT_THROW(costGridOf(bad), MalformedGrid);
  bad = hip_costmap::costGridMsg(grid, {}, ros::Time(1), "odom");
  bad.info.origin.position.x = NAN;
  EXPECT_THROW(costGridOf(bad), MalformedGrid);
  bad = hip_costmap::costGridMsg(grid, std::vector<std::uint8_t>(11, 0), ros::Time(1), "odom");
  EXPECT_THROW(hip_costmap::rawCostOf(bad), MalformedGrid);
}

TEST(OccupancyGridMsg, ShowsCPrimeOnTheCostGridsLayout) {
  const hip_costmap::CostGrid grid = costGrid(2, 2);
  const nav_msgs::OccupancyGrid msg =
      hip_costmap::occupancyGridMsg(grid, {0, 254, 253, 255}, ros::Time(3), "odom");
  EXPECT_EQ(msg.info.width, 2u);
  EXPECT_DOUBLE_EQ(msg.info.origin.position.y, 1.0);
  EXPECT_EQ(msg.data, (std::vector<std::int8_t>{0, 100, 99, -1}));
}

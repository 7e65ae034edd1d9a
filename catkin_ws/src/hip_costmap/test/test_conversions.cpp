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

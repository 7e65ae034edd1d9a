#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "husky_sim/conversions.hpp"

using namespace husky_sim;

namespace {

WorldSpec tiny() { return loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/tiny.yaml"); }

}  // namespace

TEST(Conversions, ATransformAndAPoseCarryTheIsometry) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  const geometry_msgs::Transform m = toTransform(t);
  EXPECT_DOUBLE_EQ(m.translation.y, -2.0);
  EXPECT_NEAR(m.rotation.z, std::sin(0.4), 1e-12);
  EXPECT_NEAR(m.rotation.w, std::cos(0.4), 1e-12);
  const geometry_msgs::Pose p = toPose(t);
  EXPECT_DOUBLE_EQ(p.position.z, 0.5);
  EXPECT_DOUBLE_EQ(p.orientation.z, m.rotation.z);
}

TEST(Conversions, TheCloudHoldsEveryPointAndItsRingAtItsOffsets) {
  LidarScan scan;
  scan.points = {{1.f, 2.f, 3.f}, {-4.f, 5.5f, 0.25f}};
  scan.ring = {3, 15};
  const sensor_msgs::PointCloud2 cloud = lidarCloud(scan, Stamp{ros::Time(2.0), "lidar"});
  ASSERT_EQ(cloud.width * cloud.height, 2u);
  ASSERT_EQ(cloud.data.size(), 2u * cloud.point_step);
  EXPECT_EQ(cloud.header.frame_id, "lidar");
  float y = 0.f;
  std::uint16_t ring = 0;
  std::memcpy(&y, &cloud.data[cloud.point_step + cloud.fields[1].offset], 4);
  std::memcpy(&ring, &cloud.data[cloud.point_step + cloud.fields[3].offset], 2);
  EXPECT_FLOAT_EQ(y, 5.5f);
  EXPECT_EQ(ring, 15);
  EXPECT_EQ(cloud.fields[3].name, "ring");
}

TEST(Conversions, TheImagesAreRgb8AndMetresAsFloats) {
  CameraFrame frame;
  frame.width = 2;
  frame.height = 1;
  frame.rgb = {255, 0, 0, 0, 0, 255};
  frame.depth = {1.5f, INFINITY};
  const sensor_msgs::Image rgb = rgbImage(frame, Stamp{ros::Time(1.0), "camera"});
  const sensor_msgs::Image depth = depthImage(frame, Stamp{ros::Time(1.0), "camera"});
  EXPECT_EQ(rgb.encoding, "rgb8");
  EXPECT_EQ(rgb.step, 6u);
  EXPECT_EQ(rgb.data, frame.rgb);
  EXPECT_EQ(depth.encoding, "32FC1");
  ASSERT_EQ(depth.data.size(), 8u);
  float d[2];
  std::memcpy(d, depth.data.data(), 8);
  EXPECT_FLOAT_EQ(d[0], 1.5f);
  EXPECT_TRUE(std::isinf(d[1]));
}

TEST(Conversions, CameraInfoAndTheGlobalMapOfASimulator) {
  const Simulator sim(tiny(), 0);
  const sensor_msgs::CameraInfo info = cameraInfo(sim.camera(), Stamp{ros::Time(0.0), "camera"});
  EXPECT_EQ(info.width, static_cast<unsigned>(sim.camera().spec().width));
  EXPECT_DOUBLE_EQ(info.K[0], sim.camera().fx());
  EXPECT_DOUBLE_EQ(info.K[2], sim.camera().cx());
  const ObstacleMap map = sim.world().globalMap(0.25);
  const nav_msgs::OccupancyGrid grid = occupancyGrid(map, Stamp{ros::Time(0.0), "map"});
  ASSERT_EQ(grid.data.size(), map.data.size());
  for (std::size_t k = 0; k < map.data.size(); ++k) ASSERT_EQ(grid.data[k], map.data[k] ? 100 : 0);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.x, map.origin.x());
}

TEST(Conversions, OdometryIsTheWheelEstimateAndTruthTheTruePose) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(0.0, 0.0), 0.0, 3);
  for (int k = 0; k < 30; ++k) sim.step(0.5, 0.2);
  const nav_msgs::Odometry odom =
      odometryMsg(sim.odomToBase(), sim.odometry(), Stamp{ros::Time(1.0), "odom"}, "base_link");
  EXPECT_DOUBLE_EQ(odom.pose.pose.position.x, sim.odometry().x);
  EXPECT_DOUBLE_EQ(odom.twist.twist.linear.x, sim.odometry().v);
  const nav_msgs::Odometry truth = truthMsg(sim.state(), Stamp{ros::Time(1.0), "map"}, "base_link");
  EXPECT_DOUBLE_EQ(truth.pose.pose.position.y, sim.state().pose.translation().y());
  EXPECT_NEAR(truth.twist.twist.linear.x, 0.5, 0.1);  // forward in base_link
  EXPECT_EQ(truth.header.frame_id, "map");
}

TEST(Conversions, ACollisionEventCarriesItsTypeCodePlaceAndLabel) {
  Event e{EventType::Contact, 4.5, Eigen::Vector2d(1.5, -2.0), 0.0, "rock"};
  const hip_msgs::CollisionEvent msg = collisionEventMsg(e, Stamp{ros::Time(4.5), "map"});
  EXPECT_EQ(msg.type, hip_msgs::CollisionEvent::CONTACT);
  EXPECT_EQ(msg.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(msg.position.y, -2.0);
  EXPECT_EQ(msg.object_label, "rock");
  e = Event{EventType::Trapped, 12.0, Eigen::Vector2d(0, 0), 2.5};
  EXPECT_EQ(collisionEventMsg(e, Stamp{ros::Time(12.0), "map"}).type,
            hip_msgs::CollisionEvent::TRAPPED);
  EXPECT_FLOAT_EQ(collisionEventMsg(e, Stamp{ros::Time(12.0), "map"}).value, 2.5f);
}

TEST(Conversions, TheWorldMarkersAreTheTerrainAndOnePerPrimitiveWhereItStands) {
  const Simulator sim(tiny(), 0);
  const World& world = sim.world();
  ASSERT_FALSE(world.primitives().empty());
  const visualization_msgs::MarkerArray array = worldMarkers(world, "map");
  ASSERT_EQ(array.markers.size(), 1 + world.primitives().size());
  const visualization_msgs::Marker& terrain = array.markers[0];
  EXPECT_EQ(terrain.ns, "terrain");
  EXPECT_EQ(terrain.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_FALSE(terrain.points.empty());
  EXPECT_EQ(terrain.points.size() % 6, 0u);  // two triangles a quad
  for (std::size_t k = 0; k < world.primitives().size(); ++k) {
    const Primitive& p = world.primitives()[k];
    const visualization_msgs::Marker& m = array.markers[k + 1];
    EXPECT_EQ(m.header.frame_id, "map");
    EXPECT_EQ(m.ns, world.spec().classes[p.class_index].name);
    EXPECT_DOUBLE_EQ(m.pose.position.x, p.base.x());
    EXPECT_DOUBLE_EQ(m.pose.position.z, p.base.z() + 0.5 * p.height);  // a marker's centre
    EXPECT_DOUBLE_EQ(m.scale.z, p.height);
    if (p.shape == Shape::Sphere) {
      EXPECT_DOUBLE_EQ(m.scale.x, 2 * p.radius);
    }
  }
}

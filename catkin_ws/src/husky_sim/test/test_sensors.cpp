#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "husky_sim/sensors.hpp"

using namespace husky_sim;

namespace {

struct TinyScene {
  World world{loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/tiny.yaml"), 0};
  RayScene scene{world};
};

Eigen::Isometry3d poseAt(const World& world, double x, double y, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, world.terrain().height(x, y) + 0.165);
  return pose;
}

const std::string& className(const World& world, int primitive) {
  static const std::string terrain = "terrain", miss = "miss";
  if (primitive == RayHit::kTerrain) return terrain;
  if (primitive == RayHit::kMiss) return miss;
  return world.spec().classes[world.primitives()[primitive].class_index].name;
}

}  // namespace

TEST(Camera, DepthToAKnownWallMatchesGeometry) {
  TinyScene s;
  const Camera camera(s.world.spec().sim.camera);
  const Eigen::Isometry3d base = poseAt(s.world, 0.0, 0.0, M_PI / 2);  // facing the wall at y = 6
  CameraFrame frame;
  camera.render(s.scene, base, frame);
  ASSERT_EQ(frame.width, 100);
  const Eigen::Isometry3d optical = base * camera.opticalInBase();
  int checked = 0;
  // The wall spans rows ~37-47 (1.5 m high, 5.6 m away) and columns ~35-65.
  for (int v = 38; v <= 46; v += 2) {
    for (int u = 36; u <= 64; u += 4) {
      const int i = v * frame.width + u;
      ASSERT_EQ(className(s.world, frame.primitive[i]), "wall") << u << "," << v;
      // Independent reconstruction: the pixel's ray meets the wall's face y = 5.9.
      const Eigen::Vector3d ray_optical((u + 0.5 - camera.cx()) / camera.fx(),
                                        (v + 0.5 - camera.cy()) / camera.fy(), 1.0);
      const Eigen::Vector3d d = optical.linear() * ray_optical;  // z_optical = 1 per unit
      const double scale = (5.9 - optical.translation().y()) / d.y();
      EXPECT_NEAR(frame.depth[i], scale, 0.01) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40);
  // Wall pixels keep the wall's magenta hue (0.85, 0.12, 0.7) in shade and haze.
  const int wall = 42 * frame.width + 50;
  const int r = frame.rgb[3 * wall], g = frame.rgb[3 * wall + 1], b = frame.rgb[3 * wall + 2];
  EXPECT_GT(r, 2 * g);
  EXPECT_GT(b, 2 * g);
}

TEST(Camera, SkyIsInfiniteDepthAndGroundIsFinite) {
  TinyScene s;
  const Camera camera(s.world.spec().sim.camera);
  CameraFrame frame;
  camera.render(s.scene, poseAt(s.world, -8.0, -2.0, M_PI), frame);  // facing the open edge
  EXPECT_TRUE(std::isinf(frame.depth[0]));
  EXPECT_EQ(frame.primitive[0], RayHit::kMiss);
  const int bottom = 99 * frame.width + 50;
  EXPECT_EQ(frame.primitive[bottom], RayHit::kTerrain);
  EXPECT_GT(frame.depth[bottom], 0.3f);
  EXPECT_LT(frame.depth[bottom], 2.0f);
}

TEST(Lidar, ReturnsHitTheTreeTrunkAndTheGrass) {
  TinyScene s;
  const Lidar lidar(s.world.spec().sim.lidar);
  const Eigen::Isometry3d base = poseAt(s.world, 0.0, 0.0, 0.0);
  LidarScan scan;
  lidar.scan(s.scene, base, scan);
  ASSERT_FALSE(scan.points.empty());
  const Eigen::Isometry3d sensor = base * lidar.sensorInBase();
  int trunk = 0, grass = 0;
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    const Eigen::Vector3d p = sensor * scan.points[k].cast<double>();
    const std::string& name = className(s.world, scan.primitive[k]);
    EXPECT_LE(scan.points[k].norm(), 25.0f + 1e-3f);
    if (name == "tree" && p.z() < 2.5) {
      ++trunk;  // on the trunk's surface: 0.25 m from its axis (10-gon: >= 0.238)
      EXPECT_NEAR(std::hypot(p.x() - 5.0, p.y() - 3.0), 0.245, 0.01);
    }
    if (name == "tall_grass") {
      ++grass;
      EXPECT_LT(p.x(), -2.5);
      EXPECT_LT(p.z(), 0.81);
    }
  }
  EXPECT_GT(trunk, 3);
  EXPECT_GT(grass, 3);
}

TEST(Lidar, BeamGeometryFollowsTheSpec) {
  TinyScene s;
  LidarSpec spec = s.world.spec().sim.lidar;
  const Lidar lidar(spec);
  LidarScan scan;
  lidar.scan(s.scene, poseAt(s.world, -8.0, 8.0, 0.0), scan);
  // Down to the ground, the lower beams return all around; the upper ones where they
  // meet the tree or the wall.
  ASSERT_GT(scan.points.size(), static_cast<std::size_t>(spec.horizontal_samples));
  std::set<int> rings;
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    const double elevation = std::asin(scan.points[k].z() / scan.points[k].norm()) * 180 / M_PI;
    const double expected = spec.vfov_min_deg + scan.ring[k] *
                                                    (spec.vfov_max_deg - spec.vfov_min_deg) /
                                                    (spec.beams - 1);
    ASSERT_NEAR(elevation, expected, 1e-3);
    rings.insert(scan.ring[k]);
  }
  EXPECT_EQ(*rings.begin(), 0);  // the lowest beam
  EXPECT_GE(rings.size(), static_cast<std::size_t>(spec.beams / 2));
}

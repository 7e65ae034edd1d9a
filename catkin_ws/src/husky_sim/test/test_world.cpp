#include <gtest/gtest.h>

#include <cmath>

#include "husky_sim/ray_scene.hpp"
#include "husky_sim/world.hpp"

using namespace husky_sim;

namespace {

WorldSpec tiny() { return loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/tiny.yaml"); }

}  // namespace

TEST(Terrain, HeightFollowsTheHillAtVertices) {
  const World world(tiny(), 0);
  const Terrain& t = world.terrain();
  ASSERT_EQ(t.hills().size(), 1u);  // tiny.yaml: one hill at (7, -7), 3 m, s = 1.6 m
  EXPECT_NEAR(t.height(7.0, -7.0), 3.0, 1e-6);
  const double r = 2.0;  // on a vertex: exact Gaussian
  EXPECT_NEAR(t.height(7.0 + r, -7.0), 3.0 * std::exp(-r * r / (2 * 1.6 * 1.6)), 1e-5);
  EXPECT_NEAR(t.height(-5.0, 5.0), 0.0, 1e-6);
  EXPECT_NEAR(t.slope(-5.0, 5.0), 0.0, 1e-9);
  // The steepest flank of a Gaussian is 0.61 h / s: about 48.8 degrees here.
  EXPECT_NEAR(t.slope(7.0 - 1.6, -7.0), std::atan(3.0 / 1.6 * std::exp(-0.5)), 0.05);
}

TEST(Terrain, RaysHitTheSameGroundAsHeightQueries) {
  const World world(tiny(), 0);
  const RayScene scene(world);
  for (double x : {-9.3, 5.55, 6.1, 7.77, 8.4}) {
    for (double y : {-8.13, -6.9, -5.5, 2.2}) {
      const RayHit hit =
          scene.cast(Ray{Eigen::Vector3f(x, y, 10.f), -Eigen::Vector3f::UnitZ()}, kLidarMask, 20.f);
      if (hit.primitive != RayHit::kTerrain) continue;  // an object stands there
      EXPECT_NEAR(10.0 - hit.distance, world.terrain().height(x, y), 1e-4) << x << "," << y;
    }
  }
}

TEST(World, FixedObjectsStandWhereTheFileSays) {
  const World world(tiny(), 0);
  const WorldSpec& spec = world.spec();
  ASSERT_EQ(world.objects().size(), 1u + 1u + 1u + 16u);
  const ObjectInstance& tree = world.objects()[0];
  EXPECT_EQ(spec.classes[tree.class_index].name, "tree");
  EXPECT_DOUBLE_EQ(tree.position.x(), 5.0);
  EXPECT_EQ(tree.primitive_count, 2);
  const Primitive& canopy = world.primitives()[tree.first_primitive + 1];
  EXPECT_FALSE(canopy.rigid);  // collides: false
  EXPECT_NEAR(canopy.base.z(), 2.8, 1e-6);
  // Clearance and the ground-truth map see the trunk and the bush, not the canopy or grass.
  EXPECT_NEAR(world.rigidClearance(Eigen::Vector2d(5.0, 4.0)), 0.75, 1e-9);
  EXPECT_NEAR(world.rigidClearance(Eigen::Vector2d(3.0, 0.0)), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(world.rigidClearance(Eigen::Vector2d(-3.4, 0.0), 2.0), 2.0);
  const ObstacleMap map = world.obstacleMap(0.1);
  EXPECT_TRUE(map.at(Eigen::Vector2d(5.05, 3.05)));
  EXPECT_TRUE(map.at(Eigen::Vector2d(4.0, 0.0)));
  EXPECT_TRUE(map.at(Eigen::Vector2d(1.5, 6.0)));    // the wall
  EXPECT_FALSE(map.at(Eigen::Vector2d(5.0, 4.5)));   // under the canopy
  EXPECT_FALSE(map.at(Eigen::Vector2d(-3.6, 0.2)));  // grass
  // On a grid coarser than the 0.2 m wall, the wall still blocks every cell it touches.
  const ObstacleMap coarse = world.obstacleMap(0.25);
  for (double x = -1.9; x <= 1.9; x += 0.1) {
    EXPECT_TRUE(coarse.at(Eigen::Vector2d(x, 6.0))) << x;
  }
  EXPECT_FALSE(coarse.at(Eigen::Vector2d(0.0, 5.2)));  // 0.8 m in front of the wall
  EXPECT_EQ(world.rigidLabelNear(Eigen::Vector2d(4.6, 0.0), 0.2), "rigid obstacle");
  EXPECT_DOUBLE_EQ(world.speedFactor(Eigen::Vector2d(-3.4, 0.0), 0.3), 0.7);
  EXPECT_DOUBLE_EQ(world.speedFactor(Eigen::Vector2d(0.0, 0.0), 0.3), 1.0);
}

TEST(World, LayoutsAreSeeded) {
  const WorldSpec spec = loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml");
  const World a(spec, 11), b(spec, 11), c(spec, 12);
  ASSERT_EQ(a.primitives().size(), b.primitives().size());
  for (std::size_t k = 0; k < a.primitives().size(); ++k) {
    ASSERT_EQ(a.primitives()[k].base, b.primitives()[k].base);
  }
  EXPECT_NE(a.primitives().size() == c.primitives().size() &&
                a.primitives()[0].base == c.primitives()[0].base,
            true);
  // Every class is present in a default layout.
  std::vector<int> count(spec.classes.size(), 0);
  for (const ObjectInstance& o : a.objects()) ++count[o.class_index];
  for (std::size_t k = 0; k < count.size(); ++k) EXPECT_GT(count[k], 0) << spec.classes[k].name;
}

TEST(World, OutOfDistributionLayoutsAddToTheInDistributionOnes) {
  // Same layout seed: the same terrain and in-distribution objects, novel ones on top,
  // so that in and out of distribution differ only by what the learner never saw.
  for (const std::string suffix : {"", "_sparse"}) {
    const auto dir = std::string(HIP_WORLDS_DIR);
    const World in(loadWorldSpec(dir + "/in_distribution" + suffix + ".yaml"), 51);
    const World out(loadWorldSpec(dir + "/out_of_distribution" + suffix + ".yaml"), 51);
    ASSERT_GT(out.primitives().size(), in.primitives().size());
    for (std::size_t k = 0; k < in.primitives().size(); ++k) {
      ASSERT_EQ(in.primitives()[k].base, out.primitives()[k].base) << suffix << " " << k;
    }
  }
}

TEST(World, FreePositionsAreFree) {
  const World world(loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml"), 3);
  Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    Eigen::Vector2d p;
    ASSERT_TRUE(world.sampleFreePosition(rng, 1.0, 0.3, p));
    EXPECT_TRUE(world.insideGeofence(p));
    EXPECT_GE(world.rigidClearance(p), 1.0);
    EXPECT_LE(world.terrain().slope(p.x(), p.y()), 0.3);
  }
}

TEST(World, TheGlobalMapBlocksRigidPartsAndTheOutsideOfTheGeofence) {
  const World world(loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml"), 50);
  const ObstacleMap obstacles = world.obstacleMap(0.25), global = world.globalMap(0.25);
  ASSERT_EQ(global.data.size(), obstacles.data.size());
  int outside = 0;
  for (int j = 0; j < global.height; ++j) {
    for (int i = 0; i < global.width; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * global.width + i;
      const Eigen::Vector2d centre = global.origin + 0.25 * Eigen::Vector2d(i + 0.5, j + 0.5);
      const bool inside = world.insideGeofence(centre);
      outside += !inside;
      EXPECT_EQ(global.data[k], inside ? obstacles.data[k] : 1) << i << " " << j;
    }
  }
  EXPECT_GT(outside, 0);  // the terrain reaches beyond the geofence
}

TEST(World, TheStrongOraclesMapAlsoBlocksGroundSteeperThanItsLimit) {
  const World world(loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml"), 50);
  const ObstacleMap plain = world.globalMap(0.25), strong = world.globalMap(0.25, 20.0);
  ASSERT_EQ(strong.data.size(), plain.data.size());
  int steep = 0;
  for (int j = 0; j < strong.height; ++j) {
    for (int i = 0; i < strong.width; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * strong.width + i;
      const Eigen::Vector2d c = strong.origin + 0.25 * Eigen::Vector2d(i + 0.5, j + 0.5);
      const bool too_steep = world.groundSlope(c) > std::tan(20.0 * M_PI / 180.0);
      EXPECT_EQ(strong.data[k], plain.data[k] || too_steep ? 1 : 0) << i << " " << j;
      steep += too_steep && !plain.data[k];
    }
  }
  EXPECT_GT(steep, 0);  // the world's knolls reach 27-50 degrees
}

// The spatial index finds what a scan over every primitive finds: the clearance is the
// nearest blocking part's (capped), the speed factor the slowest overlapped passable
// part's, the label the nearest rigid part's (the first of equals in primitive order).
TEST(World, IndexedQueriesAgreeWithAScanOfEveryPrimitive) {
  const World world(loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml"), 52);
  const auto& prims = world.primitives();
  Rng rng(11);
  std::uniform_real_distribution<double> coord(-20.0, 20.0);
  int near_part = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    double clearance = 10.0, factor = 1.0;
    for (const Primitive& prim : prims) {
      const double ground = world.terrain().height(prim.base.x(), prim.base.y());
      if (prim.rigid && prim.base.z() - ground < World::kOverheadClearance)
        clearance = std::min(clearance, std::max(0.0, prim.footprintDistance(p)));
      const ObjectClassSpec& cls = world.spec().classes[prim.class_index];
      if (!cls.rigid && prim.footprintDistance(p) <= 0.3)
        factor = std::min(factor, cls.speed_factor);
    }
    near_part += clearance < 2.0;
    EXPECT_EQ(world.rigidClearance(p), clearance) << p.transpose();
    EXPECT_EQ(world.speedFactor(p, 0.3), factor) << p.transpose();
  }
  EXPECT_GT(near_part, 20);  // the points do come near parts
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "hip_costmap/traversability_map.hpp"

using namespace hip_costmap;

namespace {

// A robot at the origin of a flat world, LiDAR 0.75 m above the ground.
const Eigen::Vector3d kSensor(0.0, 0.0, 0.75);

Eigen::Isometry3d robotAt(double x, double y, double z = 0.165) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

// A flat ground disc of returns at z = 0, every 0.1 m out to `radius`.
void addGround(std::vector<Eigen::Vector3f>& pts, double radius, double z = 0.0) {
  for (double x = -radius; x <= radius; x += 0.1) {
    for (double y = -radius; y <= radius; y += 0.1) {
      if (std::hypot(x, y) <= radius && std::hypot(x, y) > 0.8) pts.emplace_back(x, y, z);
    }
  }
}

// A vertical wall of returns at x = wx, y in [y0, y1], z in [0, height].
void addWall(std::vector<Eigen::Vector3f>& pts, double wx, double y0, double y1, double height) {
  for (double y = y0; y <= y1 + 1e-9; y += 0.05) {
    for (double z = 0.05; z <= height + 1e-9; z += 0.05) pts.emplace_back(wx, y, z);
  }
}

// Cell index of world (x, y) in the map's grid.
int cellOf(const TraversabilityMap& map, double x, double y) {
  const Eigen::Vector2d o = map.origin();
  const int i = static_cast<int>(std::floor((x - o.x()) / map.resolution()));
  const int j = static_cast<int>(std::floor((y - o.y()) / map.resolution()));
  return j * map.cells() + i;
}

CostmapParams smallParams() {
  CostmapParams p;
  p.size = 20.0;
  return p;
}

}  // namespace

TEST(TraversabilityMap, AWallOfPointsGivesLethalCellsExactlyThere) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 6.0);
  addWall(pts, 3.05, -1.0, 1.0, 1.0);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  for (double y = -0.95; y <= 0.95; y += 0.1) {
    EXPECT_EQ(map.obstacles()[cellOf(map, 3.05, y)], 1) << y;
    EXPECT_EQ(map.raw()[cellOf(map, 3.05, y)], kLethalCost) << y;
  }
  // Nothing else is an obstacle: the flat ground is not.
  int count = 0;
  for (std::uint8_t o : map.obstacles()) count += o;
  EXPECT_EQ(count, 20 + 1);  // the wall's 2 m in 0.1 m cells (both ends inclusive)
  EXPECT_EQ(map.obstacles()[cellOf(map, 2.0, 0.0)], 0);
  EXPECT_EQ(map.obstacles()[cellOf(map, 4.0, 3.0)], 0);
}

TEST(TraversabilityMap, InflationFollowsTheFormulaAroundTheWall) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 6.0);
  addWall(pts, 3.05, -1.0, 1.0, 1.0);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  const InflationParams& inf = map.params().inflation;
  for (int k = 1; k <= 6; ++k) {  // cells k*0.1 m in front of the wall's middle
    const double d = k * 0.1;
    EXPECT_EQ(map.raw()[cellOf(map, 3.05 - d, 0.05)], inflationCost(d, inf)) << d;
  }
}

TEST(TraversabilityMap, PointsOutsideTheHeightBandAreIgnored) {
  CostmapParams p = smallParams();
  p.band_min = 0.25;
  p.band_max = 1.0;
  TraversabilityMap map(p);
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 6.0);
  for (double y = -1; y <= 1; y += 0.05) {
    pts.emplace_back(2.05, y, 0.12);  // a kerb below the band
    pts.emplace_back(4.05, y, 2.5);   // a canopy above it
    pts.emplace_back(5.05, y, 0.6);   // in it
  }
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  EXPECT_EQ(map.obstacles()[cellOf(map, 2.05, 0.0)], 0);
  EXPECT_EQ(map.obstacles()[cellOf(map, 4.05, 0.0)], 0);
  EXPECT_EQ(map.obstacles()[cellOf(map, 5.05, 0.0)], 1);
}

TEST(TraversabilityMap, AHillIsNotAnObstacle) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  // Ground rising at 25 degrees from x = 2 m, seen densely.
  for (double x = -6; x <= 8; x += 0.05) {
    for (double y = -3; y <= 3; y += 0.1) {
      if (std::hypot(x, y) < 0.8) continue;
      pts.emplace_back(x, y, x > 2 ? std::tan(25 * M_PI / 180) * (x - 2) : 0.0);
    }
  }
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  // Every cell of the grid was judged (the loop below sees them all), none an obstacle.
  ASSERT_EQ(map.obstacles().size(), static_cast<std::size_t>(map.cells()) * map.cells());
  int count = 0;
  for (std::uint8_t o : map.obstacles()) count += o;
  EXPECT_EQ(count, 0);
}

TEST(TraversabilityMap, ASlopeSteeperThanMaxSlopeIsAnObstacleAndAGentleOneIsNot) {
  // Ground rising at 12 degrees from x = 2 m to x = 4 m, then at 35 degrees.
  auto height = [](double x) {
    const double gentle = std::tan(12 * M_PI / 180), steep = std::tan(35 * M_PI / 180);
    if (x <= 2) return 0.0;
    if (x <= 4) return gentle * (x - 2);
    return gentle * 2 + steep * (x - 4);
  };
  std::vector<Eigen::Vector3f> pts;
  for (double x = -6; x <= 7; x += 0.05) {
    for (double y = -3; y <= 3; y += 0.1) {
      if (std::hypot(x, y) >= 0.8) pts.emplace_back(x, y, height(x));
    }
  }
  CostmapParams params = smallParams();
  params.max_slope = 22.0;
  TraversabilityMap map(params);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  EXPECT_EQ(map.obstacles()[cellOf(map, 3.0, 0.0)], 0);   // 12 degrees
  EXPECT_EQ(map.obstacles()[cellOf(map, -3.0, 1.0)], 0);  // flat
  EXPECT_EQ(map.obstacles()[cellOf(map, 5.5, 0.0)], 1);   // 35 degrees
  EXPECT_EQ(map.obstacles()[cellOf(map, 5.5, -2.0)], 1);
  // (Off by default: AHillIsNotAnObstacle.)
}

TEST(TraversabilityMap, AClearedObstacleDisappearsAfterRaysPassThroughIt) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> with_box;
  addGround(with_box, 6.0);
  addWall(with_box, 3.05, -0.3, 0.3, 0.6);
  map.insertScan(with_box, kSensor, robotAt(0, 0));
  map.updateGrid();
  ASSERT_EQ(map.obstacles()[cellOf(map, 3.05, 0.0)], 1);
  // The box is gone: rays now reach the ground behind it, through where it stood.
  std::vector<Eigen::Vector3f> without;
  addGround(without, 6.0);
  for (double y = -0.5; y <= 0.5; y += 0.02) {
    for (double z = 0.0; z <= 0.7; z += 0.05) without.emplace_back(6.0, y, z);  // a far wall
  }
  int scans = 0;
  while (map.obstacles()[cellOf(map, 3.05, 0.0)] && scans < 10) {
    map.insertScan(without, kSensor, robotAt(0, 0));
    map.updateGrid();
    ++scans;
  }
  EXPECT_EQ(map.obstacles()[cellOf(map, 3.05, 0.0)], 0);
  EXPECT_LE(scans, 3);  // log-odds: a hit +0.85, each miss -0.41
}

TEST(TraversabilityMap, UnknownCellsAreMarkedAndSeenCellsAreNot) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 4.0);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  EXPECT_EQ(map.raw()[cellOf(map, 2.0, 1.0)], kFreeCost);
  EXPECT_EQ(map.raw()[cellOf(map, 8.0, 8.0)], kUnknownCost);
}

TEST(TraversabilityMap, EmptyAndNanCloudsAreHandled) {
  TraversabilityMap map(smallParams());
  ScanStats s = map.insertScan({}, kSensor, robotAt(0, 0));
  EXPECT_EQ(s.points, 0u);
  map.updateGrid();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  s = map.insertScan({{nan, 0, 0}, {1, inf, 0}, {nan, nan, nan}}, kSensor, robotAt(0, 0));
  EXPECT_EQ(s.dropped_invalid, 3u);
  EXPECT_EQ(s.hits, 0u);
  map.updateGrid();
  ASSERT_EQ(map.cost().data.size(), static_cast<std::size_t>(map.cells()) * map.cells());
  for (float c : map.cost().data) ASSERT_TRUE(std::isfinite(c));
  // A NaN sensor origin drops the whole cloud instead of corrupting the map.
  s = map.insertScan({{1, 0, 0}}, Eigen::Vector3d(nan, 0, 0), robotAt(0, 0));
  EXPECT_EQ(s.dropped_invalid, 1u);
}

TEST(TraversabilityMap, ReturnsOnTheRobotItselfAreDropped) {
  TraversabilityMap map(smallParams());
  const ScanStats s = map.insertScan({{0.3f, 0.1f, 0.4f}, {-0.4f, -0.2f, 0.2f}, {3.0f, 0.f, 0.5f}},
                                     kSensor, robotAt(0, 0));
  EXPECT_EQ(s.dropped_self, 2u);
  EXPECT_EQ(s.hits, 1u);
}

TEST(TraversabilityMap, TheGridFollowsTheRobot) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  addWall(pts, 3.05, -1.0, 1.0, 1.0);
  addGround(pts, 6.0);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  const Eigen::Vector2d before = map.origin();
  // 5 m on: the grid recentres, and the wall (now behind) is still in the map.
  map.insertScan({}, kSensor + Eigen::Vector3d(5, 0, 0), robotAt(5, 0));
  map.updateGrid();
  EXPECT_NEAR(map.origin().x() - before.x(), 5.0, 0.11);
  EXPECT_EQ(map.obstacles()[cellOf(map, 3.05, 0.0)], 1);
}

TEST(TraversabilityMap, ClearForgetsEverythingObserved) {
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> pts;
  addWall(pts, 3.05, -1.0, 1.0, 1.0);
  addGround(pts, 6.0);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.updateGrid();
  ASSERT_EQ(map.obstacles()[cellOf(map, 3.05, 0.0)], 1);
  map.clear();
  EXPECT_EQ(map.voxels(), 0u);
  map.updateGrid();
  int obstacles = 0, unknown = 0;
  for (std::uint8_t o : map.obstacles()) obstacles += o;
  for (std::uint8_t r : map.raw()) unknown += r == kUnknownCost;
  EXPECT_EQ(obstacles, 0);
  EXPECT_EQ(unknown, map.cells() * map.cells());
  // A new episode elsewhere builds its own map.
  std::vector<Eigen::Vector3f> ground;
  addGround(ground, 6.0);
  for (auto& p : ground) p += Eigen::Vector3f(10.f, 0.f, 0.f);
  map.insertScan(ground, kSensor + Eigen::Vector3d(10, 0, 0), robotAt(10, 0));
  map.updateGrid();
  EXPECT_EQ(map.raw()[cellOf(map, 13.0, 0.0)], kFreeCost);
}

TEST(TraversabilityMap, TheOctreeKeepsOnlyARollingWindow) {
  // size 20 m, window_margin 5 m: voxels farther than 15 m from the grid centre go.
  TraversabilityMap map(smallParams());
  std::vector<Eigen::Vector3f> wall;
  addWall(wall, 3.05, -1.0, 1.0, 1.0);
  map.insertScan(wall, kSensor, robotAt(0, 0));
  auto driveTo = [&](double x) {
    std::vector<Eigen::Vector3f> ground;
    addGround(ground, 6.0);
    for (auto& p : ground) p += Eigen::Vector3f(static_cast<float>(x), 0.f, 0.f);
    map.insertScan(ground, kSensor + Eigen::Vector3d(x, 0, 0), robotAt(x, 0));
  };
  // Unbounded, the trail of ground would grow ~700 voxels per metre (220,000 at 300 m).
  std::size_t at60 = 0, peak = 0;
  for (double x = 1.0; x <= 300.0; x += 1.0) {
    driveTo(x);
    if (x == 60.0) at60 = map.voxels();
    peak = std::max(peak, map.voxels());
  }
  EXPECT_GT(at60, 0u);
  EXPECT_LE(peak, 2 * at60);
  // Back at the start, the wall seen 300 m ago has been forgotten, not kept.
  map.insertScan({}, kSensor, robotAt(0, 0));
  map.updateGrid();
  EXPECT_EQ(map.obstacles()[cellOf(map, 3.05, 0.0)], 0);
}

TEST(TraversabilityMap, TheOctreeStaysWithinItsNodeBudget) {
  CostmapParams params = smallParams();
  params.max_octree_nodes = 25000;  // one 6-m scan of ground is ~15,000 nodes
  TraversabilityMap map(params);
  std::size_t peak = 0, before = 0;
  int crops = 0;
  for (double x = 0.0; x <= 60.0; x += 1.0) {
    std::vector<Eigen::Vector3f> pts;
    addGround(pts, 6.0);
    addWall(pts, 3.05, -1.0, 1.0, 1.0);  // always 3 m ahead
    for (auto& p : pts) p += Eigen::Vector3f(static_cast<float>(x), 0.f, 0.f);
    map.insertScan(pts, kSensor + Eigen::Vector3d(x, 0, 0), robotAt(x, 0));
    peak = std::max(peak, map.octreeNodes());
    if (map.octreeNodes() < before) {
      ++crops;
      // What the robot sees now survives the crop; the trail 9 m behind reads
      // unknown again rather than seen free.
      map.updateGrid();
      EXPECT_EQ(map.obstacles()[cellOf(map, x + 3.05, 0.0)], 1) << x;
      EXPECT_NE(map.raw()[cellOf(map, x + 1.5, 3.0)], kUnknownCost) << x;
      EXPECT_EQ(map.raw()[cellOf(map, x - 9.0, 3.0)], kUnknownCost) << x;
    }
    before = map.octreeNodes();
  }
  // Unbounded (the rolling window alone) the trail would hold ~88,000 nodes here.
  EXPECT_LE(peak, 25000u);
  EXPECT_GE(crops, 2);
}

TEST(TraversabilityMap, TheFastUpdateAgreesWithPlainOctomapInsertion) {
  // A fixed scene scanned from seven poses: ground, a wall, a rock, and a post that
  // stands in the first scan only (the later rays through it must clear it in both).
  const CostmapParams params = smallParams();
  TraversabilityMap map(params);
  octomap::OcTree plain(params.resolution);
  plain.setProbHit(params.prob_hit);
  plain.setProbMiss(params.prob_miss);
  plain.setClampingThresMin(params.clamp_min);
  plain.setClampingThresMax(params.clamp_max);
  plain.setOccupancyThres(params.occupancy_threshold);
  for (int k = 0; k < 7; ++k) {
    const double x = 0.25 * k;
    std::vector<Eigen::Vector3f> pts;
    addGround(pts, 8.0);
    for (auto& p : pts) p += Eigen::Vector3f(static_cast<float>(x), 0.f, 0.f);
    addWall(pts, 4.05, -1.5, 1.5, 1.0);
    for (double rx = -2.3; rx <= -1.7; rx += 0.05) {  // a rock, 0.6 m high
      for (double rz = 0.05; rz <= 0.6; rz += 0.05) pts.emplace_back(rx, 2.0, rz);
    }
    if (k == 0) {
      for (double pz = 0.05; pz <= 0.8; pz += 0.05) pts.emplace_back(2.05, 0.55, pz);
    }
    const Eigen::Vector3d sensor = kSensor + Eigen::Vector3d(x, 0, 0);
    map.insertScan(pts, sensor, robotAt(x, 0));
    octomap::Pointcloud cloud;
    for (const auto& p : pts) cloud.push_back(p.x(), p.y(), p.z());
    plain.insertPointCloud(cloud, octomap::point3d(sensor.x(), sensor.y(), sensor.z()),
                           params.max_range);
  }
  map.updateGrid();
  const std::vector<std::uint8_t> ours = map.obstacles(), theirs = map.obstaclesOf(plain);
  std::size_t same = 0, both = 0, either = 0;
  for (std::size_t c = 0; c < ours.size(); ++c) {
    same += ours[c] == theirs[c];
    both += ours[c] && theirs[c];
    either += ours[c] || theirs[c];
  }
  ASSERT_GT(either, 0u);
  const double agreement = static_cast<double>(same) / ours.size();
  const double iou = static_cast<double>(both) / either;
  std::printf("agreement %.4f iou %.3f (obstacle cells: ours %zu, plain %zu)\n", agreement, iou,
              static_cast<std::size_t>(std::count(ours.begin(), ours.end(), 1)),
              static_cast<std::size_t>(std::count(theirs.begin(), theirs.end(), 1)));
  EXPECT_GE(agreement, 0.98);  // make bench-costmap's target on a real drive
  EXPECT_GE(iou, 0.9);
  // The wall and the rock are obstacles in both; the post is cleared in both.
  EXPECT_EQ(ours[cellOf(map, 4.05, 0.0)], 1);
  EXPECT_EQ(ours[cellOf(map, -2.0, 2.0)], 1);
  EXPECT_EQ(ours[cellOf(map, 2.05, 0.55)], 0);
  EXPECT_EQ(theirs[cellOf(map, 2.05, 0.55)], 0);
}

namespace {

// A classifier that calls every cell within `range` m passable (P(rigid) = sigmoid(-10)).
std::shared_ptr<const GrassClassifier> everythingPassable(double range) {
  const std::string path = ::testing::TempDir() + "all_passable.txt";
  std::ofstream out(path);
  out << "hip_grass_classifier 1\nfeatures";
  for (const char* name : cellFeatureNames()) out << " " << name;
  out << "\nrange " << range << "\nthreshold 0.5\nbaseline -10\ntrees 1\nnodes 1\n-1 0 0 0 0\n";
  out.close();
  return GrassClassifier::load(path);
}

}  // namespace

TEST(TraversabilityMap, TheGrassClassifierFreesOnlyBandCellsWithinItsRange) {
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 8.0);
  addWall(pts, 2.05, -0.5, 0.5, 0.8);   // within 3 m
  addWall(pts, -5.05, -0.5, 0.5, 0.8);  // beyond
  TraversabilityMap plain(smallParams()), classified(smallParams());
  for (TraversabilityMap* map : {&plain, &classified}) {
    map->insertScan(pts, kSensor, robotAt(0, 0));
  }
  classified.setGrassClassifier(everythingPassable(3.0));
  plain.updateGrid();
  classified.updateGrid();
  const int near = cellOf(plain, 2.05, 0.0), far = cellOf(plain, -5.05, 0.0);
  EXPECT_EQ(plain.obstacles()[near], 1);
  EXPECT_EQ(plain.raw()[near], kLethalCost);
  EXPECT_EQ(classified.obstacles()[near], 0);
  EXPECT_EQ(classified.passable()[near], 1);
  EXPECT_EQ(classified.raw()[near], kFreeCost);  // and no inflation around it
  EXPECT_EQ(classified.obstacles()[far], 1);     // out of range: still an obstacle
  EXPECT_EQ(classified.passable()[far], 0);
  // What it read: the near wall's cells, every one within range, with its features.
  std::vector<int> cells;
  std::vector<float> features;
  classified.cellFeatures(3.0, cells, features);
  ASSERT_FALSE(cells.empty());
  EXPECT_NE(std::find(cells.begin(), cells.end(), near), cells.end());
  EXPECT_EQ(std::find(cells.begin(), cells.end(), far), cells.end());
  EXPECT_EQ(features.size(), cells.size() * kCellFeatures);
  // Unset again, the grid is the plain one.
  classified.setGrassClassifier(nullptr);
  classified.updateGrid();
  EXPECT_EQ(classified.raw(), plain.raw());
}

TEST(TraversabilityMap, GrassMemoryKeepsAVerdictOnceTheCellIsOutOfRange) {
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 8.0);
  addWall(pts, 2.05, -0.5, 0.5, 0.8);  // 2 m from the first pose, 5 m from the second
  CostmapParams remembering = smallParams();
  remembering.grass_memory = 1.0;
  TraversabilityMap forgetful(smallParams()), memory(remembering);
  const Eigen::Vector3d away = kSensor + Eigen::Vector3d(-3.0, 0.0, 0.0);
  const std::vector<Eigen::Vector3f> nothing_new{Eigen::Vector3f(-3.0f, 1.0f, 0.0f)};
  for (TraversabilityMap* map : {&forgetful, &memory}) {
    map->setGrassClassifier(everythingPassable(3.0));
    map->insertScan(pts, kSensor, robotAt(0, 0));
    map->updateGrid();
    EXPECT_EQ(map->passable()[cellOf(*map, 2.05, 0.0)], 1);
    map->insertScan(nothing_new, away, robotAt(-3.0, 0));  // the wall now out of range
    map->updateGrid();
  }
  const int wall = cellOf(memory, 2.05, 0.0);
  EXPECT_EQ(forgetful.obstacles()[wall], 1);
  EXPECT_EQ(memory.obstacles()[wall], 0);
  EXPECT_EQ(memory.passable()[wall], 1);
  EXPECT_EQ(memory.raw()[wall], kFreeCost);
  // A reset forgets it.
  memory.clear();
  memory.insertScan(pts, away, robotAt(-3.0, 0));
  memory.updateGrid();
  EXPECT_EQ(memory.obstacles()[cellOf(memory, 2.05, 0.0)], 1);
}

TEST(TraversabilityMap, BeyondTheNearRangeOnlyTheStricterThresholdFreesACell) {
  ASSERT_STREQ(cellFeatureNames()[kRangeFeature], "range");
  std::vector<Eigen::Vector3f> pts;
  addGround(pts, 8.0);
  addWall(pts, 1.05, -0.5, 0.5, 0.8);  // 1 m from the robot
  addWall(pts, 2.55, 1.5, 2.5, 0.8);   // about 3 m
  // everythingPassable's trees say P(rigid) = 1 / (1 + e^10), about 4.5e-5, everywhere.
  for (const double far_threshold : {1e-6, 1e-4}) {
    CostmapParams params = smallParams();
    params.grass_near_range = 2.0;
    params.grass_far_threshold = far_threshold;
    TraversabilityMap map(params);
    map.setGrassClassifier(everythingPassable(4.0));
    map.insertScan(pts, kSensor, robotAt(0, 0));
    map.updateGrid();
    EXPECT_EQ(map.passable()[cellOf(map, 1.05, 0.0)], 1) << far_threshold;
    EXPECT_EQ(map.passable()[cellOf(map, 2.55, 2.0)], far_threshold > 4.5e-5 ? 1 : 0)
        << far_threshold;
  }
  CostmapParams bad = smallParams();
  bad.grass_far_threshold = 1.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(TraversabilityMap, TheGrassClassifierLeavesSteepGroundAnObstacle) {
  // A 40 degree ramp from x = 1.5 m: its cells are slope obstacles, whatever the model.
  std::vector<Eigen::Vector3f> pts;
  for (double x = -4; x <= 4; x += 0.05) {
    for (double y = -2; y <= 2; y += 0.1) {
      const double z = x > 1.5 ? std::tan(40 * M_PI / 180) * (x - 1.5) : 0.0;
      if (std::hypot(x, y) >= 0.8) pts.emplace_back(x, y, z);
    }
  }
  CostmapParams params = smallParams();
  params.max_slope = 20.0;
  TraversabilityMap map(params);
  map.insertScan(pts, kSensor, robotAt(0, 0));
  map.setGrassClassifier(everythingPassable(5.0));
  map.updateGrid();
  EXPECT_EQ(map.obstacles()[cellOf(map, 2.5, 0.0)], 1);
}

TEST(CostmapParams, NamedAccessAndValidation) {
  CostmapParams p;
  setParam(p, "band_min", 0.4);
  setParam(p, "inflation_radius", 0.7);
  setParam(p, "alpha", 3.0);
  EXPECT_DOUBLE_EQ(p.band_min, 0.4);
  EXPECT_DOUBLE_EQ(p.inflation.inflation_radius, 0.7);
  EXPECT_DOUBLE_EQ(getParam(p, "alpha"), 3.0);
  EXPECT_THROW(setParam(p, "band_mn", 1.0), std::invalid_argument);
  p.band_max = 0.1;  // below band_min
  EXPECT_THROW(TraversabilityMap{p}, std::invalid_argument);
}

#include "hip_costmap/traversability_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hip_costmap/obstacle_layer.hpp"
#include "hip_costmap/ray_walk.hpp"

namespace hip_costmap {

namespace {

// Morton (Z-order) codes of keys: sorted by them, a scan's updates go through the
// voxel store in the order of its blocks.
std::uint64_t morton(const octomap::OcTreeKey& k) { return VoxelStore::codeOf(k); }
octomap::OcTreeKey keyOf(std::uint64_t code) { return VoxelStore::keyOf(code); }

}  // namespace

struct TraversabilityMap::ScanBuffers {
  struct RayEnd {
    Eigen::Vector3d end;
    bool hit;
  };
  std::vector<RayEnd> rays;
  std::vector<std::uint64_t> hit_codes;   // Morton codes of this scan's hit voxels
  std::vector<std::uint64_t> miss_codes;  // occupied voxels some ray crossed
  std::vector<Crossing> crossings;        // room for the walks' steps; the crossings first
  std::vector<std::uint64_t> scratch;     // for sorting codes
};

TraversabilityMap::~TraversabilityMap() = default;
TraversabilityMap::TraversabilityMap(TraversabilityMap&&) noexcept = default;
TraversabilityMap& TraversabilityMap::operator=(TraversabilityMap&&) noexcept = default;

TraversabilityMap::TraversabilityMap(const CostmapParams& params)
    : buffers_(std::make_unique<ScanBuffers>()), params_(params) {
  params_.validate();
  tree_ = makeTree();
  n_ = static_cast<int>(std::lround(params_.size / params_.resolution));
  tiles_ = (n_ + 7) / 8;
}

Eigen::Vector2d TraversabilityMap::origin() const {
  const auto& t = *tree_;
  // Corner of cell (0, 0): the lower edge of its voxel.
  return Eigen::Vector2d(t.keyToCoord(origin_key_[0]), t.keyToCoord(origin_key_[1])) -
         Eigen::Vector2d::Constant(0.5 * params_.resolution);
}

bool TraversabilityMap::cellOf(const octomap::OcTreeKey& key, int& i, int& j, int& level) const {
  i = static_cast<int>(key[0]) - origin_key_[0];
  j = static_cast<int>(key[1]) - origin_key_[1];
  level = static_cast<int>(key[2]) - zbase_key_;
  return i >= 0 && j >= 0 && i < n_ && j < n_ && level >= 0 && level < kColumnLevels;
}

void TraversabilityMap::markColumn(int i, int j) {
  const ColumnBits column = columns_[tiled(i, j)];
  top_[j * n_ + i] = column ? static_cast<std::uint8_t>(highestLevel(column)) : kNoLevel;
  bottom_[j * n_ + i] = column ? static_cast<std::uint8_t>(lowestLevel(column)) : kNoLevel;
}

void TraversabilityMap::setBit(const octomap::OcTreeKey& key, bool occupied) {
  int i, j, level;
  if (!cellOf(key, i, j, level)) return;
  ColumnBits& column = columns_[tiled(i, j)];
  if (occupied) {
    column |= ColumnBits(1) << level;
  } else {
    column &= ~(ColumnBits(1) << level);
  }
  markColumn(i, j);
}

void TraversabilityMap::fillColumns(const octomap::OcTree& tree,
                                    std::vector<ColumnBits>& columns) const {
  columns.assign(static_cast<std::size_t>(tiles_) * tiles_ * 64, 0);
  const double res = params_.resolution;
  const octomap::point3d lo(tree.keyToCoord(origin_key_[0]), tree.keyToCoord(origin_key_[1]),
                            tree.keyToCoord(zbase_key_));
  const octomap::point3d hi(lo.x() + (n_ - 1) * res, lo.y() + (n_ - 1) * res,
                            lo.z() + (kColumnLevels - 1) * res);
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    // A pruned leaf stands for a cube of voxels.
    const double half = 0.5 * it.getSize() - 0.5 * res;
    const octomap::point3d c = it.getCoordinate();
    const octomap::OcTreeKey k0 = tree.coordToKey(c - octomap::point3d(half, half, half));
    const octomap::OcTreeKey k1 = tree.coordToKey(c + octomap::point3d(half, half, half));
    for (int kx = k0[0]; kx <= k1[0]; ++kx) {
      for (int ky = k0[1]; ky <= k1[1]; ++ky) {
        for (int kz = k0[2]; kz <= k1[2]; ++kz) {
          const int i = kx - origin_key_[0], j = ky - origin_key_[1], level = kz - zbase_key_;
          if (i < 0 || j < 0 || i >= n_ || j >= n_ || level < 0 || level >= kColumnLevels) continue;
          columns[tiled(i, j)] |= ColumnBits(1) << level;
        }
      }
    }
  }
}

void TraversabilityMap::recenter(const Eigen::Vector3d& robot) {
  const auto& t = *tree_;
  const double half = 0.5 * n_ * params_.resolution;
  const octomap::OcTreeKey corner = t.coordToKey(octomap::point3d(
      robot.x() - half, robot.y() - half, robot.z() - 0.5 * kColumnLevels * params_.resolution));
  const std::array<int, 2> key{corner[0], corner[1]};
  // Keep what was observed where old and new grids overlap.
  std::vector<std::uint8_t> known(static_cast<std::size_t>(n_) * n_, 0);
  if (placed_) {
    const int dx = key[0] - origin_key_[0], dy = key[1] - origin_key_[1];
    for (int j = 0; j < n_; ++j) {
      const int oj = j + dy;
      if (oj < 0 || oj >= n_) continue;
      for (int i = 0; i < n_; ++i) {
        const int oi = i + dx;
        if (oi >= 0 && oi < n_) known[j * n_ + i] = known_[oj * n_ + oi];
      }
    }
  }
  origin_key_ = key;
  zbase_key_ = corner[2];
  centre_ = robot;
  placed_ = true;
  known_ = std::move(known);
  for (auto it = verdicts_.begin(); it != verdicts_.end();) {
    const int i = static_cast<int>(it->first >> 16) - key[0];
    const int j = static_cast<int>(it->first & 0xffffu) - key[1];
    it = (i < 0 || j < 0 || i >= n_ || j >= n_) ? verdicts_.erase(it) : std::next(it);
  }
  cropToWindow();
  refreshColumns();
}

void TraversabilityMap::refreshColumns() {
  // The store's occupied voxels on the grid (fillColumns' bounding box: the grid's cells
  // and levels).
  columns_.assign(static_cast<std::size_t>(tiles_) * tiles_ * 64, 0);
  const octomap::OcTree& tree = *tree_;
  voxels_.forEach([&](std::uint64_t code, float log_odds) {
    int i, j, level;
    if (log_odds >= tree.getOccupancyThresLog() && cellOf(keyOf(code), i, j, level))
      columns_[tiled(i, j)] |= ColumnBits(1) << level;
  });
  top_.assign(static_cast<std::size_t>(n_) * n_, kNoLevel);
  bottom_.assign(static_cast<std::size_t>(n_) * n_, kNoLevel);
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) markColumn(i, j);
  }
}

void TraversabilityMap::cropToWindow() {
  // Rebuilt, not pruned in place: octomap's deleteNode() frees a node without its
  // child array (an assertion in its destructor, a leak without). Rebuilding only
  // when the tree has doubled since the last crop keeps the cost amortised.
  const std::size_t nodes = voxels_.nodes();
  if (nodes <= std::max<std::size_t>(kMinCropNodes, 2 * kept_nodes_)) return;
  keepWithin(centre_, 0.5 * params_.size + params_.window_margin);
}

void TraversabilityMap::cropToBudget(const Eigen::Vector3d& robot) {
  // Leaves by their distance from the robot (either axis), in rings of kRing.
  constexpr double kRing = 0.5;  // m
  std::vector<std::size_t> rings;
  std::size_t leaves = 0;
  const octomap::OcTree& tree = *tree_;
  voxels_.forEach([&](std::uint64_t code, float) {
    const octomap::OcTreeKey k = keyOf(code);
    const double d = std::max(std::abs(tree.keyToCoord(k[0]) - robot.x()),
                              std::abs(tree.keyToCoord(k[1]) - robot.y()));
    const auto ring = static_cast<std::size_t>(d / kRing);
    if (ring >= rings.size()) rings.resize(ring + 1, 0);
    ++rings[ring];
    ++leaves;
  });
  // Half the budget, in leaves at this tree's ratio of leaves to nodes: the
  // tree then grows for a while before the next crop.
  const double target = 0.5 * params_.max_octree_nodes * static_cast<double>(leaves) /
                        static_cast<double>(std::max<std::size_t>(voxels_.nodes(), 1));
  std::size_t kept = 0, ring = 0;
  while (ring + 1 < rings.size() && kept + rings[ring] <= target) kept += rings[ring++];
  const double reach = std::max<double>(ring, 1) * kRing;
  keepWithin(robot, reach);
  // Cells beyond the kept voxels are unknown again, not seen free.
  const Eigen::Vector2d o = origin();
  const double res = params_.resolution;
  for (int j = 0; j < n_; ++j) {
    const double y = o.y() + (j + 0.5) * res;
    for (int i = 0; i < n_; ++i) {
      const double x = o.x() + (i + 0.5) * res;
      if (std::abs(x - robot.x()) > reach || std::abs(y - robot.y()) > reach)
        known_[j * n_ + i] = 0;
    }
  }
  refreshColumns();
}

void TraversabilityMap::keepWithin(const Eigen::Vector3d& centre, double reach) {
  // What rebuilding the octree with these leaves gives (their values as they are).
  const octomap::OcTree& tree = *tree_;
  const double half = 0.5 * tree.getNodeSize(tree.getTreeDepth());
  VoxelStore kept;
  voxels_.forEach([&](std::uint64_t code, float log_odds) {
    const octomap::OcTreeKey k = keyOf(code);
    if (std::abs(tree.keyToCoord(k[0]) - centre.x()) - half > reach ||
        std::abs(tree.keyToCoord(k[1]) - centre.y()) - half > reach) {
      return;
    }
    kept.set(tree, code, log_odds);
  });
  voxels_ = std::move(kept);
  kept_nodes_ = voxels_.nodes();
}

std::unique_ptr<octomap::OcTree> TraversabilityMap::makeTree() const {
  auto tree = std::make_unique<octomap::OcTree>(params_.resolution);
  tree->setProbHit(params_.prob_hit);
  tree->setProbMiss(params_.prob_miss);
  tree->setClampingThresMin(params_.clamp_min);
  tree->setClampingThresMax(params_.clamp_max);
  tree->setOccupancyThres(params_.occupancy_threshold);
  return tree;
}

void TraversabilityMap::clear() {
  tree_ = makeTree();
  voxels_.clear();
  kept_nodes_ = 0;
  placed_ = false;
  centre_.setZero();
  columns_.clear();
  top_.clear();
  bottom_.clear();
  known_.clear();
  obstacles_.clear();
  raw_.clear();
  ground_.clear();
  band_.clear();
  passable_.clear();
  verdicts_.clear();
  robot_xy_.setZero();
  cost_ = CostGrid{};
}

ScanStats TraversabilityMap::insertScan(const std::vector<Eigen::Vector3f>& points,
                                        const Eigen::Vector3d& sensor_origin,
                                        const Eigen::Isometry3d& robot_pose) {
  const Eigen::Vector3d robot = robot_pose.translation();
  if (robot.allFinite()) robot_xy_ = robot.head<2>();
  if (!placed_ ||
      (robot.head<2>() - centre_.head<2>()).cwiseAbs().maxCoeff() > params_.recenter_distance ||
      std::abs(robot.z() - centre_.z()) > params_.recenter_distance) {
    recenter(robot);
  }
  ScanStats stats;
  stats.points = points.size();
  if (!sensor_origin.allFinite()) {
    stats.dropped_invalid = points.size();
    return stats;
  }
  const Eigen::Isometry3d to_base = robot_pose.inverse();
  octomap::OcTree& tree = *tree_;
  std::vector<ScanBuffers::RayEnd>& rays = buffers_->rays;
  std::vector<std::uint64_t>& hit_codes = buffers_->hit_codes;
  std::vector<std::uint64_t>& miss_codes = buffers_->miss_codes;
  std::vector<Crossing>& crossings = buffers_->crossings;
  rays.clear();
  hit_codes.clear();
  miss_codes.clear();
  std::size_t count = 0;  // crossings
  for (const Eigen::Vector3f& pf : points) {
    if (!pf.allFinite()) {
      ++stats.dropped_invalid;
      continue;
    }
    const Eigen::Vector3d p = pf.cast<double>();
    const Eigen::Vector3d b = to_base * p;
    if (std::abs(b.x()) <= params_.footprint_x && std::abs(b.y()) <= params_.footprint_y &&
        b.z() >= params_.footprint_z_min && b.z() <= params_.footprint_z_max) {
      ++stats.dropped_self;
      continue;
    }
    const Eigen::Vector3d d = p - sensor_origin;
    const double range = d.norm();
    if (range < params_.min_range) {
      ++stats.dropped_near;
      continue;
    }
    const bool hit = range <= params_.max_range;
    rays.push_back(
        {hit ? p : Eigen::Vector3d(sensor_origin + d * (params_.max_range / range)), hit});
    octomap::OcTreeKey key;
    if (hit && tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), key)) {
      hit_codes.push_back(morton(key));
      ++stats.hits;
    }
  }
  sortCodes(hit_codes, buffers_->scratch);
  hit_codes.erase(std::unique(hit_codes.begin(), hit_codes.end()), hit_codes.end());

  // Misses: walk each ray over the grid's columns (2D DDA); where the ray passes
  // through the height of an occupied voxel, that voxel gets a miss.
  const double res = params_.resolution;
  const Eigen::Vector2d corner = origin();
  const double zbase = tree.keyToCoord(zbase_key_) - 0.5 * res;
  const double ceiling = robot.z() + params_.clearing_height;
  std::uint8_t* const known = known_.data();
  const std::uint8_t* const top = top_.data();
  const int n = n_;
  for (const ScanBuffers::RayEnd& ray : rays) {
    const Eigen::Vector3d o = sensor_origin;
    Eigen::Vector3d d = ray.end - sensor_origin;
    if (o.z() >= ceiling) continue;
    if (ray.end.z() > ceiling) d *= (ceiling - o.z()) / d.z();  // trace up to the ceiling only
    const Eigen::Vector3d end = o + d;
    const double gx = (o.x() - corner.x()) / res, gy = (o.y() - corner.y()) / res;
    const double ex = (end.x() - corner.x()) / res, ey = (end.y() - corner.y()) / res;
    int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gy));
    const int ie = static_cast<int>(std::floor(ex)), je = static_cast<int>(std::floor(ey));
    const int si = ex > gx ? 1 : -1, sj = ey > gy ? 1 : -1;
    const double dx = ex - gx, dy = ey - gy;
    const double tdx = dx != 0 ? std::abs(1.0 / dx) : INFINITY;
    const double tdy = dy != 0 ? std::abs(1.0 / dy) : INFINITY;
    double tx =
        dx != 0 ? ((si > 0 ? std::floor(gx) + 1 - gx : gx - std::floor(gx)) * tdx) : INFINITY;
    double ty =
        dy != 0 ? ((sj > 0 ? std::floor(gy) + 1 - gy : gy - std::floor(gy)) * tdy) : INFINITY;
    const double z0 = (o.z() - zbase) / res, dz = d.z() / res;
    const int steps = std::abs(ie - i) + std::abs(je - j);
    if (crossings.size() < count + steps + 1) crossings.resize(2 * (count + steps + 1));
    walkRay(i, j, si, sj, tx, ty, tdx, tdy, steps, z0, dz, n, known, top, crossings.data(), count);
  }
  for (std::size_t k = 0; k < count; ++k) {
    const Crossing& c = crossings[k];
    ColumnBits crossed = columns_[tiled(c.i, c.j)] & levelMask(c.la, c.lb);
    while (crossed) {
      const int level = lowestLevel(crossed);
      crossed &= crossed - 1;
      miss_codes.push_back(
          morton(octomap::OcTreeKey(static_cast<octomap::key_type>(origin_key_[0] + c.i),
                                    static_cast<octomap::key_type>(origin_key_[1] + c.j),
                                    static_cast<octomap::key_type>(zbase_key_ + level))));
    }
  }

  // One miss per crossed voxel per scan, and none where this scan also hit: the
  // rules of octomap's computeUpdate().
  sortCodes(miss_codes, buffers_->scratch);
  miss_codes.erase(std::unique(miss_codes.begin(), miss_codes.end()), miss_codes.end());
  for (const std::uint64_t code : miss_codes) {
    if (std::binary_search(hit_codes.begin(), hit_codes.end(), code)) continue;
    // isNodeOccupied(), on the log-odds
    if (voxels_.update(tree, code, /*hit=*/false) < tree.getOccupancyThresLog()) {
      setBit(keyOf(code), false);
      ++stats.cleared;
    }
  }
  for (const std::uint64_t code : hit_codes) {
    if (voxels_.update(tree, code, /*hit=*/true) >= tree.getOccupancyThresLog()) {
      setBit(keyOf(code), true);
    }
  }
  if (static_cast<double>(voxels_.nodes()) > params_.max_octree_nodes) cropToBudget(robot);
  return stats;
}

std::vector<std::uint8_t> TraversabilityMap::obstaclesOf(const octomap::OcTree& tree) const {
  std::vector<ColumnBits> columns;
  fillColumns(tree, columns);
  std::vector<std::uint8_t> lowest(columns.size(), kNoLevel), top(columns.size(), kNoLevel);
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const ColumnBits column = columns[tiled(i, j)];
      if (!column) continue;
      lowest[j * n_ + i] = static_cast<std::uint8_t>(lowestLevel(column));
      top[j * n_ + i] = static_cast<std::uint8_t>(highestLevel(column));
    }
  }
  return obstacleLayer(columns, lowest, top, n_, params_);
}

void TraversabilityMap::updateGrid() {
  if (!placed_) recenter(Eigen::Vector3d::Zero());
  band_ = bandObstacles(columns_, bottom_, top_, n_, params_, ground_);
  obstacles_ = band_;
  passable_.assign(obstacles_.size(), 0);
  if (grass_) {
    std::vector<int> cells;
    std::vector<float> features;
    cellFeatures(grass_->range(), cells, features);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const float* f = &features[k * kCellFeatures];
      const bool far = params_.grass_near_range > 0 && f[kRangeFeature] > params_.grass_near_range;
      const bool grass =
          grass_->rigidProbability(f) < (far ? params_.grass_far_threshold : grass_->threshold());
      if (grass) {
        obstacles_[cells[k]] = 0;
        passable_[cells[k]] = 1;
      }
      if (params_.grass_memory > 0) verdicts_[cellKey(cells[k] % n_, cells[k] / n_)] = grass;
    }
    if (params_.grass_memory > 0 && !verdicts_.empty()) {
      // Band cells out of range keep the verdict they had when last in range.
      std::vector<std::uint8_t> judged(obstacles_.size(), 0);
      for (const int c : cells) judged[c] = 1;
      for (int c = 0; c < n_ * n_; ++c) {
        if (!band_[c] || judged[c]) continue;
        const auto it = verdicts_.find(cellKey(c % n_, c / n_));
        if (it != verdicts_.end() && it->second) {
          obstacles_[c] = 0;
          passable_[c] = 1;
        }
      }
    }
  }
  if (params_.max_slope > 0) markSlopes(ground_, n_, params_, obstacles_);
  std::vector<std::uint8_t> marks(obstacles_.size());
  for (std::size_t c = 0; c < marks.size(); ++c) {
    marks[c] = obstacles_[c] ? kLethalCost : (known_[c] ? kFreeCost : kUnknownCost);
  }
  raw_ = inflate(marks, n_, n_, params_.resolution, params_.inflation);
  cost_ = normalize(raw_, n_, n_, origin(), params_.resolution, params_.normalization);
}

std::uint32_t TraversabilityMap::cellKey(int i, int j) const {
  // octomap's keys are 16 bits an axis
  return (static_cast<std::uint32_t>(origin_key_[0] + i) << 16) |
         static_cast<std::uint32_t>(origin_key_[1] + j);
}

void TraversabilityMap::setGrassClassifier(std::shared_ptr<const GrassClassifier> classifier) {
  grass_ = std::move(classifier);
}

void TraversabilityMap::cellFeatures(double range, std::vector<int>& cells,
                                     std::vector<float>& features) const {
  cells.clear();
  features.clear();
  if (band_.empty() || !(range > 0)) return;
  const double res = params_.resolution;
  const Eigen::Vector2d corner = origin();
  const int ci = static_cast<int>(std::floor((robot_xy_.x() - corner.x()) / res));
  const int cj = static_cast<int>(std::floor((robot_xy_.y() - corner.y()) / res));
  // The cells within range, and 6 more (the widest window's half) around them.
  const int r = static_cast<int>(std::ceil(range / res)) + 6;
  const int i0 = std::max(ci - r, 0), j0 = std::max(cj - r, 0);
  const int i1 = std::min(ci + r + 1, n_), j1 = std::min(cj + r + 1, n_);
  if (i0 >= i1 || j0 >= j1) return;
  PatchColumns p;
  p.w = i1 - i0;
  p.h = j1 - j0;
  const std::size_t size = static_cast<std::size_t>(p.w) * p.h;
  p.top.assign(size, 0.0f);
  p.occupied.assign(size, 0.0f);
  p.passed.assign(size, 0.0f);
  p.log_odds.assign(size, 0.0f);
  p.obstacle.assign(size, 0);
  const int lo = static_cast<int>(std::ceil(params_.band_min / res - 1e-9));
  const int hi = static_cast<int>(std::floor(params_.band_max / res + 1e-9));
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      const int c = j * n_ + i, pc = (j - j0) * p.w + (i - i0);
      p.obstacle[pc] = band_[c];
      if (ground_[c] == kNoLevel) continue;
      const ColumnBits occupied =
          columns_[tiled(i, j)] & levelMask(ground_[c] + lo, ground_[c] + hi);
      const int highest = highestLevel(occupied);
      if (highest >= 0) p.top[pc] = static_cast<float>((highest - ground_[c]) * res);
    }
  }
  // One pass over the voxels: per band level, occupied (its log-odds summed) or passed.
  const octomap::OcTree& tree = *tree_;
  const float threshold = tree.getOccupancyThresLog();
  voxels_.forEach([&](std::uint64_t code, float log_odds) {
    int i, j, level;
    if (!cellOf(keyOf(code), i, j, level) || i < i0 || j < j0 || i >= i1 || j >= j1) return;
    const int g = ground_[j * n_ + i];
    if (g == kNoLevel || level < g + lo || level > g + hi) return;
    const int pc = (j - j0) * p.w + (i - i0);
    if (log_odds >= threshold) {
      p.occupied[pc] += 1.0f;
      p.log_odds[pc] += log_odds;
    } else {
      p.passed[pc] += 1.0f;
    }
  });
  for (std::size_t c = 0; c < size; ++c) {
    if (p.occupied[c] > 0) p.log_odds[c] /= p.occupied[c];
  }
  std::vector<int> patch_cells;
  std::vector<float> ranges;
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      if (!band_[j * n_ + i]) continue;
      const double d = (corner + res * Eigen::Vector2d(i + 0.5, j + 0.5) - robot_xy_).norm();
      if (d > range) continue;
      cells.push_back(j * n_ + i);
      patch_cells.push_back((j - j0) * p.w + (i - i0));
      ranges.push_back(static_cast<float>(d));
    }
  }
  hip_costmap::cellFeatures(p, patch_cells, ranges, features);
}

}  // namespace hip_costmap

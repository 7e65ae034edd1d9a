#include "hip_costmap/traversability_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hip_costmap {

namespace {

constexpr std::uint8_t kNoGround = 255;  // == TraversabilityMap::kEmptyColumn

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("costmap parameters: " + what);
}

using Bits = unsigned __int128;
constexpr Bits kOne = 1;

// Bits [a, b] (inclusive, clamped to 0..127); empty when a > b.
Bits levelMask(int a, int b) {
  a = std::max(a, 0);
  b = std::min(b, 127);
  if (a > b) return 0;
  const Bits ones = b - a == 127 ? ~Bits(0) : ((kOne << (b - a + 1)) - 1);
  return ones << a;
}

int highestLevel(Bits bits) {
  const auto high = static_cast<std::uint64_t>(bits >> 64);
  if (high) return 127 - __builtin_clzll(high);
  const auto low = static_cast<std::uint64_t>(bits);
  return low ? 63 - __builtin_clzll(low) : -1;
}

int lowestLevel(Bits bits) {
  const auto low = static_cast<std::uint64_t>(bits);
  if (low) return __builtin_ctzll(low);
  const auto high = static_cast<std::uint64_t>(bits >> 64);
  return high ? 64 + __builtin_ctzll(high) : -1;
}

// Morton (Z-order) codes of keys: sorted by them, a scan's updates go through the
// voxel store in the order of its blocks.
std::uint64_t morton(const octomap::OcTreeKey& k) { return VoxelStore::codeOf(k); }
octomap::OcTreeKey keyOf(std::uint64_t code) { return VoxelStore::keyOf(code); }

// Sorts 48-bit codes (Morton codes of keys) as std::sort would, by bytes from the
// lowest (LSD radix sort), skipping the bytes all codes share: a scan's ~10^4
// codes lie in a few metres, so most of their high bytes are equal.
void sortCodes(std::vector<std::uint64_t>& codes, std::vector<std::uint64_t>& scratch) {
  constexpr int kBytes = 6;
  if (codes.size() < 64) {
    std::sort(codes.begin(), codes.end());
    return;
  }
  std::size_t count[kBytes][256] = {};
  for (const std::uint64_t c : codes) {
    for (int b = 0; b < kBytes; ++b) ++count[b][(c >> (8 * b)) & 0xff];
  }
  scratch.resize(codes.size());
  for (int b = 0; b < kBytes; ++b) {
    if (count[b][(codes[0] >> (8 * b)) & 0xff] == codes.size()) continue;  // all equal
    std::size_t offset[256];
    std::size_t sum = 0;
    for (int d = 0; d < 256; ++d) {
      offset[d] = sum;
      sum += count[b][d];
    }
    for (const std::uint64_t c : codes) scratch[offset[(c >> (8 * b)) & 0xff]++] = c;
    codes.swap(scratch);
  }
}

// Minimum over the (2r+1)^2 neighbourhood of each cell of an n x n grid, as a
// separable filter over a copy padded by r so the inner loops vectorise.
std::vector<std::uint8_t> minFilter(const std::vector<std::uint8_t>& in, int n, int r) {
  const int w = n + 2 * r;
  std::vector<std::uint8_t> padded(static_cast<std::size_t>(w) * w, kNoGround);
  for (int j = 0; j < n; ++j) std::copy_n(&in[j * n], n, &padded[(j + r) * w + r]);
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * n);  // w rows of n
  for (int j = 0; j < w; ++j) {
    const std::uint8_t* src = &padded[j * w];
    std::uint8_t* out = &rows[j * n];
    std::copy_n(src, n, out);
    for (int k = 1; k <= 2 * r; ++k) {
      for (int i = 0; i < n; ++i) out[i] = std::min(out[i], src[i + k]);
    }
  }
  std::vector<std::uint8_t> result(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    std::uint8_t* out = &result[j * n];
    std::copy_n(&rows[j * n], n, out);
    for (int k = 1; k <= 2 * r; ++k) {
      const std::uint8_t* src = &rows[(j + k) * n];
      for (int i = 0; i < n; ++i) out[i] = std::min(out[i], src[i]);
    }
  }
  return result;
}

// A 2D DDA's borders: along x at tx, tx + tdx, ..., along y at ty, ty + tdy, ...
// next() is the nearer, std::min(std::min(tx, ty), 1.0); step() moves past it and says
// whether it was along x (tx < ty). Which one is nearer is a coin toss on diagonal
// rays that a branch predictor loses, so with SSE2 the choice is a mask, not a branch:
// the same IEEE operations on the same values (tx + 0 is tx, as tx >= +0).
class BorderCrossings {
 public:
  BorderCrossings(double tx, double ty, double tdx, double tdy)
#if defined(__SSE2__)
      : tx_(_mm_set_sd(tx)), ty_(_mm_set_sd(ty)), tdx_(_mm_set_sd(tdx)), tdy_(_mm_set_sd(tdy)) {
  }
  // std::min(a, b) is b < a ? b : a, which is _mm_min_sd(b, a).
  double next() const { return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(1.0), _mm_min_sd(ty_, tx_))); }
  int step() {
    const __m128d along_x = _mm_cmplt_sd(tx_, ty_);
    tx_ = _mm_add_sd(tx_, _mm_and_pd(along_x, tdx_));
    ty_ = _mm_add_sd(ty_, _mm_andnot_pd(along_x, tdy_));
    return _mm_movemask_pd(along_x) & 1;
  }

 private:
  __m128d tx_, ty_, tdx_, tdy_;
#else
      : tx_(tx), ty_(ty), tdx_(tdx), tdy_(tdy) {
  }
  double next() const { return std::min(std::min(tx_, ty_), 1.0); }
  int step() {
    const bool along_x = tx_ < ty_;
    if (along_x) {
      tx_ += tdx_;
    } else {
      ty_ += tdy_;
    }
    return along_x;
  }

 private:
  double tx_, ty_, tdx_, tdy_;
#endif
};

// A cell where a ray comes down to the top of its column, and the levels it passes.
struct Crossing {
  int i, j, la, lb;
};

// One ray's walk over the grid's columns (2D DDA) from cell (i, j), `steps` cells,
// crossing cell borders along x at tx, tx + tdx, ... and along y at ty, ty + tdy, ...
// (ray parameter in [0, 1]), at height z0 + t dz (levels). Marks the cells of an n x n
// grid it passes as known and appends to `crossings` (room for every step) those where
// it comes down to the column's top. Kept apart from insertScan, whose many live values otherwise
// crowd this loop out of registers.
[[gnu::noinline]] void walkRay(int i, int j, int si, int sj, double tx, double ty, double tdx,
                               double tdy, int steps, double z0, double dz, int n,
                               std::uint8_t* known, const std::uint8_t* top, Crossing* crossings,
                               std::size_t& count) {
  // Height in levels above level 0 where the ray enters (za) and leaves (zb) each
  // cell (positive: level 0 lies far below the robot, so casts floor); a cell's
  // entry is the last one's exit.
  double za = z0 + 0.0 * dz;
  BorderCrossings border(tx, ty, tdx, tdy);
  for (int k = 0; k <= steps; ++k) {
    const double t1 = k == steps ? 1.0 : border.next();
    const double zb = z0 + t1 * dz;
    if (static_cast<unsigned>(i) < static_cast<unsigned>(n) &&
        static_cast<unsigned>(j) < static_cast<unsigned>(n)) {
      const int cell = j * n + i;
      known[cell] = 1;
      const int la = static_cast<int>(std::min(za, zb));
      const std::uint8_t column_top = top[cell];
      // Written always, kept where the ray comes down to the top: whether it does is
      // a coin toss on grass, and a branch on it costs more than the store.
      crossings[count] = {i, j, la, static_cast<int>(std::max(za, zb))};
      count += (column_top != kNoGround) & (la <= column_top);
    }
    za = zb;
    const int along_x = border.step();
    i += si & -along_x;
    j += sj & (along_x - 1);
  }
}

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

void CostmapParams::validate() const {
  require(resolution > 0.0 && std::isfinite(resolution), "resolution must be positive");
  require(min_range >= 0.0 && max_range > min_range, "need 0 <= min_range < max_range");
  require(clearing_height > 0.0, "clearing_height must be positive");
  require(prob_hit > 0.5 && prob_hit < 1.0, "prob_hit must be in (0.5, 1)");
  require(prob_miss > 0.0 && prob_miss < 0.5, "prob_miss must be in (0, 0.5)");
  require(clamp_min > 0.0 && clamp_min < occupancy_threshold && occupancy_threshold < clamp_max &&
              clamp_max < 1.0,
          "need 0 < clamp_min < occupancy_threshold < clamp_max < 1");
  require(footprint_x >= 0 && footprint_y >= 0 && footprint_z_min <= footprint_z_max,
          "footprint box is empty or negative");
  require(size >= 4 * resolution && size / resolution <= 4000, "size must span 4..4000 cells");
  require(recenter_distance >= 0 && recenter_distance < size / 4,
          "recenter_distance must be in [0, size/4)");
  require(window_margin >= recenter_distance && std::isfinite(window_margin),
          "window_margin must be finite and at least recenter_distance");
  require(max_octree_nodes >= 1000 && std::isfinite(max_octree_nodes),
          "max_octree_nodes must be at least 1000");
  require(band_min >= 0 && band_min < band_max, "need 0 <= band_min < band_max");
  require(band_max < 0.5 * 128 * resolution, "band_max must be below 64 voxels");
  require(ground_window >= 0 && ground_window < size / 4, "ground_window must be in [0, size/4)");
  require(overhang_window >= ground_window && overhang_window < size / 4,
          "overhang_window must be in [ground_window, size/4)");
  require(overhang_step > band_max, "overhang_step must exceed band_max");
  require(max_slope >= 0 && max_slope < 90, "max_slope must be in [0, 90) degrees");
  require(slope_baseline >= 2 * resolution && slope_baseline < size / 4,
          "slope_baseline must be in [2 * resolution, size/4)");
  inflation.validate();
  normalization.validate();
}

namespace {

// Every numeric parameter, by name: the one table the node and the Python module share.
std::vector<std::pair<std::string, double CostmapParams::*>> plainFields() {
  return {{"resolution", &CostmapParams::resolution},
          {"max_range", &CostmapParams::max_range},
          {"min_range", &CostmapParams::min_range},
          {"clearing_height", &CostmapParams::clearing_height},
          {"prob_hit", &CostmapParams::prob_hit},
          {"prob_miss", &CostmapParams::prob_miss},
          {"clamp_min", &CostmapParams::clamp_min},
          {"clamp_max", &CostmapParams::clamp_max},
          {"occupancy_threshold", &CostmapParams::occupancy_threshold},
          {"footprint_x", &CostmapParams::footprint_x},
          {"footprint_y", &CostmapParams::footprint_y},
          {"footprint_z_min", &CostmapParams::footprint_z_min},
          {"footprint_z_max", &CostmapParams::footprint_z_max},
          {"size", &CostmapParams::size},
          {"recenter_distance", &CostmapParams::recenter_distance},
          {"window_margin", &CostmapParams::window_margin},
          {"max_octree_nodes", &CostmapParams::max_octree_nodes},
          {"band_min", &CostmapParams::band_min},
          {"band_max", &CostmapParams::band_max},
          {"ground_window", &CostmapParams::ground_window},
          {"overhang_window", &CostmapParams::overhang_window},
          {"overhang_step", &CostmapParams::overhang_step},
          {"max_slope", &CostmapParams::max_slope},
          {"slope_baseline", &CostmapParams::slope_baseline}};
}

double* field(CostmapParams& p, const std::string& name) {
  for (const auto& [n, member] : plainFields()) {
    if (n == name) return &(p.*member);
  }
  if (name == "inscribed_radius") return &p.inflation.inscribed_radius;
  if (name == "inflation_radius") return &p.inflation.inflation_radius;
  if (name == "cost_scaling_factor") return &p.inflation.cost_scaling_factor;
  if (name == "alpha") return &p.normalization.alpha;
  if (name == "temperature") return &p.normalization.temperature;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& paramNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : plainFields()) n.push_back(f.first);
    for (const char* extra : {"inscribed_radius", "inflation_radius", "cost_scaling_factor",
                              "alpha", "temperature", "unknown_value", "grid_softmax"}) {
      n.emplace_back(extra);
    }
    return n;
  }();
  return names;
}

void setParam(CostmapParams& params, const std::string& name, double value) {
  if (name == "unknown_value") {
    params.normalization.unknown_value = static_cast<int>(std::lround(value));
    return;
  }
  if (name == "grid_softmax") {
    if (value != 0.0 && value != 1.0)
      throw std::invalid_argument("costmap parameters: grid_softmax must be 0 or 1");
    params.normalization.grid_softmax = value != 0.0;
    return;
  }
  double* f = field(params, name);
  if (!f) throw std::invalid_argument("costmap parameters: unknown parameter '" + name + "'");
  *f = value;
}

double getParam(const CostmapParams& params, const std::string& name) {
  if (name == "unknown_value") return params.normalization.unknown_value;
  if (name == "grid_softmax") return params.normalization.grid_softmax ? 1.0 : 0.0;
  const double* f = field(const_cast<CostmapParams&>(params), name);
  if (!f) throw std::invalid_argument("costmap parameters: unknown parameter '" + name + "'");
  return *f;
}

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
  return i >= 0 && j >= 0 && i < n_ && j < n_ && level >= 0 && level < kLevels;
}

void TraversabilityMap::markColumn(int i, int j) {
  const Bits column = columns_[tiled(i, j)];
  top_[j * n_ + i] = column ? static_cast<std::uint8_t>(highestLevel(column)) : kEmptyColumn;
  bottom_[j * n_ + i] = column ? static_cast<std::uint8_t>(lowestLevel(column)) : kEmptyColumn;
}

void TraversabilityMap::setBit(const octomap::OcTreeKey& key, bool occupied) {
  int i, j, level;
  if (!cellOf(key, i, j, level)) return;
  Bits& column = columns_[tiled(i, j)];
  if (occupied) {
    column |= kOne << level;
  } else {
    column &= ~(kOne << level);
  }
  markColumn(i, j);
}

void TraversabilityMap::fillColumns(const octomap::OcTree& tree, std::vector<Bits>& columns) const {
  columns.assign(static_cast<std::size_t>(tiles_) * tiles_ * 64, 0);
  const double res = params_.resolution;
  const octomap::point3d lo(tree.keyToCoord(origin_key_[0]), tree.keyToCoord(origin_key_[1]),
                            tree.keyToCoord(zbase_key_));
  const octomap::point3d hi(lo.x() + (n_ - 1) * res, lo.y() + (n_ - 1) * res,
                            lo.z() + (kLevels - 1) * res);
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
          if (i < 0 || j < 0 || i >= n_ || j >= n_ || level < 0 || level >= kLevels) continue;
          columns[tiled(i, j)] |= kOne << level;
        }
      }
    }
  }
}

void TraversabilityMap::recenter(const Eigen::Vector3d& robot) {
  const auto& t = *tree_;
  const double half = 0.5 * n_ * params_.resolution;
  const octomap::OcTreeKey corner = t.coordToKey(octomap::point3d(
      robot.x() - half, robot.y() - half, robot.z() - 0.5 * kLevels * params_.resolution));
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
      columns_[tiled(i, j)] |= kOne << level;
  });
  top_.assign(static_cast<std::size_t>(n_) * n_, kEmptyColumn);
  bottom_.assign(static_cast<std::size_t>(n_) * n_, kEmptyColumn);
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
  cost_ = CostGrid{};
}

ScanStats TraversabilityMap::insertScan(const std::vector<Eigen::Vector3f>& points,
                                        const Eigen::Vector3d& sensor_origin,
                                        const Eigen::Isometry3d& robot_pose) {
  const Eigen::Vector3d robot = robot_pose.translation();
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
    Bits crossed = columns_[tiled(c.i, c.j)] & levelMask(c.la, c.lb);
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

std::vector<std::uint8_t> TraversabilityMap::obstaclesFrom(
    const std::vector<Bits>& columns, const std::vector<std::uint8_t>& lowest,
    const std::vector<std::uint8_t>& top) const {
  const std::size_t cells = static_cast<std::size_t>(n_) * n_;
  // Local ground: the lowest level within ground_window. Where that is far above
  // the lowest level within overhang_window, the column sees only an overhang (a
  // canopy whose ground the LiDAR did not reach) and the wider ground counts.
  const double res = params_.resolution;
  const std::vector<std::uint8_t> near =
      minFilter(lowest, n_, static_cast<int>(std::lround(params_.ground_window / res)));
  const std::vector<std::uint8_t> wide =
      minFilter(lowest, n_, static_cast<int>(std::lround(params_.overhang_window / res)));
  const int step = static_cast<int>(std::lround(params_.overhang_step / res));
  std::vector<std::uint8_t> ground(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    ground[c] = (near[c] != kNoGround && wide[c] != kNoGround && near[c] - wide[c] > step)
                    ? wide[c]
                    : near[c];
  }
  const int lo = static_cast<int>(std::ceil(params_.band_min / params_.resolution - 1e-9));
  const int hi = static_cast<int>(std::floor(params_.band_max / params_.resolution + 1e-9));
  std::vector<std::uint8_t> obstacles(cells, 0);
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const int c = j * n_ + i;
      // Only columns reaching into the band are loaded.
      if (ground[c] == kNoGround || top[c] == kEmptyColumn || top[c] < ground[c] + lo) continue;
      obstacles[c] = (columns[tiled(i, j)] & levelMask(ground[c] + lo, ground[c] + hi)) ? 1 : 0;
    }
  }
  if (params_.max_slope > 0) markSlopes(ground, obstacles);
  return obstacles;
}

void TraversabilityMap::markSlopes(const std::vector<std::uint8_t>& ground,
                                   std::vector<std::uint8_t>& obstacles) const {
  const int k =
      std::max(1, static_cast<int>(std::lround(0.5 * params_.slope_baseline / params_.resolution)));
  const double limit = std::tan(params_.max_slope * M_PI / 180.0);
  const double limit_squared_low = limit * limit * (1 - 1e-9),
               limit_squared_high = limit * limit * (1 + 1e-9);
  auto at = [&](int i, int j) {
    return i < 0 || j < 0 || i >= n_ || j >= n_ ? kNoGround : ground[j * n_ + i];
  };
  // Rise per cell along one axis: a central difference where both sides have ground,
  // else the one-sided one; NaN where neither has.
  auto gradient = [&](int i, int j, int di, int dj) {
    const int c = at(i, j), a = at(i - di * k, j - dj * k), b = at(i + di * k, j + dj * k);
    if (a != kNoGround && b != kNoGround) return (b - a) / (2.0 * k);
    if (b != kNoGround) return (b - c) / static_cast<double>(k);
    if (a != kNoGround) return (c - a) / static_cast<double>(k);
    return static_cast<double>(NAN);
  };
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      if (at(i, j) == kNoGround) continue;
      const double gx0 = gradient(i, j, 1, 0), gy0 = gradient(i, j, 0, 1);
      const double gx = std::isnan(gx0) ? 0.0 : gx0, gy = std::isnan(gy0) ? 0.0 : gy0;
      // hypot(gx, gy) > limit, with hypot (slow) only where the square is too near to tell.
      const double squared = gx * gx + gy * gy;
      if (squared < limit_squared_low) continue;
      if (squared > limit_squared_high || std::hypot(gx, gy) > limit) obstacles[j * n_ + i] = 1;
    }
  }
}

std::vector<std::uint8_t> TraversabilityMap::obstaclesOf(const octomap::OcTree& tree) const {
  std::vector<Bits> columns;
  fillColumns(tree, columns);
  std::vector<std::uint8_t> lowest(columns.size(), kEmptyColumn), top(columns.size(), kEmptyColumn);
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const Bits column = columns[tiled(i, j)];
      if (!column) continue;
      lowest[j * n_ + i] = static_cast<std::uint8_t>(lowestLevel(column));
      top[j * n_ + i] = static_cast<std::uint8_t>(highestLevel(column));
    }
  }
  return obstaclesFrom(columns, lowest, top);
}

void TraversabilityMap::updateGrid() {
  if (!placed_) recenter(Eigen::Vector3d::Zero());
  obstacles_ = obstaclesFrom(columns_, bottom_, top_);
  std::vector<std::uint8_t> marks(obstacles_.size());
  for (std::size_t c = 0; c < marks.size(); ++c) {
    marks[c] = obstacles_[c] ? kLethalCost : (known_[c] ? kFreeCost : kUnknownCost);
  }
  raw_ = inflate(marks, n_, n_, params_.resolution, params_.inflation);
  cost_ = normalize(raw_, n_, n_, origin(), params_.resolution, params_.normalization);
}

}  // namespace hip_costmap

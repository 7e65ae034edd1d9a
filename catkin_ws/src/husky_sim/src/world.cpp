#include "husky_sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace husky_sim {

double Primitive::footprintRadius() const {
  if (shape == Shape::Box) return 0.5 * std::hypot(length, width);
  return radius;
}

double Primitive::footprintDistance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - base.head<2>();
  if (shape != Shape::Box) return d.norm() - radius;
  // Into the box frame, then the signed distance to an axis-aligned rectangle.
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d q = local.cwiseAbs() - Eigen::Vector2d(0.5 * length, 0.5 * width);
  return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

bool ObstacleMap::at(const Eigen::Vector2d& p) const {
  int i, j;
  return cellOf(p, i, j) && cell(i, j) != 0;
}

namespace {

Eigen::Vector2d uniformIn(Rng& rng, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return Eigen::Vector2d(std::uniform_real_distribution<double>(lo.x(), hi.x())(rng),
                         std::uniform_real_distribution<double>(lo.y(), hi.y())(rng));
}

// Candidate positions for one class, before spacing is enforced.
std::vector<Eigen::Vector2d> placements(const PlacementSpec& spec, const Eigen::Vector2d& half,
                                        Rng& rng) {
  std::vector<Eigen::Vector2d> out;
  switch (spec.type) {
    case Placement::Fixed:
      return spec.positions;
    case Placement::Uniform: {
      const double mean = spec.density * 4 * half.x() * half.y();
      const int n = std::poisson_distribution<int>(mean)(rng);
      for (int k = 0; k < n; ++k) out.push_back(uniformIn(rng, -half, half));
      return out;
    }
    case Placement::Patches:
      for (int k = 0; k < spec.patches; ++k) {
        const Eigen::Vector2d centre = uniformIn(rng, -half, half);
        const double r = spec.patch_radius.sample(rng);
        const int n = std::poisson_distribution<int>(spec.density * M_PI * r * r)(rng);
        for (int m = 0; m < n; ++m) {
          // Uniform in the disc.
          const double rho = r * std::sqrt(std::uniform_real_distribution<double>(0, 1)(rng));
          const double phi = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
          out.push_back(centre + rho * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
        }
      }
      return out;
  }
  return out;
}

}  // namespace

World::World(WorldSpec spec, std::uint64_t layout_seed)
    : spec_(std::move(spec)),
      layout_seed_(layout_seed),
      rng_(layout_seed),
      terrain_(spec_.terrain, rng_) {
  const Eigen::Vector2d half = spec_.terrain.size / 2;
  for (int ci = 0; ci < static_cast<int>(spec_.classes.size()); ++ci) {
    const ObjectClassSpec& cls = spec_.classes[ci];
    std::vector<Eigen::Vector2d> kept;
    for (const Eigen::Vector2d& pos : placements(cls.placement, half, rng_)) {
      if (std::abs(pos.x()) > half.x() || std::abs(pos.y()) > half.y()) continue;
      const double spacing = cls.placement.min_spacing;
      if (spacing > 0 && std::any_of(kept.begin(), kept.end(), [&](const Eigen::Vector2d& q) {
            return (q - pos).squaredNorm() < spacing * spacing;
          })) {
        continue;
      }
      kept.push_back(pos);
      ObjectInstance obj;
      obj.class_index = ci;
      obj.position = pos;
      obj.yaw = cls.random_yaw ? std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_) : 0.0;
      obj.first_primitive = static_cast<int>(primitives_.size());
      // Parts are drawn first so the object's footprint is known, then seated on
      // the lowest ground under it so that no part floats on a slope.
      double reach = 0.0;
      for (int pi = 0; pi < static_cast<int>(cls.parts.size()); ++pi) {
        const PartSpec& part = cls.parts[pi];
        Primitive prim;
        prim.shape = part.shape;
        prim.yaw = obj.yaw;
        prim.class_index = ci;
        prim.part_index = pi;
        prim.object_index = static_cast<int>(objects_.size());
        prim.rigid = cls.rigid && part.collides;
        if (part.shape == Shape::Box) {
          prim.length = part.length.sample(rng_);
          prim.width = part.width.sample(rng_);
          prim.height = part.height.sample(rng_);
        } else {
          prim.radius = part.radius.sample(rng_);
          prim.height = part.height.min < 0 ? 2 * prim.radius : part.height.sample(rng_);
        }
        prim.base = Eigen::Vector3d(pos.x(), pos.y(), part.z.sample(rng_));
        reach = std::max(reach, prim.footprintRadius());
        primitives_.push_back(prim);
      }
      double ground = terrain_.height(pos.x(), pos.y());
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 4;
        ground = std::min(
            ground, terrain_.height(pos.x() + reach * std::cos(a), pos.y() + reach * std::sin(a)));
      }
      for (std::size_t k = obj.first_primitive; k < primitives_.size(); ++k) {
        primitives_[k].base.z() += ground;
      }
      obj.primitive_count = static_cast<int>(primitives_.size()) - obj.first_primitive;
      objects_.push_back(obj);
    }
  }

  // Spatial index over the terrain.
  index_w_ = static_cast<int>(std::ceil(spec_.terrain.size.x() / index_cell_)) + 1;
  index_h_ = static_cast<int>(std::ceil(spec_.terrain.size.y() / index_cell_)) + 1;
  index_.assign(static_cast<std::size_t>(index_w_) * index_h_, {});
  blocking_index_.assign(index_.size(), {});
  spans_.resize(primitives_.size());
  for (int k = 0; k < static_cast<int>(primitives_.size()); ++k) {
    const Primitive& p = primitives_[k];
    const double r = p.footprintRadius();
    CellSpan& s = spans_[k];
    s.x0 = std::max(0, static_cast<int>((p.base.x() - r + half.x()) / index_cell_));
    s.x1 = std::min(index_w_ - 1, static_cast<int>((p.base.x() + r + half.x()) / index_cell_));
    s.y0 = std::max(0, static_cast<int>((p.base.y() - r + half.y()) / index_cell_));
    s.y1 = std::min(index_h_ - 1, static_cast<int>((p.base.y() + r + half.y()) / index_cell_));
    const bool blocking = blocks(p);
    for (int y = s.y0; y <= s.y1; ++y) {
      for (int x = s.x0; x <= s.x1; ++x) {
        index_[y * index_w_ + x].push_back(k);
        if (blocking) blocking_index_[y * index_w_ + x].push_back(k);
      }
    }
  }
}

template <typename F>
void World::forPrimitivesNear(const std::vector<std::vector<int>>& index, const Eigen::Vector2d& p,
                              double radius, F&& f) const {
  const Eigen::Vector2d half = spec_.terrain.size / 2;
  const int x0 =
      std::max(0, static_cast<int>(std::floor((p.x() - radius + half.x()) / index_cell_)));
  const int x1 = std::min(index_w_ - 1,
                          static_cast<int>(std::floor((p.x() + radius + half.x()) / index_cell_)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((p.y() - radius + half.y()) / index_cell_)));
  const int y1 = std::min(index_h_ - 1,
                          static_cast<int>(std::floor((p.y() + radius + half.y()) / index_cell_)));
  // A primitive may sit in several cells: it is visited in the first of them the
  // scan (rows, then columns) meets, which its span gives without a list of the seen.
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (int k : index[y * index_w_ + x]) {
        const CellSpan& s = spans_[k];
        if (x != std::max(x0, s.x0) || y != std::max(y0, s.y0)) continue;
        f(primitives_[k]);
      }
    }
  }
}

bool World::blocks(const Primitive& p) const {
  if (!p.rigid) return false;
  const double ground = terrain_.height(p.base.x(), p.base.y());
  return p.base.z() - ground < kOverheadClearance;
}

bool World::insideGeofence(const Eigen::Vector2d& p, double margin) const {
  const auto& g = spec_.geofence;
  return p.x() >= g[0] + margin && p.x() <= g[1] - margin && p.y() >= g[2] + margin &&
         p.y() <= g[3] - margin;
}

double World::rigidClearance(const Eigen::Vector2d& p, double cap) const {
  double best = cap;
  forPrimitivesNear(blocking_index_, p, cap, [&](const Primitive& prim) {
    best = std::min(best, std::max(0.0, prim.footprintDistance(p)));
  });
  return best;
}

double World::speedFactor(const Eigen::Vector2d& p, double radius) const {
  double factor = 1.0;
  forPrimitivesNear(index_, p, radius, [&](const Primitive& prim) {
    const ObjectClassSpec& cls = spec_.classes[prim.class_index];
    if (!cls.rigid && prim.footprintDistance(p) <= radius)
      factor = std::min(factor, cls.speed_factor);
  });
  return factor;
}

std::string World::rigidLabelNear(const Eigen::Vector2d& p, double radius) const {
  double best = radius;
  int best_class = -1;
  forPrimitivesNear(index_, p, radius, [&](const Primitive& prim) {
    if (!prim.rigid) return;
    const double d = prim.footprintDistance(p);
    if (d <= best) {
      best = d;
      best_class = prim.class_index;
    }
  });
  return best_class < 0 ? std::string() : spec_.classes[best_class].label;
}

ObstacleMap World::obstacleMap(double resolution) const {
  ObstacleMap map;
  map.resolution = resolution;
  map.origin = -spec_.terrain.size / 2;
  map.width = static_cast<int>(std::ceil(spec_.terrain.size.x() / resolution));
  map.height = static_cast<int>(std::ceil(spec_.terrain.size.y() / resolution));
  map.data.assign(map.cells(), 0);
  for (const Primitive& prim : primitives_) {
    if (!blocks(prim)) continue;
    // A cell is blocked when the footprint comes within its half-diagonal of the cell's
    // centre: every cell the footprint touches, so that a 0.2 m wall still shows on a
    // 0.25 m grid (no cell centre need lie inside it).
    const double reach = resolution * std::sqrt(0.5);
    const double r = prim.footprintRadius() + reach;
    // The cells to test, clamped to the map: a truncated bound will do, the distance decides.
    const int x0 = std::max(0, static_cast<int>((prim.base.x() - r - map.origin.x()) / resolution));
    const int x1 = std::min(map.width - 1,
                            static_cast<int>((prim.base.x() + r - map.origin.x()) / resolution));
    const int y0 = std::max(0, static_cast<int>((prim.base.y() - r - map.origin.y()) / resolution));
    const int y1 = std::min(map.height - 1,
                            static_cast<int>((prim.base.y() + r - map.origin.y()) / resolution));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (prim.footprintDistance(map.cellCenter(x, y)) <= reach) map.cell(x, y) = 1;
      }
    }
  }
  return map;
}

bool World::sampleFreePosition(Rng& rng, double clearance, double max_slope, Eigen::Vector2d& out,
                               int tries) const {
  const auto& g = spec_.geofence;
  for (int k = 0; k < tries; ++k) {
    const Eigen::Vector2d p =
        uniformIn(rng, Eigen::Vector2d(g[0], g[2]), Eigen::Vector2d(g[1], g[3]));
    if (terrain_.slope(p.x(), p.y()) > max_slope) continue;
    if (rigidClearance(p, clearance + 1.0) < clearance) continue;
    out = p;
    return true;
  }
  return false;
}

ObstacleMap World::globalMap(double resolution, double max_slope_deg) const {
  ObstacleMap map = obstacleMap(resolution);
  const double limit = std::tan(max_slope_deg * M_PI / 180.0);
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const Eigen::Vector2d c = map.cellCenter(i, j);
      if (!insideGeofence(c) || (max_slope_deg > 0 && groundSlope(c) > limit)) map.cell(i, j) = 1;
    }
  }
  return map;
}

double World::groundSlope(const Eigen::Vector2d& p) const {
  // Across the Husky's length (1 m): what tilts the robot, not a bump under one wheel.
  constexpr double kHalf = 0.5;
  const double gx = (terrain_.height(p.x() + kHalf, p.y()) - terrain_.height(p.x() - kHalf, p.y()));
  const double gy = (terrain_.height(p.x(), p.y() + kHalf) - terrain_.height(p.x(), p.y() - kHalf));
  return std::hypot(gx, gy) / (2 * kHalf);
}

}  // namespace husky_sim

#include "husky_sim/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace husky_sim {

Terrain::Terrain(const TerrainSpec& spec, Rng& rng) : spec_(spec), resolution_(spec.resolution) {
  nx_ = static_cast<int>(std::round(spec.size.x() / resolution_)) + 1;
  ny_ = static_cast<int>(std::round(spec.size.y() / resolution_)) + 1;
  origin_ = -0.5 * Eigen::Vector2d((nx_ - 1) * resolution_, (ny_ - 1) * resolution_);

  const Eigen::Vector2d half = spec.size / 2;
  for (const HillSpec& h : spec.hills) {
    for (int k = 0; k < h.count; ++k) {
      Hill hill;
      if (h.at) {
        hill.centre = *h.at;
      } else {
        hill.centre =
            Eigen::Vector2d(std::uniform_real_distribution<double>(-half.x(), half.x())(rng),
                            std::uniform_real_distribution<double>(-half.y(), half.y())(rng));
      }
      hill.height = h.height.sample(rng);
      hill.radius = h.radius.sample(rng);
      hills_.push_back(hill);
    }
  }

  heights_.assign(static_cast<std::size_t>(nx_) * ny_, 0.f);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d p = origin_ + resolution_ * Eigen::Vector2d(i, j);
      double z = 0.0;
      for (const Hill& hill : hills_) {
        const double r2 = (p - hill.centre).squaredNorm();
        z += hill.height * std::exp(-r2 / (2 * hill.radius * hill.radius));
      }
      heights_[j * nx_ + i] = static_cast<float>(z);
    }
  }
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  min_height_ = *lo;
  max_height_ = *hi;
}

void Terrain::locate(double x, double y, int& i, int& j, double& u, double& v) const {
  const double gx = std::clamp((x - origin_.x()) / resolution_, 0.0, nx_ - 1.0);
  const double gy = std::clamp((y - origin_.y()) / resolution_, 0.0, ny_ - 1.0);
  i = std::min(static_cast<int>(gx), nx_ - 2);
  j = std::min(static_cast<int>(gy), ny_ - 2);
  u = gx - i;
  v = gy - j;
}

// Bullet's default split: triangles (i,j),(i,j+1),(i+1,j) and (i+1,j),(i,j+1),(i+1,j+1),
// i.e. the diagonal runs from (i+1, j) to (i, j+1).
double Terrain::height(double x, double y) const {
  int i, j;
  double u, v;
  locate(x, y, i, j, u, v);
  const double h00 = vertex(i, j), h10 = vertex(i + 1, j), h01 = vertex(i, j + 1),
               h11 = vertex(i + 1, j + 1);
  if (u + v <= 1.0) return h00 + u * (h10 - h00) + v * (h01 - h00);
  return h11 + (1 - u) * (h01 - h11) + (1 - v) * (h10 - h11);
}

Eigen::Vector3d Terrain::normal(double x, double y) const {
  int i, j;
  double u, v;
  locate(x, y, i, j, u, v);
  const double h00 = vertex(i, j), h10 = vertex(i + 1, j), h01 = vertex(i, j + 1),
               h11 = vertex(i + 1, j + 1);
  double dzdx, dzdy;
  if (u + v <= 1.0) {
    dzdx = (h10 - h00) / resolution_;
    dzdy = (h01 - h00) / resolution_;
  } else {
    dzdx = (h11 - h01) / resolution_;
    dzdy = (h11 - h10) / resolution_;
  }
  return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
}

double Terrain::slope(double x, double y) const { return std::acos(normal(x, y).z()); }

}  // namespace husky_sim

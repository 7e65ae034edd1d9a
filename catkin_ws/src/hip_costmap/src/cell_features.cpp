#include "hip_costmap/cell_features.hpp"

#include <algorithm>
#include <cmath>

namespace hip_costmap {

const std::array<const char*, kCellFeatures>& cellFeatureNames() {
  static const std::array<const char*, kCellFeatures> names = {
      "top",           "occupied",     "passed",       "log_odds",    "fill_3",
      "mean_top_3",    "pass_share_3", "fill_5",       "mean_top_5",  "pass_share_5",
      "fill_9",        "mean_top_9",   "pass_share_9", "fill_13",     "mean_top_13",
      "pass_share_13", "top_spread_5", "blob_area",    "blob_extent", "range"};
  return names;
}

namespace {

// Summed-area table of a w x h layer, zero outside: box sums in O(1).
class BoxSum {
 public:
  BoxSum(const std::vector<double>& layer, int w, int h) : w_(w), h_(h), s_((w + 1) * (h + 1), 0) {
    for (int j = 0; j < h; ++j) {
      double row = 0;
      for (int i = 0; i < w; ++i) {
        row += layer[j * w + i];
        s_[(j + 1) * (w + 1) + i + 1] = s_[j * (w + 1) + i + 1] + row;
      }
    }
  }
  // Sum over the size x size window centred on (i, j).
  double at(int i, int j, int size) const {
    const int r = size / 2;
    const int i0 = std::max(i - r, 0), j0 = std::max(j - r, 0);
    const int i1 = std::min(i + r + 1, w_), j1 = std::min(j + r + 1, h_);
    return s_[j1 * (w_ + 1) + i1] - s_[j0 * (w_ + 1) + i1] - s_[j1 * (w_ + 1) + i0] +
           s_[j0 * (w_ + 1) + i0];
  }

 private:
  int w_, h_;
  std::vector<double> s_;
};

}  // namespace

void cellFeatures(const PatchColumns& p, const std::vector<int>& cells,
                  const std::vector<float>& range, std::vector<float>& out) {
  const int w = p.w, h = p.h;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<double> obstacle(n), top(n), top_sq(n), top_obs(n), occupied(n), passed(n);
  for (std::size_t c = 0; c < n; ++c) {
    obstacle[c] = p.obstacle[c];
    top[c] = p.top[c];
    top_sq[c] = double(p.top[c]) * p.top[c];
    top_obs[c] = p.obstacle[c] ? p.top[c] : 0.0;
    occupied[c] = p.occupied[c];
    passed[c] = p.passed[c];
  }
  const BoxSum s_obstacle(obstacle, w, h), s_top(top, w, h), s_top_sq(top_sq, w, h),
      s_top_obs(top_obs, w, h), s_occupied(occupied, w, h), s_passed(passed, w, h);
  // 8-connected blobs of obstacle cells: area and extent per cell.
  std::vector<int> blob(n, -1);
  std::vector<float> area, extent;
  std::vector<int> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!p.obstacle[start] || blob[start] >= 0) continue;
    const int id = static_cast<int>(area.size());
    int count = 0, i0 = w, i1 = -1, j0 = h, j1 = -1;
    stack.assign(1, static_cast<int>(start));
    blob[start] = id;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++count;
      const int i = c % w, j = c / w;
      i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= w || b >= h) continue;
          const int d = b * w + a;
          if (p.obstacle[d] && blob[d] < 0) {
            blob[d] = id;
            stack.push_back(d);
          }
        }
      }
    }
    area.push_back(static_cast<float>(count));
    extent.push_back(static_cast<float>(std::max(i1 - i0, j1 - j0) + 1));
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const int c = cells[k], i = c % w, j = c / w;
    out.push_back(p.top[c]);
    out.push_back(p.occupied[c]);
    out.push_back(p.passed[c]);
    out.push_back(p.log_odds[c]);
    for (int size : {3, 5, 9, 13}) {
      const double cells_in = double(size) * size;
      const double fill = s_obstacle.at(i, j, size) / cells_in;
      const double seen = s_occupied.at(i, j, size) + s_passed.at(i, j, size);
      out.push_back(static_cast<float>(fill));
      out.push_back(
          static_cast<float>(s_top_obs.at(i, j, size) / std::max(s_obstacle.at(i, j, size), 1e-6)));
      out.push_back(static_cast<float>(s_passed.at(i, j, size) / std::max(seen, 1e-6)));
    }
    const double mean = s_top.at(i, j, 5) / 25.0, mean_sq = s_top_sq.at(i, j, 5) / 25.0;
    out.push_back(static_cast<float>(std::sqrt(std::max(mean_sq - mean * mean, 0.0))));
    out.push_back(blob[c] >= 0 ? area[blob[c]] : 0.0f);
    out.push_back(blob[c] >= 0 ? extent[blob[c]] : 0.0f);
    out.push_back(range[k]);
  }
}

}  // namespace hip_costmap

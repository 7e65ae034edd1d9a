// The one obstacle inflation of HIP: a disc stamped around every source cell of a
// grid, through a kernel precomputed once. The planner's binary grid (a cell is
// blocked within a radius of an obstacle) and the costmap's costs (costmap_2d's
// decay with the distance) are both this stamp with their own radius, distance
// test and combination.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace hip_grid {

// One offset of a stamp's kernel and what the caller's weight gave for it.
template <typename V>
struct KernelCell {
  int di, dj;
  V value;
};

// The kernel of a disc within the square |di|, |dj| <= r (cells), in row order
// (dj, then di, from -r): weight(distance) for each offset's Euclidean distance
// hypot(di, dj) * resolution in metres, an std::optional; offsets it gives
// std::nullopt for are left out (outside the disc). Empty when r < 0.
template <typename Weight>
auto discKernel(int r, double resolution, Weight weight) {
  using V = typename decltype(weight(0.0))::value_type;
  std::vector<KernelCell<V>> kernel;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (auto value = weight(std::hypot(di, dj) * resolution)) {
        kernel.push_back({di, dj, *value});
      }
    }
  }
  return kernel;
}

// Stamps discKernel(r, resolution, weight) around every cell of a width x height
// row-major grid (x fastest) for which source(index) holds, sources in row
// order: combine(index, value) for each kernel cell whose target lies inside the
// grid (clipped at its edges), index being the target's. What combining does
// with the value (overwrite, maximum, ...) is the caller's, with one rule: the
// weight may not grow with the distance and a combination keeps the larger of two
// values (a maximum, or an overwrite with a constant). Then a source whose eight
// neighbours are all sources stamps its own cell only: every other cell of its disc
// lies nearer to one of them (one step towards it), whose stamp gives it as much or
// more. (Inside an obstacle, most sources are such.)
template <typename Source, typename Weight, typename Combine>
void stampDisc(int width, int height, double resolution, int r, Source source, Weight weight,
               Combine combine) {
  const auto kernel = discKernel(r, resolution, weight);
  // Each kernel cell's step in data, for the sources whose whole square is inside.
  std::vector<std::ptrdiff_t> step;
  step.reserve(kernel.size());
  const typename decltype(kernel)::value_type* centre = nullptr;
  for (const auto& k : kernel) {
    step.push_back(static_cast<std::ptrdiff_t>(k.dj) * width + k.di);
    if (k.di == 0 && k.dj == 0) centre = &k;
  }
  const auto surrounded = [&](int i, int j, std::size_t s) {
    if (i < 1 || j < 1 || i + 1 >= width || j + 1 >= height) return false;
    const std::size_t w = static_cast<std::size_t>(width);
    return source(s - w - 1) && source(s - w) && source(s - w + 1) && source(s - 1) &&
           source(s + 1) && source(s + w - 1) && source(s + w) && source(s + w + 1);
  };
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const std::size_t s = static_cast<std::size_t>(j) * width + i;
      if (!source(s)) continue;
      if (surrounded(i, j, s)) {
        if (centre) combine(s, centre->value);
        continue;
      }
      if (i >= r && j >= r && i + r < width && j + r < height) {
        for (std::size_t n = 0; n < kernel.size(); ++n) {
          combine(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(s) + step[n]),
                  kernel[n].value);
        }
        continue;
      }
      for (const auto& k : kernel) {
        const int ti = i + k.di, tj = j + k.dj;
        if (ti < 0 || tj < 0 || ti >= width || tj >= height) continue;
        combine(static_cast<std::size_t>(tj) * width + ti, k.value);
      }
    }
  }
}

}  // namespace hip_grid

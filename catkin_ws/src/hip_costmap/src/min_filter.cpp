#include "hip_costmap/min_filter.hpp"

#include <algorithm>

#include "hip_costmap/column_bits.hpp"

namespace hip_costmap {

// A separable filter over a copy padded by r, so the inner loops vectorise.
std::vector<std::uint8_t> minFilter(const std::vector<std::uint8_t>& in, int n, int r) {
  const int w = n + 2 * r;
  std::vector<std::uint8_t> padded(static_cast<std::size_t>(w) * w, kNoLevel);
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

}  // namespace hip_costmap

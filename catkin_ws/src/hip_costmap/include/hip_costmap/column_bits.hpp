// One grid column's occupied heights as a 128-bit mask (bit l: level l occupied), and
// the columns' tiled layout: what the traversability map keeps per cell.
#pragma once

#include <algorithm>
#include <cstdint>

namespace hip_costmap {

using ColumnBits = unsigned __int128;
constexpr int kColumnLevels = 128;
constexpr std::uint8_t kNoLevel = 255;  // a per-cell level where the column is empty

// Bits [a, b] (inclusive, clamped to 0..127); empty when a > b.
inline ColumnBits levelMask(int a, int b) {
  a = std::max(a, 0);
  b = std::min(b, 127);
  if (a > b) return 0;
  const ColumnBits ones = b - a == 127 ? ~ColumnBits(0) : ((ColumnBits(1) << (b - a + 1)) - 1);
  return ones << a;
}

inline int highestLevel(ColumnBits bits) {
  const auto high = static_cast<std::uint64_t>(bits >> 64);
  if (high) return 127 - __builtin_clzll(high);
  const auto low = static_cast<std::uint64_t>(bits);
  return low ? 63 - __builtin_clzll(low) : -1;
}

inline int lowestLevel(ColumnBits bits) {
  const auto low = static_cast<std::uint64_t>(bits);
  if (low) return __builtin_ctzll(low);
  const auto high = static_cast<std::uint64_t>(bits >> 64);
  return high ? 64 + __builtin_ctzll(high) : -1;
}

// Index of grid cell (i, j) among columns kept in 8x8 tiles (`tiles` along a side), so
// that a ray's consecutive cells share cache lines (the array is larger than L2).
inline int tiledIndex(int i, int j, int tiles) {
  return (((j >> 3) * tiles + (i >> 3)) << 6) | ((j & 7) << 3) | (i & 7);
}

}  // namespace hip_costmap

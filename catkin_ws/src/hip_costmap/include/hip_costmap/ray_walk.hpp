// A LiDAR ray's walk over the traversability map's columns (a 2D DDA): the cells it
// passes and where it comes down to a column's top, the misses insertScan applies.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "hip_costmap/column_bits.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hip_costmap {

// A cell where a ray comes down to the top of its column, and the levels it passes.
struct Crossing {
  int i, j, la, lb;
};

namespace detail {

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

}  // namespace detail

// One ray's walk over the grid's columns (2D DDA) from cell (i, j), `steps` cells,
// crossing cell borders along x at tx, tx + tdx, ... and along y at ty, ty + tdy, ...
// (ray parameter in [0, 1]), at height z0 + t dz (levels). Marks the cells of an n x n
// grid it passes as known and appends to `crossings` (room for every step) those where
// it comes down to the column's top.
// this loop out of registers.
[[gnu::noinline]] inline void walkRay(int i, int j, int si, int sj, double tx, double ty,
                                      double tdx, double tdy, int steps, double z0, double dz,
                                      int n, std::uint8_t* known, const std::uint8_t* top,
                                      Crossing* crossings, std::size_t& count) {
  // Height in levels above level 0 where the ray enters (za) and leaves (zb) each
  // cell (positive: level 0 lies far below the robot, so casts floor); a cell's
  // entry is the last one's exit.
  double za = z0 + 0.0 * dz;
  detail::BorderCrossings border(tx, ty, tdx, tdy);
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
      count += (column_top != kNoLevel) & (la <= column_top);
    }
    za = zb;
    const int along_x = border.step();
    i += si & -along_x;
    j += sj & (along_x - 1);
  }
}

}  // namespace hip_costmap

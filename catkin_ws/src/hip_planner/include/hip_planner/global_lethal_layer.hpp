// Everything the robot has mapped since its goal (ours): the costmap is a rolling
// window (40 m), and what leaves it is forgotten, so a cost-to-go on the window alone
// can lead back into a dead end the robot has already backed out of. This layer keeps
// the window's cells the robot's centre cannot enter in the odom frame: each new window
// overwrites the cells it covers (it is the newest evidence, clearing included) and
// the rest stay as last seen. Cells never seen are free: unknown is optimistic, as in
// the window. The cost-to-go plans over all of it (docs/PLANNER.md).
#pragma once

#include "hip_planner/global_planner.hpp"

namespace hip_planner {

class GlobalLethalLayer {
 public:
  // m of free cells added on each side when the layer grows (fewer reallocations).
  explicit GlobalLethalLayer(double growth_margin = 10.0) : margin_(growth_margin) {}

  // Writes `window` in, growing the layer to hold it. A window of another resolution
  // than the layer's, or whose origin is not on the layer's cell lattice, restarts
  // the layer from it (a costmap reconfigured or reset).
  void merge(const OccupancyGrid& window);
  void clear() { grid_ = OccupancyGrid(); }
  bool empty() const { return grid_.width == 0; }
  const OccupancyGrid& grid() const { return grid_; }

 private:
  double margin_;
  OccupancyGrid grid_;
};

}  // namespace hip_planner

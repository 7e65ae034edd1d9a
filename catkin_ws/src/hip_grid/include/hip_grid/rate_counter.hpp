// Events counted between two diagnostics reports, as rates per second: what the nodes'
// /diagnostics call "per wall second". Header-only and ROS-free: the node passes the
// time (s) and keeps its own counts.
#pragma once

namespace hip_grid {

class RateCounter {
 public:
  explicit RateCounter(double now_s) : since_(now_s) {}
  // A new window from now (after each report).
  void restart(double now_s) { since_ = now_s; }
  // `count` events since the window began, per second (0 before any time has passed).
  double perSecond(double count, double now_s) const {
    const double seconds = now_s - since_;
    return seconds > 0 ? count / seconds : 0.0;
  }

 private:
  double since_;
};

}  // namespace hip_grid

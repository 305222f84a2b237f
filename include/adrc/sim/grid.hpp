// The integration grid: the regular points k h, plus every breakpoint (step
// times, pulse edges, noise sample boundaries) and the end time T. A step
// that would cross a breakpoint is shortened to end on it, and the next step
// realigns with the regular grid, so an edge always falls on a grid point and
// no RK step straddles a discontinuity. A breakpoint within snap = 1e-9 h of a
// regular point replaces it (the grid then holds the breakpoint's value
// exactly, e.g. 0.1 and 0.5 for the paper's pulse).
//
// Regular points are numbered; a sampled controller samples at the regular
// points whose number is a multiple of Ts / h.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace adrc::sim {

struct GridPoint {
  double t = 0;
  std::uint64_t k = 0;      // number of the last regular point <= t
  bool regular = true;      // t is the regular point k h (or a breakpoint snapped to it)
  bool breakpoint = false;  // t is a breakpoint (or T)
};

// An upper bound on the number of grid steps over [0, T]: the regular
// points, the breakpoints, and the points of each period (noise samples).
inline double grid_steps(double h, double T, std::size_t breakpoints, const std::vector<double>& periods) {
  double n = std::ceil(T / h) + static_cast<double>(breakpoints);
  for (double p : periods) n += std::ceil(T / p);
  return n;
}

class Grid {
 public:
  // breakpoints: any order, duplicates and points outside (0, T) are fine.
  Grid(double h, double T, std::vector<double> breakpoints, std::vector<double> periods)
      : h_(h), T_(T), snap_(1e-9 * h), bps_(std::move(breakpoints)), periods_(std::move(periods)) {
    bps_.erase(std::remove_if(bps_.begin(), bps_.end(), [&](double t) { return !(t > 0 && t < T); }),
               bps_.end());
    std::sort(bps_.begin(), bps_.end());
    bps_.erase(std::unique(bps_.begin(), bps_.end()), bps_.end());
  }

  double h() const { return h_; }
  double T() const { return T_; }
  const GridPoint& current() const { return cur_; }
  bool done() const { return cur_.t >= T_; }

  // Advances to the next grid point; precondition !done().
  const GridPoint& next() {
    const double t = cur_.t;
    const double t_reg = static_cast<double>(cur_.k + 1) * h_;
    double t_bp = T_;
    while (ib_ < bps_.size() && bps_[ib_] <= t + snap_) ++ib_;
    if (ib_ < bps_.size()) t_bp = std::min(t_bp, bps_[ib_]);
    for (double p : periods_) {
      double m = std::floor(t / p + 1e-9) + 1;
      double tp = m * p;
      if (tp <= t + snap_) tp = (m + 1) * p;
      t_bp = std::min(t_bp, tp);
    }
    GridPoint g;
    if (t_bp < t_reg - snap_) {  // a breakpoint strictly before the next regular point
      g.t = t_bp;
      g.k = cur_.k;
      g.regular = false;
      g.breakpoint = true;
    } else if (t_bp <= t_reg + snap_) {  // coincides with it: take the breakpoint's value
      g.t = t_bp;
      g.k = cur_.k + 1;
      g.regular = true;
      g.breakpoint = true;
    } else {
      g.t = t_reg;
      g.k = cur_.k + 1;
      g.regular = true;
      g.breakpoint = false;
    }
    cur_ = g;
    return cur_;
  }

 private:
  double h_, T_, snap_;
  std::vector<double> bps_, periods_;
  std::size_t ib_ = 0;
  GridPoint cur_{};
};

}  // namespace adrc::sim

// Classical and disk stability margins of a scalar loop gain l (the loop
// broken at one channel), continuous or sampled, as MATLAB's allmargin and
// diskmargin and Octave's margin. The loop is u = -l u: negative feedback.
//
// The crossings are found on a frequency grid (frequency_grid) and refined by
// TOMS 748 on log|l| (gain crossover) and Im l (phase crossover) to machine
// precision; the disk margin's peak by Brent's method.
#pragma once

#include <complex>
#include <functional>
#include <limits>
#include <vector>

namespace adrc::design {

// l at w [rad/s]: l(jw), or l(e^{jwTs}) for a sampled loop.
using LoopGain = std::function<std::complex<double>(double)>;

struct StabilityMargins {
  // Every crossing, in increasing frequency.
  std::vector<double> gain_margins, gm_frequencies;   // 1/|l| where l is real negative
  std::vector<double> phase_margins, pm_frequencies;  // 180 + angle(l) [deg], in (-180, 180], where |l| = 1
  std::vector<double> delay_margins;                  // [s], one per phase margin: (PM mod 360) / w
  // The summary: by Octave's rule (margin.m), the smallest gain margin >= 1
  // if l crosses (-1, 0), else the largest one below 1; the phase margin
  // smallest in magnitude (MATLAB's margin; Octave takes the smallest of
  // 180 + angle in (0, 360], which hides a negative one); the smallest delay
  // margin. Infinite (frequency NaN) when there is no crossing.
  double gain_margin = std::numeric_limits<double>::infinity();
  double gm_frequency = std::numeric_limits<double>::quiet_NaN();
  double phase_margin = std::numeric_limits<double>::infinity();
  double pm_frequency = std::numeric_limits<double>::quiet_NaN();
  double delay_margin = std::numeric_limits<double>::infinity();
  double dm_frequency = std::numeric_limits<double>::quiet_NaN();
  // The symmetric disk margin (skew 0): alpha = 1 / max_w |S - 1/2| with
  // S = 1/(1 + l); the loop tolerates any simultaneous gain change in
  // [(2 - alpha)/(2 + alpha), (2 + alpha)/(2 - alpha)] and phase change
  // within +-2 atan(alpha/2) (Seiler, Packard & Gahinet 2020).
  double disk_margin = 0;
  double disk_frequency = std::numeric_limits<double>::quiet_NaN();
  double disk_gain_margin = 1;   // the upper end (2 + alpha)/(2 - alpha); infinite for alpha >= 2
  double disk_phase_margin = 0;  // [deg]
};

// The frequencies to scan [rad/s], increasing: 60 per decade over two
// decades beyond the slowest and the fastest feature, plus a dense cluster
// around every lightly damped one. `features` are the s-plane poles and zeros
// that shape l (s_equivalent of discrete ones); a sampled grid (Ts > 0) runs
// up to the Nyquist frequency pi/Ts, and always spans four decades.
std::vector<double> frequency_grid(const std::vector<std::complex<double>>& features, double Ts);

StabilityMargins margins(const LoopGain& l, const std::vector<double>& grid, double Ts);
// The same with l on the grid already evaluated: values[k] = l(grid[k]).
StabilityMargins margins(const LoopGain& l, const std::vector<double>& grid,
                         const std::vector<std::complex<double>>& values, double Ts);

// The symmetric disk margin alpha of a sensitivity peak |S - 1/2| = peak.
double disk_margin_from_peak(double peak);

}  // namespace adrc::design

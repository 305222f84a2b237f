// The loop of a design in the frequency domain: the plant model of eq. (1)
// under the GESO of eq. (4) and the control law of eqs. (5)-(7), continuous,
// or sampled (ZOH plant, the ESO's own discretization, an optional input
// delay: one sample and/or any number of seconds). Saturation is left out: this is the linear loop.
//
// The controller is the ESO with its u input kept inside, as in the
// frequency-domain literature on linear ADRC: a system K from the measured
// errors z (y - v, and x - r for a measured Gamma term, eq. 23) to u with
// u = -K z. Continuous:
//   xi' = (A~ - B~u F - L C~) xi + [L, -B~u G] z,   u = -F xi - [0, G] z.
// The loop is broken at the plant input (L_i = K P, m x m) or at the output
// (L_o = P K); margins are loop-at-a-time: channel i with the others closed,
// l_i = 1/[S]_ii - 1 (l = L for one channel).
#pragma once

#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/design/margins.hpp"
#include "adrc/design/norms.hpp"
#include "adrc/design/state_space.hpp"

namespace adrc::design {

struct LoopOptions {
  bool sampled = false;           // the sampled loop (the design needs Ts)
  bool one_sample_delay = false;  // sampled: u computed at t_k is applied from t_{k+1}
  // Sampled: a further input delay [s], any value >= 0 (the ZOH plant's
  // modified z-transform, loop_analysis.cpp); the continuous loop refuses one.
  double input_delay = 0;
  // The state reference r = M w of a tracking loop (sim/state_reference.hpp):
  // w stacks v_i^(k), k < rho_i. Used for the v -> y response of a measured
  // design; empty: the measured term sees no reference.
  Matrix reference_M;
  std::vector<unsigned> rho;
};

// The interconnection, state [x; xi]:
//   inputs  [w_u (m) | d (q) | n (nz)]  (input disturbance, B_f channel, noise on z),
//   (the plant's state: x, then its input delay's registers),
//   outputs [u (m) | y (r) | z + n (nz)]  (u is the plant input u_c + w_u).
struct LoopSystems {
  StateSpace plant;       // u -> z: (A, B_u, [C; I] or C), or its ZOH
  StateSpace controller;  // z -> u, u = -K z
  StateSpace loop_input;  // L_i = K P, m x m
  StateSpace closed;
  Eigen::Index m = 0, q = 0, r = 0, nz = 0;
  Matrix reference_M;  // from LoopOptions
  std::vector<unsigned> rho;

  StateSpace input_sensitivity() const;      // S_i: w_u -> u
  StateSpace output_sensitivity() const;     // S_o: n -> z + n
  StateSpace noise_to_u() const;             // the y noise -> u
  StateSpace disturbance_to_y() const;       // d -> y
  StateSpace reference_to_y_error() const;   // n -> y; y = -T_vy v when z = y
};

// Why the loop of d cannot be closed on this plant, or "": the plant needs
// the design's m inputs and r outputs, and, for a measured-state design (a
// G term), a measured state of the design's order n (x itself, or Cm x for
// a plant of another order: a truth with actuator dynamics).
std::string loop_refusal(const PlantModel& plant, const Design& d);

LoopSystems loop_systems(const PlantModel& plant, const Design& d, const LoopOptions& opt);

struct LoopAnalysis {
  bool sampled = false;
  double Ts = 0;
  bool one_sample_delay = false;
  double input_delay = 0;       // sampled: the further input delay [s]
  bool stable = false;
  ComplexVector poles;          // of the closed loop (with the delay registers)
  double slowest_rate = 0;      // max Re, or ln(spectral radius)/Ts [1/s]
  double spectral_radius = 0;   // sampled only
  std::vector<StabilityMargins> input;   // loop-at-a-time at each plant input
  std::vector<StabilityMargins> output;  // at each output y_i
  // The multiloop symmetric disk margin at the plant input,
  // 1/||S_i - I/2||_inf: exact for one input, a guaranteed lower bound
  // (mu <= the largest singular value) for several.
  double disk_margin = 0;
  PeakGain Ms, Mt;                // ||S_i||_inf, ||T_i||_inf at the plant input
  PeakGain Ms_output, Mt_output;  // at the output z
  PeakGain noise_to_u;            // ||y noise -> u||_inf
  double noise_to_u_h2 = 0;       // its H2 norm (infinite for a continuous K with feedthrough)
  double disturbance_dc = 0;      // largest singular value of d -> y at w = 0
  PeakGain disturbance_peak;      // ||d -> y||_inf
  // The closed-loop bandwidth: the first frequency where the largest
  // singular value of v -> y drops below its DC value / sqrt(2) [rad/s].
  double bandwidth = 0;
  std::vector<double> grid;       // the frequencies scanned [rad/s]
  LoopSystems systems;
};

// Throws DesignError if opt.sampled and the design has no Ts.
LoopAnalysis analyze_loop(const PlantModel& plant, const Design& d, const LoopOptions& opt);

// The v -> y response T_vy(w), r x r, pointwise: with a measured reference
// r = M w(v) it is not proper, so it has no state-space form. The reference
// enters as z_ref = [v; M W(w) v], W(w) stacking (jw)^k, k < rho_i.
class ReferenceToY {
 public:
  explicit ReferenceToY(const LoopSystems& s);
  // T_vy(w) from the response n -> y (r x nz) already evaluated at w.
  ComplexMatrix from(const ComplexMatrix& n_to_y, double w) const;

 private:
  Matrix M_;
  std::vector<unsigned> rho_;
  Eigen::Index r_, nz_;
};

}  // namespace adrc::design

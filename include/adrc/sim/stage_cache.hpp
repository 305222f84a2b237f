// What the stages of one grid step share in the continuous loop: the signal
// values at the last stage time, the RK4 stage integrands, the fault flag.
// Signals are evaluated once per distinct stage time (RK4's two midpoint
// stages share one). Piecewise-constant terms take the step's midpoint, so
// with any of them the cached values are dropped at every step; with smooth
// signals only, they carry over (RK4's last stage, at t0 + (t1 - t0) = t1
// exactly, is the next step's first).
#pragma once

#include <limits>

#include "adrc/sim/sim_inputs.hpp"

#if defined(__GNUC__)
#define ADRC_STAGE_HOT __attribute__((always_inline)) inline
#else
#define ADRC_STAGE_HOT inline
#endif

namespace adrc::sim {

template <unsigned ND, unsigned NY, unsigned NM, unsigned NMET, unsigned NX>
struct StageCache {
  double t = std::numeric_limits<double>::quiet_NaN();
  double d[ND] = {}, yn[NY] = {}, xn[NM] = {};
  double v[NY] = {}, r[NX] = {};  // the reference and the state reference (tracking.hpp)
  double m[4][NMET > 0 ? NMET : 1] = {};
  unsigned k = 0;
  bool fault = false;

  void new_step(bool keep_signals) {
    if (!keep_signals) t = std::numeric_limits<double>::quiet_NaN();
    k = 0;
  }

  // The signals at stage time t of the step whose midpoint is tm; measured:
  // the design reads the state noise.
  template <class Inputs, class Track>
  ADRC_STAGE_HOT void eval(const Inputs& in, const Track& track, bool measured, double at, double tm) {
    if (at == t) return;
    t = at;
    if (track.active) track.eval(at, tm, v, r);
    for (unsigned i = 0; i < ND; ++i) d[i] = in.dist[i].value_in_step(at, tm);
    if (in.has_ynoise)
      for (unsigned i = 0; i < NY; ++i) yn[i] = in.ynoise[i].value_in_step(at, tm);
    if (in.has_xnoise && measured)
      for (unsigned i = 0; i < NM; ++i) xn[i] = in.xnoise[i].value_in_step(at, tm);
  }
};

}  // namespace adrc::sim

#undef ADRC_STAGE_HOT

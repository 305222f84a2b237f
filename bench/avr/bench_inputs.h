// What both cycle-benchmark firmwares share (bench_firmware.cpp,
// bench_fixed.cpp): the hand-written C baseline loaded with a generated
// header's float gains, and the step-to-step input.
#pragma once

#include "baseline_step.h"

// The baseline (baseline_step.c) with the gains of a generated 3-state
// case-study header (Phi, Gam, Lp, F, limits), from a zero state.
template <class GainsT>
cs_baseline make_cs_baseline(const GainsT& g) {
  cs_baseline b;
  b.phi01 = g.Phi[0][1];
  b.phi10 = g.Phi[1][0];
  b.phi11 = g.Phi[1][1];
  b.phi12 = g.Phi[1][2];
  b.gam1 = g.Gam[1][0];
  b.l0 = g.Lp[0][0];
  b.l1 = g.Lp[1][0];
  b.l2 = g.Lp[2][0];
  b.f0 = g.F[0][0];
  b.f1 = g.F[0][1];
  b.f2 = g.F[0][2];
  b.u_min = g.u_min[0];
  b.u_max = g.u_max[0];
  b.e0 = b.e1 = b.e2 = 0.0f;
  return b;
}

// Inputs that vary from step to step (float routines take data-dependent
// time): a decaying oscillation with the amplitudes of the closed-loop runs,
// a rotating phasor a (cos, sin) turned by 0.1 rad and shrunk by 0.995 a step.
struct DecayingPhasor {
  float a, c = 1.0f, s = 0.0f;
  explicit DecayingPhasor(float amplitude) : a(amplitude) {}
  // y = a cos, v = a sin of this step; then advances.
  void next(float& y, float& v) {
    const float rc = 0.9950042f, rs = 0.0998334f, decay = 0.995f;
    y = a * c;
    v = a * s;
    const float nc = c * rc - s * rs;
    s = s * rc + c * rs;
    c = nc;
    a *= decay;
  }
};

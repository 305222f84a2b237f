// `adrc design --emit-header --fixed-point`: the case study in closed loop
// with its plant, the generated header's controller (compiled by
// emit_fixed_test_util.hpp's checker) against the double reference
// core::Controller<double>: max |u_fix - u_double| within the bound
// propagated from the header's one-step bounds through the sampled closed
// loop (derivation below), and the IAE.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/design/c2d.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/scenario/scenario.hpp"
#include "../scenario/scenario_test_util.hpp"
#include "emit_fixed_test_util.hpp"

namespace adrc::codegen {
namespace {

using namespace fixed_test;
using scenario::test::shipped;

// Closed loop on the case-study plant (the design model, ZOH-sampled) at
// 10 kHz, against the double controller with the quantized gains (the
// system the arithmetic approximates). Bound: write the fixed-point
// controller as that one plus per-sample residuals, rho_k on e+ (|rho_i| <=
// kRoundErrorE[i]), sigma_k on u (|sigma| <= kRoundErrorU) and the input
// quantization eta_k on y (|eta| <= 2^-(Qy+1)). While u stays unsaturated
// the loop is linear, so the differences to the double run are the
// responses to these residuals:
//   |u_fix,k - u_dbl,k| <= sum_i ||h_rho_i||_1 kRoundErrorE[i]
//                          + ||h_sigma||_1 kRoundErrorU + ||h_eta||_1 2^-(Qy+1),
// h the impulse responses of the sampled closed loop from each residual to u
// (computed below with the double controller and the same plant: an initial
// estimate e_i(0) = 1; a unit u entering the plant; a unit y offset at the
// first sample), summed over 120 s, when they are below 1e-10 of their peak. Same for
// y, which bounds |IAE_fix - IAE_dbl| <= Ts sum_k |y_fix,k - y_dbl,k|.
// Against the double controller with the exact gains: u agrees to 1e-3 of
// its peak (gain errors <= 2^-15 relative but Phi(1,1) = 1 + 2.5e-6 -> 1,
// and the rounding), the IAE to 2e-2: it is small (the disturbance is
// rejected to 1e-3 of y), so the quantized loop alone differs by 3e-3 of
// it and the rounding by about 1e-2 (measured 0.7e-2).
TEST(EmitFixedHeader, CaseStudyClosedLoopWithinThePropagatedBound) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study_10khz.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  const Compiled c = compile("loop", emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2})), false);
  if (!c.ok) return;
  const Info in = info(c, 2, false);
  const double Ts = d.eso->Ts;
  const design::PlantModel pm = design::case_study_model();
  design::Matrix B(2, 2);
  B << pm.Bu, pm.Bf;
  const design::Discretized z = design::c2d(pm.A, B, Ts);
  Loop p;
  p.Ts = Ts;
  p.steps = static_cast<int>(2.0 / Ts);
  for (int i = 0; i < 2; ++i) {
    p.Ad[i][0] = z.Ad(i, 0);
    p.Ad[i][1] = z.Ad(i, 1);
    p.Bu[i] = z.Bd(i, 0);
    p.Bd[i] = z.Bd(i, 1);
    p.C[i] = pm.C(0, i);
  }
  p.x0[0] = 0;  // no initial offset: the ESO's peaking would saturate u
  p.x0[1] = 0;
  p.d_step = 4.0;
  p.t_step = 0.5;
  p.d_amp = 4.0;
  p.d_freq = 2 * M_PI * 3;
  std::ostringstream input;
  input.precision(17);
  input << "loop\n" << p.steps << " " << p.Ts << "\n";
  for (int i = 0; i < 2; ++i)
    input << p.Ad[i][0] << " " << p.Ad[i][1] << " " << p.Bu[i] << " " << p.Bd[i] << " " << p.C[i] << " " << p.x0[i]
          << "\n";
  input << p.d_step << " " << p.t_step << " " << p.d_amp << " " << p.d_freq << " 0\n";
  std::istringstream out(run(c, input.str(), "loop"));
  double zero;
  out >> zero;
  std::vector<double> uf(static_cast<std::size_t>(p.steps)), yf(uf.size());
  double iae_f = 0;
  for (std::size_t k = 0; k < uf.size(); ++k) {
    int st;
    out >> uf[k] >> yf[k] >> st;
    ASSERT_TRUE(static_cast<bool>(out));
    ASSERT_EQ(st, 0) << "sample " << k << ": the run must stay unsaturated and fault-free for the linear bound";
    iae_f += std::fabs(yf[k]) * Ts;
  }

  const auto g = design::to_gains<double, 2, 1, 1, 1>(d);
  const auto gq = quantized_gains(g);
  std::vector<double> ud, yd, ue, ye;
  core::Controller<double, 2, 1, 1, 1> ref(gq), exact(g);
  const double iae_d = run_loop(p, [&](double y) {
    double yv[1] = {y}, u[1];
    ref.step(yv, u);
    return u[0];
  }, ud, yd);
  const double iae_e = run_loop(p, [&](double y) {
    double yv[1] = {y}, u[1];
    exact.step(yv, u);
    return u[0];
  }, ue, ye);

  // The impulse responses, with the limits removed so the loop is linear.
  auto lin = gq;
  lin.u_min[0] = -1e300;
  lin.u_max[0] = 1e300;
  const auto l1 = [&](Loop q, const double* e0, double& su, double& sy) {
    q.d_step = q.d_amp = 0;
    q.steps = 1200000;  // 120 s: the slowest sampled pole, 0.999965, decays to 5e-19
    core::Controller<double, 2, 1, 1, 1> ctl(lin);
    const double u0[1] = {0};
    double e[3] = {e0[0], e0[1], e0[2]};
    ctl.reset(e, u0);
    std::vector<double> u, y;
    run_loop(q, [&](double yv) {
      double a[1] = {yv}, b[1];
      ctl.step(a, b);
      return b[0];
    }, u, y);
    su = sy = 0;
    double peak = 0;
    for (std::size_t k = 0; k < u.size(); ++k) {
      su += std::fabs(u[k]);
      sy += std::fabs(y[k]);
      peak = std::max(peak, std::fabs(u[k]) + std::fabs(y[k]));
    }
    const double tail = std::fabs(u.back()) + std::fabs(y.back());
    EXPECT_LT(tail, 1e-10 * peak) << "impulse response not decayed";  // rest < tail / (1 - 0.999965)
  };
  double bu = 0, by = 0, su, sy;
  for (int i = 0; i < 3; ++i) {
    double e0[3] = {0, 0, 0};
    e0[i] = 1;
    Loop q = p;
    q.x0[0] = q.x0[1] = 0;
    l1(q, e0, su, sy);
    bu += su * in.qe_err[static_cast<std::size_t>(i)];
    by += sy * in.qe_err[static_cast<std::size_t>(i)];
  }
  {  // sigma: a unit u into the plant at k = 0 is x(1) = Bu, plus the unit itself.
    const double e0[3] = {0, 0, 0};
    Loop q = p;
    q.x0[0] = p.Bu[0];
    q.x0[1] = p.Bu[1];
    l1(q, e0, su, sy);
    bu += (1 + su) * in.qu_err[0];
    by += sy * in.qu_err[0];
  }
  {  // eta: a unit offset on the first measurement.
    const double e0[3] = {0, 0, 0};
    Loop q = p;
    q.x0[0] = q.x0[1] = 0;
    q.noise0 = 1;
    l1(q, e0, su, sy);
    bu += su * std::ldexp(0.5, -in.qy[0]);
    by += sy * std::ldexp(0.5, -in.qy[0]);
  }
  double du = 0, dy = 0, umax = 0, due = 0;
  for (std::size_t k = 0; k < uf.size(); ++k) {
    du = std::max(du, std::fabs(uf[k] - ud[k]));
    dy = std::max(dy, std::fabs(yf[k] - yd[k]));
    due = std::max(due, std::fabs(uf[k] - ue[k]));
    umax = std::max(umax, std::fabs(ud[k]));
  }
  EXPECT_GT(umax, 0.5) << "the run should exercise the controller";
  EXPECT_LE(du, bu) << "max |u_fix - u_double| above the propagated bound";
  EXPECT_LE(dy, by);
  EXPECT_LE(std::fabs(iae_f - iae_d), Ts * static_cast<double>(p.steps) * by);
  // The bound (a worst case over all residual sequences) is 2e-2 of the peak u.
  EXPECT_LT(bu, 5e-2 * umax);
  // Against the exact gains (see above).
  EXPECT_LT(due, 1e-3 * umax);
  EXPECT_LT(std::fabs(iae_f - iae_e), 2e-2 * iae_e);
  std::printf("closed loop 10 kHz: max|u_fix - u_dbl(quantized gains)| = %.3g (bound %.3g), max|u_fix - "
              "u_dbl(exact gains)| = %.3g, peak |u| %.3g; IAE fixed %.9g, double quantized %.9g, exact %.9g\n",
              du, bu, due, umax, iae_f, iae_d, iae_e);
}

}  // namespace
}  // namespace adrc::codegen

// Noise-free step responses of known closed form fitted exactly: the first
// order y = y0 + Kp a (1 - e^{-(t - t_s - Td)/Tp1}) for a step of a at t_s,
// and the second order with two real poles. Tolerance 1e-9 relative (the
// brief's): the data are exact to rounding, so the fit's residual reaches
// rounding and the estimates the solver's tolerances (1e-14 relative steps).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "adrc/ident/identify.hpp"

namespace adrc::ident {
namespace {

struct StepData {
  Experiment e;
  double ts = 0;
};

// Samples at t_k (uniform, or with a seeded jitter of +-40% of the step), a step of `a` at sample k_s.
StepData step_data(int N, double h, int ks, double a, bool jitter, unsigned seed = 1) {
  StepData d;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> j(-0.4, 0.4);
  double t = 0;
  for (int k = 0; k < N; ++k) {
    d.e.t.push_back(t);
    t += h * (1 + (jitter ? j(rng) : 0.0));
  }
  d.ts = d.e.t[static_cast<std::size_t>(ks)];
  for (int k = 0; k < N; ++k) d.e.u.push_back(k >= ks ? a : 0.0);
  d.e.name = d.e.source = "closed_form";
  d.e.input_name = "u";
  d.e.output_name = "y";
  d.e.line.assign(static_cast<std::size_t>(N), 0);
  return d;
}

void expect_relative(double got, double want, double tol, const char* what) {
  EXPECT_LE(std::abs(got - want), tol * std::abs(want)) << what << ": got " << got << ", want " << want;
}

TEST(IdentClosedForm, FirstOrderWithDeadTimeBetweenSamples) {
  for (const bool jitter : {false, true}) {
    const double K = 1.5, T = 0.8, L = 0.237, y0 = 0.3, a = 2.0;  // L = 4.74 samples of 0.05
    StepData d = step_data(200, 0.05, 20, a, jitter);
    for (const double t : d.e.t) {
      const double s = t - d.ts - L;
      d.e.y.push_back(y0 + (s > 0 ? K * a * (1 - std::exp(-s / T)) : 0.0));
    }
    IdentifyOptions o;
    o.model = parse_model("fopdt");
    const IdentifyResult r = identify({d.e}, o);
    ASSERT_EQ(r.parameters.size(), 3u);
    expect_relative(r.parameters[0].value, K, 1e-9, "Kp");
    expect_relative(r.parameters[1].value, T, 1e-9, "Tp1");
    expect_relative(r.parameters[2].value, L, 1e-9, "Td");
    expect_relative(r.experiments[0].initial[0].value, y0, 1e-9, "y0");
    EXPECT_GT(r.fit_percent, 100 - 1e-6);
  }
}

TEST(IdentClosedForm, FirstOrderWithoutDeadTime) {
  const double K = -0.7, T = 0.3;
  StepData d = step_data(120, 0.02, 10, 1.0, false);
  for (const double t : d.e.t) d.e.y.push_back(t >= d.ts ? K * (1 - std::exp(-(t - d.ts) / T)) : 0.0);
  IdentifyOptions o;
  o.model = parse_model("P1");
  const IdentifyResult r = identify({d.e}, o);
  expect_relative(r.parameters[0].value, K, 1e-9, "Kp");
  expect_relative(r.parameters[1].value, T, 1e-9, "Tp1");
}

TEST(IdentClosedForm, SecondOrderTwoRealPoles) {
  // y = Kp a (1 - (T1 e^{-s/T1} - T2 e^{-s/T2}) / (T1 - T2)), s = t - t_s - Td.
  const double K = 2.0, T1 = 0.9, T2 = 0.25, L = 0.13, a = 1.0;
  StepData d = step_data(300, 0.02, 25, a, true, 7);
  for (const double t : d.e.t) {
    const double s = t - d.ts - L;
    d.e.y.push_back(s > 0 ? K * a * (1 - (T1 * std::exp(-s / T1) - T2 * std::exp(-s / T2)) / (T1 - T2)) : 0.0);
  }
  IdentifyOptions o;
  o.model = parse_model("sopdt");
  const IdentifyResult r = identify({d.e}, o);
  double t1 = r.parameters[1].value, t2 = r.parameters[2].value;
  if (t1 < t2) std::swap(t1, t2);
  expect_relative(r.parameters[0].value, K, 1e-9, "Kp");
  expect_relative(t1, T1, 1e-9, "Tp1");
  expect_relative(t2, T2, 1e-9, "Tp2");
  expect_relative(r.parameters[3].value, L, 1e-9, "Td");
}

}  // namespace
}  // namespace adrc::ident

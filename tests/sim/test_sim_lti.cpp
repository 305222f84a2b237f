// The simulator on a first-order LTI plant against closed forms and against
// the matrix exponential of the closed loop (computed once with scipy), the
// RK4 convergence order, the integrated metrics, the option checks and the
// divergence stop, and bit-for-bit determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "adrc/sim/simulate.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using sim_test::FirstOrder;

// Index of the trace row at time t (rows are at grid points; tolerance far
// below the recording spacing).
std::size_t row_at(const sim::Trace& tr, double t) {
  for (std::size_t k = 0; k < tr.size(); ++k)
    if (std::abs(tr.t[k] - t) < 1e-9) return k;
  ADD_FAILURE() << "no trace row at t = " << t;
  return 0;
}

// The closed loop of FirstOrder{} (truth = model, no limits):
//   x' = a x + b u + d,  e' = A~ e + B~u u + L (x - e1),  u = -F e,
// x(0) = 0.3, e(0) = 0, d = 1.5 for t >= 0.2. Reference values of z = [x, e1, e2]
// from scipy.linalg.expm of the 3x3 closed-loop matrix (and of the matrix
// augmented with the constant input for t > 0.2), K from
// scipy.linalg.solve_continuous_are (agrees with the closed form to 1e-16).
// Closed-loop eigenvalues: -20 (double, the observer) and a - bK - g = -4.1056.
struct Ref {
  double t, z[3];
};
constexpr Ref kStepRef[] = {
    {0.2, {-0.0427219698369691, -0.026237894837108356, 0.43957533332962107}},
    {0.5, {0.04118621489177137, 0.04019335622263021, 1.4766970979307508}},
    {1.0, {0.005540780700813886, 0.005540657407179844, 1.4999973776914794}},
    {2.0, {9.132057520219287e-05, 9.132057520162067e-05, 1.499999999999989}},
};

sim::SimOptions step_options(double h, double T) {
  sim::SimOptions o;
  o.h = h;
  o.T = T;
  o.x0 = {0.3};
  o.disturbance = {sim::Signal::step(0.2, 1.5)};
  return o;
}

TEST(SimLti, DesignMatchesTheClosedForms) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  // Closed forms are exact; the design solves a CARE and a placement in
  // floating point: 1e-12 relative.
  EXPECT_NEAR(d.lq.K(0, 0), p.K(), 1e-12 * p.K());
  EXPECT_NEAR(d.L(0, 0), p.L1(), 1e-12 * p.L1());
  EXPECT_NEAR(d.L(1, 0), p.L2(), 1e-12 * p.L2());
  EXPECT_NEAR(d.F(0, 0), p.F1(), 1e-12 * p.F1());
  EXPECT_NEAR(d.F(0, 1), p.F2(), 1e-12);
}

TEST(SimLti, StepDisturbanceMatchesTheMatrixExponential) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  sim::SimOptions o = step_options(1e-4, 2.0);
  o.record_every = 1000;  // every 0.1 s
  const sim::Result r = sim::simulate_lti(p.model(), d, o);
  // RK4 error: 1e-13 at h = 1.25e-3 (the order test below), so ~(0.08)^4 *
  // 1e-13 = 4e-18 at h = 1e-4; rounding over 2e4 steps is ~1e-14 on these
  // O(1) states. 1e-12 absolute bounds both, far below the differences between
  // the reference rows (>= 1e-4).
  constexpr double kTol = 1e-12;
  for (const Ref& ref : kStepRef) {
    const std::size_t k = row_at(r.trace, ref.t);
    EXPECT_NEAR(r.trace.x_at(k, 0), ref.z[0], kTol) << "t = " << ref.t;
    EXPECT_NEAR(r.trace.ehat_at(k, 0), ref.z[1], kTol) << "t = " << ref.t;
    EXPECT_NEAR(r.trace.ehat_at(k, 1), ref.z[2], kTol) << "t = " << ref.t;
  }
  // The ESO's extended state converges to the step (the total disturbance, eq. 3).
  EXPECT_NEAR(r.trace.ehat_at(row_at(r.trace, 2.0), 1), 1.5, 1e-9);
}

// max over the three states of |z(T) - exact| at T = 1.
double error_at_1(double h) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  sim::SimOptions o = step_options(h, 1.0);
  o.record_every = 1000000;  // rows at t = 0 and T only
  const sim::Result r = sim::simulate_lti(p.model(), d, o);
  const std::size_t k = r.trace.size() - 1;
  EXPECT_DOUBLE_EQ(r.trace.t[k], 1.0);
  const Ref& ref = kStepRef[2];
  return std::max({std::abs(r.trace.x_at(k, 0) - ref.z[0]), std::abs(r.trace.ehat_at(k, 0) - ref.z[1]),
                   std::abs(r.trace.ehat_at(k, 1) - ref.z[2])});
}

TEST(SimLti, Rk4ErrorIsFourthOrder) {
  // h |lambda| = 0.2, 0.1, 0.05 for the fastest mode: in the asymptotic range,
  // where the next term of R(z) - e^z (z^6 / 600 against z^5 / 120) shifts the
  // observed order by less than 0.1; the errors (~1e-12 at the smallest h) stay
  // far above rounding (~1e-15).
  const double e1 = error_at_1(0.01), e2 = error_at_1(0.005), e3 = error_at_1(0.0025);
  const double p12 = std::log2(e1 / e2), p23 = std::log2(e2 / e3);
  EXPECT_GT(e3, 1e-13);
  EXPECT_NEAR(p12, 4.0, 0.15) << "errors " << e1 << " " << e2;
  EXPECT_NEAR(p23, 4.0, 0.15) << "errors " << e2 << " " << e3;
}

// The plant cannot be actuated (truth B_u = 0): y = x0 exp(-lambda t) whatever
// the controller does, so the integrated metrics have closed forms.
struct Decay {
  double x0 = 0.8, lambda = 2.0, T = 3.0;
  sim::Result run(const sim::SettleBand& band = {}) const {
    const FirstOrder p;
    design::PlantModel truth = p.model();
    truth.A(0, 0) = -lambda;
    truth.Bu(0, 0) = 0.0;
    sim::SimOptions o;
    o.T = T;
    o.x0 = {x0};
    o.settle = band;
    return sim::simulate_lti(truth, design::design(p.spec()), o);
  }
};

TEST(SimMetrics, IntegralsOfAnExponentialDecay) {
  const Decay c;
  const sim::Metrics m = c.run().metrics;
  const double l = c.lambda, T = c.T, E = std::exp(-l * T);
  const double iae = c.x0 / l * (1 - E);
  const double ise = c.x0 * c.x0 / (2 * l) * (1 - E * E);
  const double itae = c.x0 * (1 / (l * l) - E * (T / l + 1 / (l * l)));
  // RK4 on lambda = 2, h = 1e-4: truncation (h lambda)^4 / 120 ~ 1e-16 per unit
  // time; what remains is rounding over 3e4 steps: 1e-11 relative.
  EXPECT_NEAR(m["iae"][0], iae, 1e-11 * iae);
  EXPECT_NEAR(m["ise"][0], ise, 1e-11 * ise);
  EXPECT_NEAR(m["itae"][0], itae, 1e-11 * itae);
  EXPECT_DOUBLE_EQ(m["peak_abs_e"][0], c.x0);
  EXPECT_EQ(m.steps, 30000u);
}

TEST(SimMetrics, SettlingTimeOfAnExponentialDecay) {
  const Decay c;
  const double h = 1e-4;
  // Relative band 2 % of the peak x0: |y| <= 0.02 x0 from t = ln(50) / lambda on;
  // the metric is the first grid point inside, so within one step h after it.
  const sim::Metrics rel = c.run().metrics;
  const double ts = std::log(50.0) / c.lambda;
  EXPECT_EQ(rel["settled"][0], 1);
  EXPECT_DOUBLE_EQ(rel["settle_band"][0], 0.02 * c.x0);
  EXPECT_GE(rel["settling_time"][0], ts);
  EXPECT_LE(rel["settling_time"][0], ts + h * (1 + 1e-6));
  // Absolute band 0.1: from t = ln(x0 / 0.1) / lambda.
  sim::SettleBand abs_band;
  abs_band.absolute = 0.1;
  const sim::Metrics ab = c.run(abs_band).metrics;
  const double ta = std::log(c.x0 / 0.1) / c.lambda;
  EXPECT_GE(ab["settling_time"][0], ta);
  EXPECT_LE(ab["settling_time"][0], ta + h * (1 + 1e-6));
  // A band the decay never enters by T: not settled, settling_time = T.
  sim::SettleBand tight;
  tight.absolute = 0.5 * c.x0 * std::exp(-c.lambda * c.T);
  const sim::Metrics nt = c.run(tight).metrics;
  EXPECT_EQ(nt["settled"][0], 0);
  EXPECT_DOUBLE_EQ(nt["settling_time"][0], c.T);
}

TEST(SimMetrics, SaturatedFractionForAKnownTime) {
  // |u| <= 1e-12 and everything zero until the step d = 1 at t0 = 0.25: u = 0
  // exactly (not saturated) before t0; after it x rises, e follows and |F e|
  // exceeds 1e-12 at once, and stays away from zero (x, e1, e2 > 0 rise
  // monotonically toward the open-loop response). In the first step after
  // t0 the first two RK stages still see e = 0 (u = 0): that step counts h/2.
  const FirstOrder p;
  const design::Design d = design::design(p.spec(1e-12));
  sim::SimOptions o;
  o.T = 1.0;
  o.disturbance = {sim::Signal::step(0.25, 1.0)};
  const sim::Metrics m = sim::simulate_lti(p.model(), d, o).metrics;
  const double h = o.h, t0 = 0.25;
  // RK4 weights (1, 2, 2, 1) / 6 with stages 1-2 unsaturated: (2 + 1) / 6 h.
  // 1e-9 for rounding of the integral over 1e4 steps.
  EXPECT_NEAR(m["saturated_fraction"][0] * o.T, (o.T - t0) - h / 2, 1e-9);
  EXPECT_DOUBLE_EQ(m["max_abs_u"][0], 1e-12);
  EXPECT_NEAR(m["int_abs_u"][0], 1e-12 * (o.T - t0), 1e-12 * h);
}

// ---- option checks and divergence ------------------------------------------

// Runs and returns the SimError message ("" and a test failure if none).
template <class F>
std::string sim_error(F&& f) {
  try {
    f();
  } catch (const sim::SimError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected sim::SimError";
  return "";
}

TEST(SimErrors, StepMustBePositive) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  for (const double h : {0.0, -1e-3}) {
    sim::SimOptions o;
    o.h = h;
    const std::string msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
    EXPECT_NE(msg.find("h must be finite and > 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("got " + std::string(h == 0 ? "0" : "-0.001")), std::string::npos) << msg;
  }
}

// T / h beyond max_steps is refused before anything runs (T = 1e300 would
// otherwise take longer than the universe); the steps of a periodic noise
// signal count too.
TEST(SimErrors, ARunBeyondMaxStepsIsRefusedUpFront) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  sim::SimOptions o;
  o.h = 1e-3;
  o.T = 1e300;
  std::string msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
  EXPECT_NE(msg.find("T = 1e+300 s at h = 0.001 s is 1e+303 grid steps, more than max_steps = 100000000"),
            std::string::npos) << msg;
  o.T = 1.0;
  o.max_steps = 999;
  msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
  EXPECT_NE(msg.find("is 1000 grid steps"), std::string::npos) << msg;
  o.max_steps = 1000;
  EXPECT_NO_THROW(sim::simulate_lti(p.model(), d, o));
}

TEST(SimErrors, PulseNarrowerThanTheStep) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec());
  sim::SimOptions o;
  o.h = 1e-3;
  o.disturbance = {sim::Signal::pulse(0.1, 0.1005, 1.0)};
  const std::string msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
  EXPECT_NE(msg.find("disturbance[0]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pulse width"), std::string::npos) << msg;
  EXPECT_NE(msg.find("h = 0.001"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0.1, 0.1005)"), std::string::npos) << msg;
}

TEST(SimErrors, SampleTimeNotAMultipleOfTheStep) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec(0, 1.5e-3));
  sim::SimOptions o;
  o.h = 1e-3;
  const std::string msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
  EXPECT_NE(msg.find("Ts = 0.0015 is not an integer multiple of h = 0.001"), std::string::npos) << msg;
}

TEST(SimErrors, DivergencePastTheBoundNamesTimeFieldAndValue) {
  // Unstable plant a = +5 with |u| <= 1e-6 (the controller cannot hold it):
  // x ~ x0 exp(5 t) (u changes x' by at most 2e-6 against 5 x >= 0.5), so
  // |x| passes the bound 100 at ln(100 / 0.1) / 5 = 1.3816 s; the ESO lags the
  // plant (e1 -> x from below, e2 ~ 0 since truth = model), so x trips first.
  FirstOrder p;
  p.a = 5;
  const design::Design d = design::design(p.spec(1e-6));
  sim::SimOptions o;
  o.x0 = {0.1};
  o.divergence_bound = 100;
  const std::string msg = sim_error([&] { sim::simulate_lti(p.model(), d, o); });
  EXPECT_EQ(msg.rfind("simulation diverged at t = ", 0), 0u) << msg;
  EXPECT_NE(msg.find(": x[0] = 100."), std::string::npos) << msg;
  EXPECT_NE(msg.find("(bound 100)"), std::string::npos) << msg;
  const double t = std::stod(msg.substr(std::strlen("simulation diverged at t = ")));
  const double t_cross = std::log(1000.0) / 5;
  // First grid point past the crossing; 1e-5 s covers the 2e-6 input.
  EXPECT_GE(t, t_cross - 1e-5);
  EXPECT_LE(t, t_cross + o.h + 1e-5);
}

// ---- determinism -------------------------------------------------------------

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool identical(const sim::Result& a, const sim::Result& b) {
  const sim::Trace &s = a.trace, &t = b.trace;
  const sim::Metrics &m = a.metrics, &n = b.metrics;
  bool metrics = m.value.size() == n.value.size();
  for (std::size_t k = 0; metrics && k < m.value.size(); ++k) metrics = same_bits(m.value[k], n.value[k]);
  return metrics && same_bits(s.t, t.t) && same_bits(s.x, t.x) && same_bits(s.y, t.y) &&
         same_bits(s.ehat, t.ehat) && same_bits(s.u, t.u) && same_bits(s.d, t.d) &&
         same_bits(s.saturated, t.saturated);
}

TEST(SimDeterminism, SameScenarioAndSeedAreBitIdentical) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec(2.0));
  const auto run = [&](std::uint64_t seed) {
    sim::SimOptions o;
    o.T = 1.0;
    o.record_every = 1;
    o.disturbance = {sim::Signal::sine(1.0, 3.0) + sim::Signal::noise(0.5, 1e-3, seed)};
    o.output_noise = {sim::Signal::noise(0.01, 1e-3, seed + 1)};
    return sim::simulate_lti(p.model(), d, o);
  };
  const sim::Result a = run(7), b = run(7), c = run(8);
  EXPECT_TRUE(identical(a, b));
  EXPECT_FALSE(identical(a, c));  // the seed matters, so the comparison can fail
  EXPECT_NE(a.metrics["iae"][0], c.metrics["iae"][0]);
}

}  // namespace

// The run-time-size (zero-padded) path of sim::simulate_dynamic against the
// fixed-size path, on seeded random LTI systems with n <= 4, m, r <= 2: the
// padding adds only exact zero terms (s + 0 * v == s), so the metrics and the
// trace must agree bit for bit (tolerance 0, compared with ==). Also: the
// limits' error messages, and a truth with more states than the design.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/plants/lti.hpp"
#include "adrc/sim/state_reference.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using design::Matrix;

struct Random {
  std::mt19937_64 gen;
  explicit Random(std::uint64_t seed) : gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  unsigned integer(unsigned a, unsigned b) { return std::uniform_int_distribution<unsigned>(a, b)(gen); }
  Matrix matrix(Eigen::Index r, Eigen::Index c, double a = -1, double b = 1) {
    Matrix m(r, c);
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) m(i, j) = uniform(a, b);
    return m;
  }
};

struct Case {
  design::PlantModel plant;
  design::Design d;
  sim::SimOptions o;
};

// A random plant (q <= r so that the augmented model can be observable),
// design and options; nullopt-like (false) when the random design fails.
bool random_case(Random& rng, Case& c) {
  const unsigned n = rng.integer(1, 4), m = rng.integer(1, 2), r = rng.integer(1, std::min(2u, n));
  const unsigned q = rng.integer(1, std::min(n, r));
  c.plant.A = rng.matrix(n, n) - 1.5 * Matrix::Identity(n, n);
  c.plant.Bu = rng.matrix(n, m, 0.2, 1.5);
  c.plant.Bf = rng.matrix(n, q);
  c.plant.C = rng.matrix(r, n, 0.2, 1.5);
  design::DesignSpec s;
  s.plant = c.plant;
  s.Q = Matrix::Identity(n, n) * rng.uniform(1, 10);
  s.R = Matrix::Identity(m, m);
  design::ComplexVector poles(n + q);
  for (unsigned i = 0; i < n + q; ++i) poles(i) = -(15.0 + 3.0 * i);
  s.observer.poles = poles;
  const unsigned variant = rng.integer(0, 3);  // 0, 1: sampled; 2, 3: continuous; odd: measured Gamma
  if (variant % 2 == 1) {
    s.Gamma = Matrix::Identity(n, n) * 0.5;
    s.gamma_acts_on = design::ActsOn::measured;
  }
  if (variant < 2) {
    s.Ts = 2e-3;
    s.form = rng.integer(0, 1) ? core::EsoForm::current : core::EsoForm::predictor;
  }
  s.u_min = design::Vector::Constant(m, -rng.uniform(0.5, 3));
  s.u_max = design::Vector::Constant(m, rng.uniform(0.5, 3));
  try {
    c.d = design::design(s);
  } catch (const design::DesignError&) {
    return false;
  }
  c.o = sim::SimOptions{};
  c.o.T = 1.0;
  c.o.h = 1e-3;
  c.o.integrator = rng.integer(0, 3) == 0 ? sim::Integrator::dopri5 : sim::Integrator::rk4;
  c.o.record_every = 3;
  for (unsigned i = 0; i < n; ++i) c.o.x0.push_back(rng.uniform(-1, 1));
  for (unsigned i = 0; i < n + q; ++i) c.o.xhat0.push_back(rng.uniform(-0.2, 0.2));
  for (unsigned i = 0; i < q; ++i) c.o.disturbance.push_back(sim::Signal::step(rng.uniform(0.1, 0.5), rng.uniform(-2, 2)));
  for (unsigned i = 0; i < r; ++i) c.o.output_noise.push_back(sim::Signal::sine(1e-3, 50.0 + i));
  if (variant % 2 == 1)
    for (unsigned i = 0; i < n; ++i) c.o.state_noise.push_back(sim::Signal::sine(1e-3, 70.0 + i));
  return true;
}

// Equal values, or both NaN (a metric not defined for the run, e.g. a step
// metric under regulation).
void expect_same(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i]))) {
      ASSERT_EQ(a[i], b[i]) << what << "[" << i << "]";
    }
}

TEST(DynamicPadded, EqualsTheFixedPathBitForBit) {
  Random rng(20240611);
  int done = 0, sampled = 0, measured = 0, tracked = 0;
  for (int trial = 0; trial < 60 && done < 24; ++trial) {
    Case c;
    if (!random_case(rng, c)) continue;
    // A reference where the model allows one (relative degrees summing to n).
    bool tracks = true;
    try {
      (void)sim::state_reference(c.plant.A, c.plant.Bu, c.plant.C);
    } catch (const sim::SimError&) {
      tracks = false;
    }
    if (tracks)
      for (Eigen::Index i = 0; i < c.plant.C.rows(); ++i) {
        sim::ReferenceSignal v = sim::ReferenceSignal::step(0.2, 0.5 + i) + sim::ReferenceSignal::sine(0.1, 3.0);
        v.filtered({2, 20.0, 0.3});
        c.o.reference.push_back(v);
      }
    const sim::plants::LtiModel model(c.plant, Matrix());
    const sim::Result fixed = sim::simulate_dynamic(model, c.d, c.o);
    const sim::Result padded = sim::simulate_dynamic_padded(model, c.d, c.o);
    const std::string what = "trial " + std::to_string(trial) + " (n = " + std::to_string(model.n) +
                             ", m = " + std::to_string(model.m) + ", r = " + std::to_string(model.r) + ")";
    EXPECT_EQ(fixed.sampled, padded.sampled) << what;
    EXPECT_EQ(fixed.metrics.steps, padded.metrics.steps) << what;
    for (std::size_t k = 0; k < sim::kMetricCount; ++k)
      expect_same(fixed.metrics.value[k], padded.metrics.value[k], what + " " + std::string(sim::kMetrics[k].name));
    const sim::Trace &a = fixed.trace, &b = padded.trace;
    EXPECT_EQ(a.nx, b.nx);
    EXPECT_EQ(a.ny, b.ny);
    EXPECT_EQ(a.ne, b.ne);
    EXPECT_EQ(a.nu, b.nu);
    EXPECT_EQ(a.nd, b.nd);
    expect_same(a.t, b.t, what + " t");
    expect_same(a.x, b.x, what + " x");
    expect_same(a.y, b.y, what + " y");
    expect_same(a.v, b.v, what + " v");
    expect_same(a.ehat, b.ehat, what + " ehat");
    expect_same(a.u, b.u, what + " u");
    expect_same(a.d, b.d, what + " d");
    EXPECT_EQ(a.saturated, b.saturated) << what;
    ++done;
    sampled += fixed.sampled;
    measured += c.d.G.size() > 0;
    tracked += tracks;
  }
  EXPECT_GE(done, 20);  // most random designs succeed
  EXPECT_GE(sampled, 4);
  EXPECT_GE(measured, 4);
  EXPECT_GE(tracked, 3);
}

// A truth with a third, decoupled state (x3' = -x3 + u, not in y nor in x1', x2')
// under the case study's 2-state design: its contributions are exact zeros
// (0 * x3), so the run equals the 2-state truth's bit for bit.
TEST(DynamicPadded, LargerTruthThanTheDesign) {
  const design::Design d = sim_test::case_study_design(0, true);  // Gamma = 0: no measured state
  design::PlantModel two = design::case_study_model();
  design::PlantModel three;
  three.A = Matrix::Zero(3, 3);
  three.A.topLeftCorner(2, 2) = two.A;
  three.A(2, 2) = -1;
  three.Bu = Matrix::Zero(3, 1);
  three.Bu.topRows(2) = two.Bu;
  three.Bu(2, 0) = 1;
  three.Bf = Matrix::Zero(3, 1);
  three.Bf.topRows(2) = two.Bf;
  three.C = Matrix::Zero(1, 3);
  three.C.leftCols(2) = two.C;
  sim::SimOptions o;
  o.T = 0.5;
  o.record_every = 10;
  o.disturbance = {sim::Signal::step(0.1, 1.0)};
  const sim::Result r2 = sim::simulate_dynamic(sim::plants::LtiModel(two, Matrix()), d, o);
  o.x0 = {0, 0, 0.7};
  const sim::Result r3 = sim::simulate_dynamic(sim::plants::LtiModel(three, Matrix()), d, o);
  EXPECT_EQ(r3.trace.nx, 3u);
  EXPECT_EQ(r3.trace.ne, 3u);  // the design's n + q
  for (std::size_t k = 0; k < sim::kMetricCount; ++k)
    expect_same(r2.metrics.value[k], r3.metrics.value[k], std::string(sim::kMetrics[k].name));
  expect_same(r2.trace.y, r3.trace.y, "y");
  expect_same(r2.trace.u, r3.trace.u, "u");
  EXPECT_NE(r3.trace.x_at(r3.trace.size() - 1, 2), 0.0);  // the third state moved

  // A measured-state design needs the plant's n.
  const design::Design dm = sim_test::case_study_design(1, false, 10, design::ActsOn::measured);
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate_dynamic(sim::plants::LtiModel(three, Matrix()), dm, o); }),
            "simulation: the design feeds back the measured state (Gamma acts on the measured state), so the "
            "plant must have the design's n = 2 states; it has n = 3");
  // Sizes of the initial states are the real ones.
  o.x0 = {0, 0};
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate_dynamic(sim::plants::LtiModel(three, Matrix()), d, o); }),
            "simulation: x0 has 2 entries, expected 3");
}

// A plant of the given sizes (x' = -x + B u + B_d d, y = C x) and a design of its own.
struct Sized {
  design::PlantModel plant;
  Matrix Bd;
};
Sized sized(unsigned n, unsigned m, unsigned r, unsigned p) {
  Sized s;
  s.plant.A = -Matrix::Identity(n, n);
  s.plant.Bu = Matrix::Ones(n, m);
  s.plant.Bf = Matrix::Ones(n, 1);
  s.plant.C = Matrix::Ones(r, n);
  s.Bd = Matrix::Ones(n, p);
  return s;
}

TEST(DynamicPadded, LimitsNameTheSizeTheValueAndTheLimit) {
  const design::Design d = sim_test::case_study_design(0, true);
  sim::SimOptions o;
  o.T = 0.01;
  const auto msg = [&](unsigned n, unsigned m, unsigned r, unsigned p) {
    const Sized s = sized(n, m, r, p);
    return sim_test::what_of([&] { sim::simulate_dynamic(sim::plants::LtiModel(s.plant, s.Bd), d, o); });
  };
  EXPECT_EQ(msg(13, 1, 1, 1),
            "simulation: the plant's n (states) = 13 exceeds the limit 12 of run-time plants "
            "(include/adrc/sim/dynamic_plant.hpp)");
  EXPECT_EQ(msg(2, 1, 1, 9),
            "simulation: p (disturbance inputs) = 9 exceeds the limit 8 of run-time plants "
            "(include/adrc/sim/dynamic_plant.hpp)");
  EXPECT_EQ(msg(2, 2, 1, 1),
            "simulation: the plant has n = 2 states, m = 2 inputs, r = 1 outputs; the design has n = 2, m = 1, "
            "r = 1 (m and r must agree)");
  // A 5-input design (distinct poles of A, so that one output observes them).
  design::DesignSpec spec;
  spec.plant.A = -Matrix(design::Vector::LinSpaced(5, 1, 5).asDiagonal());
  spec.plant.Bu = Matrix::Identity(5, 5);
  spec.plant.Bf = Matrix::Ones(5, 1);
  spec.plant.C = Matrix::Ones(1, 5);
  spec.Q = Matrix::Identity(5, 5);
  spec.R = Matrix::Identity(5, 5);
  spec.observer.poles = design::bandwidth_poles(10, 6);
  const design::Design d5 = design::design(spec);
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate_dynamic(sim::plants::LtiModel(spec.plant, Matrix()), d5, o); }),
            "simulation: m (inputs) = 5 exceeds the limit 4 of run-time plants (include/adrc/sim/dynamic_plant.hpp)");
}

}  // namespace

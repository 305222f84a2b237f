// Property tests of the runtime core (core::Controller::step, eso_step.hpp):
// random verified designs of several sizes, driven by random measurement
// sequences mixing ordinary values with NaN, +-Inf, huge values, denormals and
// out-of-range readings. After every step, whatever the input:
//   - u is finite and within [u_min, u_max];
//   - the ESO state is finite;
//   - kInputFault is raised exactly when a reading is non-finite or outside
//     its range;
//   - on any fault (kInputFault or kStateFault) u is the last good output and
//     the state is left as it was, bit for bit;
//   - otherwise the held output is the new u, and kSaturated is raised exactly
//     when the unsaturated law lies outside the limits (some u_j on a limit).
// In double and in float (the firmware's type).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "adrc/core/controller.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/to_gains.hpp"

namespace {

using namespace adrc;
using design::Matrix;
using design::Vector;

struct Counts {
  int designs = 0, steps = 0, input_faults = 0, state_faults = 0, saturated = 0, ok = 0;
};

// A random reading: mostly ordinary, sometimes hostile. lim: the range's bound (inf: none).
template <typename T>
T reading(std::mt19937_64& rng, double lim) {
  std::uniform_real_distribution<double> U(0, 1);
  const double p = U(rng), s = U(rng) < 0.5 ? -1 : 1;
  const double inf = std::numeric_limits<double>::infinity();
  double v;
  if (p < 0.70) v = std::normal_distribution<double>(0, 0.5)(rng);
  else if (p < 0.75) v = std::numeric_limits<double>::quiet_NaN();
  else if (p < 0.80) v = s * inf;
  else if (p < 0.85) v = s * (U(rng) < 0.5 ? 1e300 : DBL_MAX);
  else if (p < 0.90) v = s * std::numeric_limits<T>::denorm_min() * std::ldexp(1.0, static_cast<int>(10 * U(rng)));
  else if (p < 0.95) v = s * (std::isfinite(lim) ? lim * (1 + U(rng)) : 1e6);
  else v = s * std::numeric_limits<T>::max() * 0.9;
  return static_cast<T>(v);  // in float, 1e300 becomes Inf: also a hostile reading
}

template <typename T>
bool in_range(T v, T lo, T hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

// One random design of size (NX, 1 output ... ) and a random measurement run.
template <typename T, unsigned NX, unsigned NU, unsigned NY>
void run_one(std::uint64_t seed, Counts& c) {
  constexpr unsigned NQ = NY, NE = NX + NQ;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N01(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  design::DesignSpec s;
  s.plant.A = Matrix::NullaryExpr(NX, NX, [&] { return N01(rng); });
  s.plant.Bu = Matrix::NullaryExpr(NX, NU, [&] { return N01(rng); });
  s.plant.Bf = s.plant.Bu;  // matched disturbance
  s.plant.C = Matrix::Zero(NY, NX);
  for (unsigned i = 0; i < NY; ++i) s.plant.C(i, i) = 1;
  s.Q = Matrix::Identity(NX, NX);
  s.R = Matrix::Identity(NU, NU) * std::exp(2 * N01(rng));
  const double wo = 5 + 45 * U(rng);
  s.observer.poles = design::bandwidth_poles(wo, NE);
  s.Ts = (0.05 + 0.25 * U(rng)) / wo;  // wo Ts in [0.05, 0.3]: a usable Euler ESO
  s.Gamma = Matrix::Zero(NX, NX);
  for (unsigned i = 0; i < NX; ++i) s.Gamma(i, i) = U(rng) < 0.5 ? 0 : 2 * U(rng);
  const bool measured = U(rng) < 0.3;
  if (measured) s.gamma_acts_on = design::ActsOn::measured;
  if (U(rng) < 0.7) {
    s.u_min = Vector::Constant(NU, -(0.2 + 3 * U(rng)));
    s.u_max = Vector::Constant(NU, 0.2 + 3 * U(rng));
  }
  design::Design d;
  try {
    d = design::design(s);
  } catch (const design::DesignError&) {
    return;  // a random system the design refuses (verified or not at all): nothing to test
  }
  ++c.designs;
  core::Gains<T, NX, NQ, NU, NY> g = design::to_gains<T, NX, NQ, NU, NY>(d);
  const double ylim = U(rng) < 0.5 ? std::numeric_limits<double>::infinity() : 1 + 4 * U(rng);
  for (unsigned i = 0; i < NY; ++i) {
    g.y_min[i] = static_cast<T>(-ylim);
    g.y_max[i] = static_cast<T>(ylim);
  }
  core::Controller<T, NX, NQ, NU, NY> ctl(g);
  T u_prev[NU] = {};
  const std::string what = "seed " + std::to_string(seed) + ", n " + std::to_string(NX) + ", m " +
                           std::to_string(NU) + (measured ? ", measured" : "");
  for (int k = 0; k < 400; ++k) {
    T y[NY], x[NX], u[NU];
    bool bad = false;
    for (unsigned i = 0; i < NY; ++i) {
      y[i] = reading<T>(rng, ylim);
      bad = bad || !in_range(y[i], g.y_min[i], g.y_max[i]);
    }
    for (unsigned i = 0; i < NX; ++i) {
      x[i] = reading<T>(rng, std::numeric_limits<double>::infinity());
      if (measured) bad = bad || !in_range(x[i], g.x_min[i], g.x_max[i]);
    }
    T before[NE];
    std::memcpy(before, ctl.state(), sizeof before);
    const core::Status st = g.use_measured_state ? ctl.step(y, x, u) : ctl.step(y, u);
    ++c.steps;
    const std::string at = what + ", step " + std::to_string(k);
    for (unsigned j = 0; j < NU; ++j) {
      ASSERT_TRUE(std::isfinite(static_cast<double>(u[j]))) << at;
      ASSERT_GE(u[j], g.u_min[j]) << at;
      ASSERT_LE(u[j], g.u_max[j]) << at;
    }
    for (unsigned i = 0; i < NE; ++i) ASSERT_TRUE(std::isfinite(static_cast<double>(ctl.state()[i]))) << at;
    ASSERT_EQ((st & core::kInputFault) != 0, bad) << at;
    if (core::is_fault(st)) {
      EXPECT_EQ(std::memcmp(u, u_prev, sizeof u), 0) << at << ": u not held";
      EXPECT_EQ(std::memcmp(before, ctl.state(), sizeof before), 0) << at << ": state changed on a fault";
      ASSERT_FALSE((st & core::kInputFault) && (st & core::kStateFault)) << at;
      (st & core::kInputFault) ? ++c.input_faults : ++c.state_faults;
    } else {
      EXPECT_EQ(std::memcmp(u, ctl.held_output(), sizeof u), 0) << at;
      bool on_limit = false;
      for (unsigned j = 0; j < NU; ++j) on_limit = on_limit || u[j] == g.u_min[j] || u[j] == g.u_max[j];
      if (st & core::kSaturated) {
        EXPECT_TRUE(on_limit) << at << ": kSaturated with no input on a limit";
        ++c.saturated;
      }
      ++c.ok;
      std::memcpy(u_prev, u, sizeof u);
    }
  }
}

template <typename T>
Counts run_all() {
  Counts c;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    run_one<T, 1, 1, 1>(seed, c);
    run_one<T, 2, 1, 1>(100 + seed, c);
    run_one<T, 3, 1, 1>(200 + seed, c);
    run_one<T, 2, 2, 2>(300 + seed, c);
  }
  return c;
}

void expect_coverage(const Counts& c, const char* type) {
  // The sequences must reach every branch, or the properties prove nothing.
  EXPECT_GE(c.designs, 100) << type;
  EXPECT_GT(c.input_faults, 1000) << type;
  EXPECT_GT(c.state_faults, 10) << type;
  EXPECT_GT(c.saturated, 100) << type;
  EXPECT_GT(c.ok, 5000) << type;
  std::printf("  %s: %d designs, %d steps: %d input faults, %d state faults, %d saturated, %d good\n", type,
              c.designs, c.steps, c.input_faults, c.state_faults, c.saturated, c.ok);
}

TEST(CoreProperties, HostileReadingsNeverLeaveStepNonFiniteDouble) { expect_coverage(run_all<double>(), "double"); }

TEST(CoreProperties, HostileReadingsNeverLeaveStepNonFiniteFloat) { expect_coverage(run_all<float>(), "float"); }

}  // namespace

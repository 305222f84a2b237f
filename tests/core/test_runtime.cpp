// Runtime features of issue 27 (engage, track, hand-back, rate limit, gain
// switch) as properties over seeded random designs. Each check is against an
// independent value: the manual u the law must reproduce (with the rounding
// bound of core/bumpless.hpp, recomputed here in long double), the rate bound
// du, the ESO update of core/gains.hpp recomputed in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "adrc/core/controller.hpp"
#include "adrc/core/static_controller.hpp"

namespace {

namespace core = adrc::core;
using LD = long double;

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
struct Design {
  using G = core::Gains<T, NX, NQ, NU, NY>;
  static constexpr unsigned NE = NX + NQ;

  // A random design of the shape a sampled ESO has (Phi = I + A~ Ts with
  // random dense coupling, Ct picking the first NY states), with random F, G
  // (F's extended block of full rank with probability 1) and limits.
  static G random(std::mt19937& rng, bool current, bool measured) {
    std::uniform_real_distribution<double> d(-2, 2), pos(0.5, 5);
    G g{};
    g.form = current ? core::EsoForm::current : core::EsoForm::predictor;
    g.Ts = T(0.001);
    for (unsigned i = 0; i < NE; ++i) {
      for (unsigned j = 0; j < NE; ++j) g.Phi[i][j] = T((i == j ? 1.0 : 0.0) + 0.01 * d(rng));
      for (unsigned j = 0; j < NU; ++j) g.Gam[i][j] = T(0.01 * d(rng));
      for (unsigned j = 0; j < NY; ++j) g.Lp[i][j] = current ? T(0) : T(0.1 * pos(rng));
      for (unsigned j = 0; j < NY; ++j) g.M[i][j] = current ? T(0.1 * pos(rng)) : T(0);
    }
    for (unsigned i = 0; i < NY; ++i) g.Ct[i][i] = T(1);
    for (unsigned i = 0; i < NU; ++i) {
      for (unsigned j = 0; j < NE; ++j) g.F[i][j] = T(d(rng) * 10);
      for (unsigned j = 0; j < NX; ++j) g.G[i][j] = measured ? T(d(rng)) : T(0);
      g.u_min[i] = T(-pos(rng) * 20);
      g.u_max[i] = T(pos(rng) * 20);
    }
    g.use_measured_state = measured;
    const T inf = std::numeric_limits<T>::infinity();
    for (unsigned i = 0; i < NY; ++i) g.y_min[i] = -inf, g.y_max[i] = inf;
    for (unsigned i = 0; i < NX; ++i) g.x_min[i] = -inf, g.x_max[i] = inf;
    return g;
  }

  // The estimate the law acts on (e, or e + M (y - Ct e)), in long double.
  static void law_estimate(const G& g, const T (&e)[NE], const T (&y)[NY], LD (&ec)[NE]) {
    for (unsigned i = 0; i < NE; ++i) ec[i] = e[i];
    if (g.form != core::EsoForm::current) return;
    for (unsigned k = 0; k < NY; ++k) {
      LD nu = y[k];
      for (unsigned j = 0; j < NE; ++j) nu -= LD(g.Ct[k][j]) * e[j];
      for (unsigned i = 0; i < NE; ++i) ec[i] += LD(g.M[i][k]) * nu;
    }
  }

  // A0 of bumpless.hpp for input i.
  static LD abs_sum(const G& g, const LD (&ec)[NE], const T* x, unsigned i) {
    LD a = 0;
    for (unsigned j = 0; j < NE; ++j) a += std::fabs(LD(g.F[i][j]) * ec[j]);
    if (x != nullptr)
      for (unsigned j = 0; j < NX; ++j) a += std::fabs(LD(g.G[i][j]) * x[j]);
    return a;
  }
};

// cond_2 of F_q F_q' (symmetric positive definite), the factor of the bound
// for NU > 1: closed form for 1x1 and 2x2.
template <typename G>
LD cond_fq(const G& g) {
  constexpr unsigned NX = G::kNX, NQ = G::kNQ, NU = G::kNU;
  if (NU == 1) return 1;
  LD W[2][2] = {};
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned k = 0; k < 2; ++k)
      for (unsigned j = 0; j < NQ; ++j) W[i][k] += LD(g.F[i][NX + j]) * g.F[k][NX + j];
  const LD tr = W[0][0] + W[1][1], det = W[0][0] * W[1][1] - W[0][1] * W[1][0];
  const LD disc = std::sqrt(std::max(LD(0), tr * tr / 4 - det));
  return (tr / 2 + disc) / (tr / 2 - disc);
}

// Engage after a random manual phase (tracked or not): the first ADRC u is
// the manual u within (2n+6) eps (3 A0 + 2|u*|) cond, n = NE + NX, eps the
// unit roundoff: the bound bumpless.hpp derives.
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
void check_engage(unsigned seed, bool current, bool measured) {
  using D = Design<T, NX, NQ, NU, NY>;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const typename D::G g = D::random(rng, current, measured);
    core::Controller<T, NX, NQ, NU, NY> c(g);
    T y[NY], x[NX], um[NU], u[NU];
    c.disengage();
    const int manual = trial % 3 == 0 ? 0 : 1 + static_cast<int>(rng() % 50);
    for (int k = 0; k <= manual; ++k) {
      for (auto& v : y) v = T(d(rng));
      for (auto& v : x) v = T(d(rng));
      for (unsigned i = 0; i < NU; ++i) um[i] = T(g.u_min[i] + (g.u_max[i] - g.u_min[i]) * (0.5 + 0.5 * d(rng)));
      if (k < manual) {
        ASSERT_EQ(measured ? c.track(y, x, um) : c.track(y, um), core::kOk);
        ASSERT_EQ(c.step(y, u), core::kDisengaged);  // the hand-back holds u = the last applied
        for (unsigned i = 0; i < NU; ++i) ASSERT_EQ(u[i], um[i]);
      }
    }
    LD ec[D::NE];
    D::law_estimate(g, c.state(), y, ec);
    const core::Status s = measured ? c.engage(y, x, um, u) : c.engage(y, um, u);
    ASSERT_FALSE(core::is_fault(s)) << "trial " << trial;
    ASSERT_TRUE(c.is_engaged());
    const LD eps = std::numeric_limits<T>::epsilon() / 2, n = D::NE + NX, kappa = cond_fq(g);
    LD a0 = 0, umax = 0;  // NU > 1: the maxima over the inputs
    for (unsigned i = 0; i < NU; ++i) {
      a0 = std::max(a0, D::abs_sum(g, ec, measured ? x : nullptr, i));
      umax = std::max(umax, std::fabs(LD(um[i])));
    }
    for (unsigned i = 0; i < NU; ++i) {
      const LD bound = (2 * n + 6) * eps * (3 * a0 + 2 * umax) * kappa;
      EXPECT_LE(std::fabs(LD(u[i]) - um[i]), bound)
          << "trial " << trial << " input " << i << " NX " << NX << " NU " << NU << " float " << (sizeof(T) == 4)
          << " current " << current << " measured " << measured << " kappa " << kappa << " a0 " << a0;
      EXPECT_EQ(c.held_output()[i], u[i]);
    }
  }
}

TEST(CoreEngage, FirstOutputIsTheManualUWithinTheBound) {
  for (bool current : {false, true})
    for (bool measured : {false, true}) {
      check_engage<double, 2, 1, 1, 1>(1u, current, measured);
      check_engage<float, 2, 1, 1, 1>(2u, current, measured);
      check_engage<float, 3, 2, 2, 2>(3u, current, measured);  // the solve of F_q F_q'
      check_engage<double, 2, 2, 2, 1>(4u, current, measured);
    }
}

// The rate limit is never exceeded, the input limits hold, kRateLimited says
// when it acted, and the ESO is fed exactly the applied u (the update of
// gains.hpp recomputed in long double from the returned u; tolerance: the
// n + 2 roundings of each sum, 4 n eps of its absolute sum).
TEST(CoreRateLimit, NeverExceededAndTheEsoSeesTheAppliedU) {
  using D = Design<float, 2, 1, 1, 1>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const D::G g = D::random(rng, trial % 2 == 1, false);
    core::Controller<float, 2, 1, 1, 1> c(g);
    const float du[1] = {float(0.01 + std::fabs(d(rng)))};
    ASSERT_TRUE(c.set_rate_limit(du));
    float u[1], prev = 0, y[1];
    bool limited = false;
    for (int k = 0; k < 300; ++k) {
      y[0] = float(5 * d(rng));  // steps that ask for large moves of u
      float e[3];
      for (unsigned i = 0; i < 3; ++i) e[i] = c.state()[i];
      LD ec[3];
      D::law_estimate(g, e, y, ec);
      const core::Status s = c.step(y, u);
      if (core::is_fault(s)) break;
      const LD tol = std::numeric_limits<float>::epsilon() * (std::fabs(LD(prev)) + du[0]);
      ASSERT_LE(std::fabs(LD(u[0]) - prev), du[0] + tol) << trial << " " << k;
      ASSERT_GE(u[0], g.u_min[0]);
      ASSERT_LE(u[0], g.u_max[0]);
      if (s & core::kRateLimited) {
        limited = true;
        EXPECT_NEAR(std::fabs(LD(u[0]) - prev), du[0], tol);
      }
      for (unsigned i = 0; i < 3; ++i) {
        LD next = LD(g.Gam[i][0]) * u[0], abs = std::fabs(next);
        for (unsigned j = 0; j < 3; ++j) next += LD(g.Phi[i][j]) * ec[j], abs += std::fabs(LD(g.Phi[i][j]) * ec[j]);
        const LD nu = LD(y[0]) - e[0];
        next += LD(g.Lp[i][0]) * nu, abs += std::fabs(LD(g.Lp[i][0]) * nu);
        const LD tol_e = 4 * 3 * std::numeric_limits<float>::epsilon() * (abs + 1 + std::fabs(LD(y[0])));
        ASSERT_NEAR(c.state()[i], next, tol_e) << trial << " " << k;
      }
      prev = u[0];
    }
    EXPECT_TRUE(limited) << trial;
  }
}

TEST(CoreRateLimit, RefusesBadLimits) {
  using D = Design<double, 2, 1, 1, 1>;
  std::mt19937 rng(8);
  const D::G g = D::random(rng, false, false);
  core::Controller<double, 2, 1, 1, 1> c(g);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    const double du[1] = {bad};
    EXPECT_FALSE(c.set_rate_limit(du));
    EXPECT_EQ(c.rate_limit(), nullptr);
  }
}

// A scheduled switch between two random designs: u at the switch is the last
// applied u within the engage bound of the new gains.
TEST(CoreGainSwitch, UContinuousAcrossTheSwitch) {
  using D = Design<double, 2, 1, 1, 1>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const D::G a = D::random(rng, trial % 2 == 0, false), b = D::random(rng, trial % 3 == 0, false);
    core::Controller<double, 2, 1, 1, 1> c(a);
    double y[1], u[1];
    for (int k = 0; k < 20; ++k) {
      y[0] = 0.1 * d(rng);
      c.step(y, u);
    }
    const double last = c.held_output()[0];
    y[0] = 0.1 * d(rng);
    LD ec[3];
    D::law_estimate(b, c.state(), y, ec);
    ASSERT_FALSE(core::is_fault(c.switch_gains(b, y, u)));
    ASSERT_EQ(&c.gains(), &b);
    const LD bound = (2 * 5 + 6) * (std::numeric_limits<double>::epsilon() / 2) *
                     (3 * D::abs_sum(b, ec, nullptr, 0) + 2 * std::fabs(last));
    const double target = std::min(std::max(last, b.u_min[0]), b.u_max[0]);  // the new limits hold
    EXPECT_LE(std::fabs(LD(u[0]) - target), bound) << trial;
  }
}

// Hostile inputs in a random mix of step, track, engage, disengage and
// switch: u is always finite and within the limits.
TEST(CoreRuntime, NeverANonFiniteU) {
  using D = Design<float, 2, 1, 1, 1>;
  std::mt19937 rng(13);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float hostile[] = {nan, inf, -inf, 1e30f, -1e30f, 3.4e38f, 1e-40f, 0.5f, -2.0f};
  for (int trial = 0; trial < 50; ++trial) {
    const D::G a = D::random(rng, trial % 2 == 0, false), b = D::random(rng, trial % 2 == 1, false);
    core::Controller<float, 2, 1, 1, 1> c(a);
    const float du[1] = {0.5f};
    if (trial % 2) c.set_rate_limit(du);
    float u[1];
    for (int k = 0; k < 400; ++k) {
      const float y[1] = {hostile[rng() % 9]}, um[1] = {hostile[rng() % 9]};
      switch (rng() % 6) {
        case 0: c.track(y, um); break;
        case 1: c.engage(y, um, u); break;
        case 2: c.disengage(); break;
        case 3: c.switch_gains(rng() % 2 ? a : b, y, u); break;
        default: c.step(y, u);
      }
      c.step(y, u);
      ASSERT_TRUE(std::isfinite(u[0])) << trial << " " << k;
      ASSERT_TRUE(std::isfinite(c.held_output()[0]));
      for (float e : c.state()) ASSERT_TRUE(std::isfinite(e));
      if (c.is_engaged() && !core::is_fault(c.last_status())) {
        ASSERT_GE(u[0], c.gains().u_min[0]);
        ASSERT_LE(u[0], c.gains().u_max[0]);
      }
    }
  }
}

}  // namespace

namespace {

// StaticController (the generated header's form) runs the same engage, rate
// limit and hand-back: the same u as Controller, sample by sample (Skip only
// drops exact zeros and ones, so the values agree bit for bit here, where no
// sum is zero).
struct StaticGains {
  static constexpr core::Gains<double, 1, 1, 1, 1> g = {
      core::EsoForm::current, 0.01, {{1.0, 0.01}, {0.0, 1.0}}, {{0.02}, {0.0}}, {{0.0}, {0.0}},
      {{0.5}, {4.0}}, {{1.0, 0.0}}, {{2.0, 1.0}}, {{0.0}}, false, {-5.0}, {5.0}, {-1e300}, {1e300}, {-1e300}, {1e300}};
};
constexpr core::Gains<double, 1, 1, 1, 1> StaticGains::g;

TEST(CoreRuntime, StaticControllerMatchesController) {
  core::Controller<double, 1, 1, 1, 1> a(StaticGains::g);
  core::StaticController<core::Gains<double, 1, 1, 1, 1>, StaticGains::g> b;
  const double du[1] = {0.05};
  a.set_rate_limit(du);
  b.set_rate_limit(du);
  a.disengage();
  b.disengage();
  double ua[1], ub[1];
  for (int k = 0; k < 200; ++k) {
    const double y[1] = {std::sin(0.1 * k) + 0.3}, um[1] = {0.7};
    core::Status sa, sb;
    if (k < 50) {
      sa = a.track(y, um);
      sb = b.track(y, um);
    } else if (k == 50) {
      sa = a.engage(y, um, ua);
      sb = b.engage(y, um, ub);
    } else {
      sa = a.step(y, ua);
      sb = b.step(y, ub);
    }
    ASSERT_EQ(sa, sb) << k;
    if (k >= 50) {
      ASSERT_EQ(ua[0], ub[0]) << k;
    }
  }
}

}  // namespace

namespace {

// A zero-padded instantiation (Python's MIMO path: design::to_padded_gains):
// the padded input's F row is zero, so the extended state cannot move it;
// engage leaves it out when its target is 0 (its u is then exactly 0) and
// refuses a non-zero target there (kStateFault, still disengaged).
TEST(CoreEngage, PaddedInputIsLeftOut) {
  using D = Design<double, 2, 1, 2, 1>;
  std::mt19937 rng(21);
  D::G g = D::random(rng, false, false);
  for (unsigned j = 0; j < 3; ++j) g.F[1][j] = 0.0;
  for (unsigned i = 0; i < 3; ++i) g.Gam[i][1] = 0.0;
  core::Controller<double, 2, 1, 2, 1> c(g);
  c.disengage();
  const double y[1] = {0.1}, bad[2] = {0.3, 0.2}, ok[2] = {0.3, 0.0};
  double u[2];
  EXPECT_EQ(c.engage(y, bad, u), core::kStateFault);
  EXPECT_FALSE(c.is_engaged());
  LD ec[3];
  D::law_estimate(g, c.state(), y, ec);
  ASSERT_FALSE(core::is_fault(c.engage(y, ok, u)));
  EXPECT_TRUE(c.is_engaged());
  const LD bound = (2 * 5 + 6) * (std::numeric_limits<double>::epsilon() / 2) * (3 * D::abs_sum(g, ec, nullptr, 0) + 2 * 0.3);
  EXPECT_LE(std::fabs(LD(u[0]) - 0.3), bound);
  EXPECT_EQ(u[1], 0.0);
}

}  // namespace

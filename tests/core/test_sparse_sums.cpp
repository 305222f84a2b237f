// The core's sums may skip the gains' structural zeros and ones (core::Sum,
// scalar.hpp; on this host only with Skip forced on, as below) and test
// finiteness on the bits. The claim is that this changes
// no value: here the controller runs against the plain dense loops of the
// update equations (core/gains.hpp), written out independently below, on
// gains full of 0, 1 and -0 entries, in float and double, both ESO forms, with
// and without the G term and through saturation. Every u and state entry must
// compare equal (==; the only freedom is the sign of a zero sum).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "adrc/core/controller.hpp"

namespace {

namespace core = adrc::core;

// A deterministic generator (no <random> distributions, whose output varies
// between standard libraries): splitmix64.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // 0, -0, 1 or a general value, a quarter each.
  template <typename T>
  T coefficient(double scale) {
    switch (next() % 4) {
      case 0: return T(0);
      case 1: return -T(0);
      case 2: return T(1);
      default: return static_cast<T>(scale * (2 * uniform() - 1));
    }
  }
};

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
struct Reference {
  static constexpr unsigned NE = NX + NQ;
  const core::Gains<T, NX, NQ, NU, NY>& g;
  T e[NE] = {};
  // The update equations as plain dense loops; returns false if saturated.
  bool step(const T (&y)[NY], const T* x, T (&u)[NU]) {
    T nu[NY];
    for (unsigned i = 0; i < NY; ++i) {
      T s = y[i];
      for (unsigned j = 0; j < NE; ++j) s -= g.Ct[i][j] * e[j];
      nu[i] = s;
    }
    const bool current = g.form == core::EsoForm::current;
    T ec[NE];
    for (unsigned i = 0; i < NE; ++i) {
      T s = e[i];
      if (current)
        for (unsigned j = 0; j < NY; ++j) s += g.M[i][j] * nu[j];
      ec[i] = s;
    }
    bool sat = false;
    for (unsigned i = 0; i < NU; ++i) {
      T s = T(0);
      for (unsigned j = 0; j < NE; ++j) s -= g.F[i][j] * ec[j];
      if (x)
        for (unsigned j = 0; j < NX; ++j) s -= g.G[i][j] * x[j];
      const T v = s < g.u_min[i] ? g.u_min[i] : (s > g.u_max[i] ? g.u_max[i] : s);
      sat = sat || v != s;
      u[i] = v;
    }
    T next[NE];
    for (unsigned i = 0; i < NE; ++i) {
      T s = T(0);
      for (unsigned j = 0; j < NE; ++j) s += g.Phi[i][j] * ec[j];
      for (unsigned j = 0; j < NU; ++j) s += g.Gam[i][j] * u[j];
      if (!current)
        for (unsigned j = 0; j < NY; ++j) s += g.Lp[i][j] * nu[j];
      next[i] = s;
    }
    for (unsigned i = 0; i < NE; ++i) e[i] = next[i];
    return !sat;
  }
};

// The step with the skipping sums forced on (Sum<T, true>), as on a chip
// without an FPU or with compile-time gains, but with the gains read at run
// time, so that the skips are taken on this host too.
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
class Skipping : public core::detail::EsoState<T, NX + NQ, NU> {
 public:
  explicit Skipping(const core::Gains<T, NX, NQ, NU, NY>& g) : g_(g) {}
  core::Status step(const T (&y)[NY], const T* x, T (&u)[NU]) {
    return core::detail::eso_step<true>(g_, this->xhat_, this->u_hold_, y, x, u);
  }

 private:
  const core::Gains<T, NX, NQ, NU, NY>& g_;
};

// Adds the number of saturated steps to *saturated.
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
void compare(std::uint64_t seed, core::EsoForm form, bool measured, int* saturated) {
  using C = core::Controller<T, NX, NQ, NU, NY>;
  constexpr unsigned NE = NX + NQ;
  Rng r{seed};
  typename C::GainsType g{};
  g.form = form;
  g.Ts = T(0.001);
  // Phi: diagonal 0, -0, 1 or |.| < 1, off the diagonal |.| <= 0.02, so that
  // the states grow at most geometrically and stay finite over the 100 steps.
  for (unsigned i = 0; i < NE; ++i)
    for (unsigned j = 0; j < NE; ++j) g.Phi[i][j] = i == j ? r.coefficient<T>(1) : r.coefficient<T>(1) * T(0.02);
  for (unsigned i = 0; i < NE; ++i) {
    for (unsigned j = 0; j < NU; ++j) g.Gam[i][j] = r.coefficient<T>(0.2) / T(4);
    for (unsigned j = 0; j < NY; ++j) {
      g.Lp[i][j] = r.coefficient<T>(0.3) / T(4);
      g.M[i][j] = r.coefficient<T>(0.3) / T(4);
    }
  }
  for (unsigned i = 0; i < NY; ++i)
    for (unsigned j = 0; j < NE; ++j) g.Ct[i][j] = r.coefficient<T>(1);
  for (unsigned i = 0; i < NU; ++i) {
    for (unsigned j = 0; j < NE; ++j) g.F[i][j] = r.coefficient<T>(3);
    for (unsigned j = 0; j < NX; ++j) g.G[i][j] = r.coefficient<T>(3);
    g.u_min[i] = T(-0.5);
    g.u_max[i] = T(0.5);
  }
  g.use_measured_state = measured;
  for (unsigned i = 0; i < NY; ++i) {
    g.y_min[i] = T(-100);
    g.y_max[i] = T(100);
  }
  for (unsigned i = 0; i < NX; ++i) {
    g.x_min[i] = T(-100);
    g.x_max[i] = T(100);
  }
  C c(g);  // skips only with software floating point (Sum's default)
  Skipping<T, NX, NQ, NU, NY> sk(g);
  Reference<T, NX, NQ, NU, NY> ref{g};
  for (int k = 0; k < 100; ++k) {
    T y[NY], x[NX], u[NU], ur[NU];
    for (unsigned i = 0; i < NY; ++i) y[i] = static_cast<T>(std::sin(0.1 * k + i) * (k % 7 == 0 ? 5.0 : 1.0));
    for (unsigned i = 0; i < NX; ++i) x[i] = static_cast<T>(std::cos(0.07 * k + i));
    const core::Status st = measured ? c.step(y, x, u) : c.step(y, u);
    const bool unsat = ref.step(y, measured ? x : nullptr, ur);
    ASSERT_FALSE(core::is_fault(st)) << "k = " << k;
    EXPECT_EQ((st & core::kSaturated) == 0, unsat) << "k = " << k;
    *saturated += unsat ? 0 : 1;
    for (unsigned i = 0; i < NU; ++i) ASSERT_EQ(u[i], ur[i]) << "seed " << seed << " k = " << k << " u" << i;
    for (unsigned i = 0; i < NE; ++i) ASSERT_EQ(c.state()[i], ref.e[i]) << "seed " << seed << " k = " << k << " e" << i;
    T us[NU];
    const core::Status ss = sk.step(y, measured ? x : nullptr, us);
    ASSERT_EQ(ss, st) << "k = " << k;
    for (unsigned i = 0; i < NU; ++i) ASSERT_EQ(us[i], ur[i]) << "skipping, seed " << seed << " k = " << k << " u" << i;
    for (unsigned i = 0; i < NE; ++i)
      ASSERT_EQ(sk.state()[i], ref.e[i]) << "skipping, seed " << seed << " k = " << k << " e" << i;
  }
}

TEST(CoreSparseSums, EqualToTheDenseLoops) {
  int saturated = 0, steps = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    for (auto form : {core::EsoForm::predictor, core::EsoForm::current})
      for (bool measured : {false, true}) {
        compare<float, 2, 1, 1, 1>(seed, form, measured, &saturated);
        compare<double, 2, 1, 1, 1>(seed, form, measured, &saturated);
        compare<float, 4, 2, 2, 2>(seed, form, measured, &saturated);
        compare<double, 3, 3, 2, 1>(seed, form, measured, &saturated);
        steps += 4 * 100;
      }
  // Both branches of the clamp are exercised (about a third of the steps here).
  EXPECT_GT(saturated, steps / 10);
  EXPECT_LT(saturated, steps - steps / 10);
}

TEST(CoreSparseSums, BitTestsAgreeWithTheArithmetic) {
  const float fv[] = {0.0f, -0.0f, 1.0f, -1.0f, 1.0000001f, 0.99999994f, 1e-45f, 3.4e38f, INFINITY, -INFINITY, NAN};
  for (float v : fv) {
    EXPECT_EQ(core::is_zero(v), v == 0.0f) << v;
    EXPECT_EQ(core::is_one(v), v == 1.0f) << v;
    EXPECT_EQ(core::is_finite(v), std::isfinite(v)) << v;
  }
  const double dv[] = {0.0, -0.0, 1.0, -1.0, 1.0000000000000002, 5e-324, 1.7e308, INFINITY, -INFINITY, NAN};
  for (double v : dv) {
    EXPECT_EQ(core::is_zero(v), v == 0.0) << v;
    EXPECT_EQ(core::is_one(v), v == 1.0) << v;
    EXPECT_EQ(core::is_finite(v), std::isfinite(v)) << v;
  }
}

}  // namespace

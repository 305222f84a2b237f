// `adrc design --emit-header --fixed-point`: the generated fixed-point header
// compiles on its own (emit_fixed_test_util.hpp's checker) and one step of
// its controller is checked against the double reference
// core::Controller<double> of the same design (design::to_gains<double>, an
// independent path: the float core and the design layer, not the emitter's
// arithmetic): from random states, measurements and held outputs inside the
// proven bounds, |e+_fix - e+_double| <= kStepErrorE, |u_fix - u_double|
// <= kStepErrorU, the header's one-step bounds. The closed loop is in
// emit_fixed_closed_loop_test.cpp, range faults and refusals in
// emit_fixed_faults_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/scenario/scenario.hpp"
#include "../scenario/scenario_test_util.hpp"
#include "emit_fixed_test_util.hpp"

namespace adrc::codegen {
namespace {

using namespace fixed_test;
using scenario::test::shipped;
using ::testing::HasSubstr;

// One step from random states inside kBoundE (read from the header's text as
// the emitter's claim, but the comparison is against the double core), random
// held outputs inside the limits and random y (x) inside the ranges.
template <unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
void check_one_step(const std::string& tag, const std::string& header, const design::Design& d,
                    const std::vector<double>& ylo, const std::vector<double>& yhi, const std::vector<double>& xlo,
                    const std::vector<double>& xhi) {
  constexpr unsigned NE = NX + NQ;
  const bool measured = d.G.size() > 0;
  const Compiled c = compile(tag, header, measured);
  if (!c.ok) return;
  const Info in = info(c, NX, measured);
  ASSERT_EQ(in.ne, NE);
  // The state bounds from the header's kBoundE line.
  const auto p = header.find("kBoundE[NE] = {");
  ASSERT_NE(p, std::string::npos);
  std::istringstream bs(header.substr(p + 15));
  double bound[NE];
  for (unsigned i = 0; i < NE; ++i) {
    bs >> bound[i];
    bs.ignore(1);
  }
  EXPECT_THAT(header, ::testing::Not(HasSubstr("quantized to 0")));
  const auto g = design::to_gains<double, NX, NQ, NU, NY>(d);
  const auto gq = quantized_gains(g);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::ostringstream input;
  input << "step\n";
  struct Rec {
    double e[NE], u0[NU], y[NY], x[NX];
  };
  std::vector<Rec> recs;
  const int kN = 3000;
  for (int k = 0; k < kN; ++k) {
    Rec r{};
    // Half the states anywhere in the bounds (u mostly saturated), half
    // scaled down by up to 10^-5 (u mostly not).
    const double scale = k % 2 ? 1.0 : std::pow(10.0, -2.5 * (uni(rng) + 1));
    for (unsigned i = 0; i < NE; ++i) {
      const long long v = std::llround(std::ldexp(uni(rng) * scale * bound[i], in.qe[i]));
      r.e[i] = q2d(v, in.qe[i]);
      input << v << " ";
    }
    for (unsigned i = 0; i < NU; ++i) {
      const long long v = std::llround(std::ldexp(uni(rng) * g.u_max[i], in.qu[i]));
      r.u0[i] = q2d(v, in.qu[i]);
      input << v << " ";
    }
    for (unsigned i = 0; i < NY; ++i) {
      const double t = 0.5 * (uni(rng) + 1);
      const long long v = std::llround(std::ldexp(ylo[i] + t * (yhi[i] - ylo[i]), in.qy[i]));
      r.y[i] = q2d(v, in.qy[i]);
      input << v << " ";
    }
    for (unsigned i = 0; i < NX; ++i) {
      const double t = 0.5 * (uni(rng) + 1);
      const long long v = measured ? std::llround(std::ldexp(xlo[i] + t * (xhi[i] - xlo[i]), in.qx[i])) : 0;
      r.x[i] = measured ? q2d(v, in.qx[i]) : 0.0;
      input << v << " ";
    }
    input << "\n";
    recs.push_back(r);
  }
  std::istringstream out(run(c, input.str(), "step"));
  double zero;
  out >> zero;
  double worst_e[NE] = {}, worst_u[NU] = {}, worst_qe[NE] = {}, worst_qu[NU] = {};
  int saturated = 0;
  for (const Rec& r : recs) {
    int st;
    long long e1[NE], u1[NU];
    out >> st;
    for (unsigned i = 0; i < NE; ++i) out >> e1[i];
    for (unsigned i = 0; i < NU; ++i) out >> u1[i];
    ASSERT_TRUE(static_cast<bool>(out)) << "checker output ended early";
    core::Controller<double, NX, NQ, NU, NY> ref(g);
    ref.reset(r.e, r.u0);
    double u[NU];
    const core::Status sd = measured ? ref.step(r.y, r.x, u) : ref.step(r.y, u);
    ASSERT_EQ(st & ~core::kSaturated, 0) << "fixed-point fault inside the bounds";
    ASSERT_EQ(st, sd) << "saturation flags differ";
    saturated += (st & core::kSaturated) != 0;
    for (unsigned i = 0; i < NE; ++i)
      worst_e[i] = std::max(worst_e[i], std::fabs(q2d(e1[i], in.qe[i]) - ref.state()[i]) / in.re[i]);
    for (unsigned i = 0; i < NU; ++i)
      worst_u[i] = std::max(worst_u[i], std::fabs(q2d(u1[i], in.qu[i]) - u[i]) / in.ru[i]);
    // The same step with the quantized gains: rounding alone, kRoundError*.
    core::Controller<double, NX, NQ, NU, NY> refq(gq);
    refq.reset(r.e, r.u0);
    if (measured)
      refq.step(r.y, r.x, u);
    else
      refq.step(r.y, u);
    for (unsigned i = 0; i < NE; ++i)
      worst_qe[i] = std::max(worst_qe[i], std::fabs(q2d(e1[i], in.qe[i]) - refq.state()[i]) / in.qe_err[i]);
    for (unsigned i = 0; i < NU; ++i)
      worst_qu[i] = std::max(worst_qu[i], std::fabs(q2d(u1[i], in.qu[i]) - u[i]) / in.qu_err[i]);
  }
  for (unsigned i = 0; i < NE; ++i) {
    EXPECT_LE(worst_qe[i], 1.0) << tag << " e[" << i << "] rounding bound " << in.qe_err[i];
    EXPECT_GT(worst_qe[i], 1e-3) << tag << " e[" << i << "] rounding bound " << in.qe_err[i] << " is loose";
  }
  for (unsigned i = 0; i < NU; ++i) {
    EXPECT_LE(worst_qu[i], 1.0) << tag << " u[" << i << "] rounding bound " << in.qu_err[i];
    EXPECT_GT(worst_qu[i], 1e-3) << tag << " u[" << i << "] rounding bound " << in.qu_err[i] << " is loose";
  }
  // The bounds hold (ratio <= 1), and are not vacuous: within a factor 1000
  // of the worst error seen (else they would not say much).
  for (unsigned i = 0; i < NE; ++i) {
    EXPECT_LE(worst_e[i], 1.0) << tag << " e[" << i << "] bound " << in.re[i];
    EXPECT_GT(worst_e[i], 1e-3) << tag << " e[" << i << "] bound " << in.re[i] << " is loose";
  }
  for (unsigned i = 0; i < NU; ++i) {
    EXPECT_LE(worst_u[i], 1.0) << tag << " u[" << i << "] bound " << in.ru[i];
    EXPECT_GT(worst_u[i], 1e-3) << tag << " u[" << i << "] bound " << in.ru[i] << " is loose";
  }
  EXPECT_GT(saturated, 0) << "the sample should drive u into saturation too";
  EXPECT_LT(saturated, kN) << "the sample should leave u unsaturated too";
}

TEST(EmitFixedHeader, CaseStudyOneStepWithinTheStatedBound) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  const std::string h = emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2}));
  // The baseline's 11 multiplications less Phi(1,1) = 1 + a22 Ts, which
  // quantizes to 1 (a shifted add).
  EXPECT_THAT(h, HasSubstr("10 16x32 products"));
  check_one_step<2, 1, 1, 1>("cs", h, d, {-2}, {2}, {}, {});
}

// MIMO beyond the simulator's fixed sizes: the three-carts example (n = 6,
// q = 3, m = r = 3) at 1 ms; the emitter and its bounds are size-generic.
TEST(EmitFixedHeader, MimoThreeCartsOneStepWithinTheStatedBound) {
  std::ifstream f(shipped("examples/three_carts_mimo.toml"));
  std::stringstream text;
  text << f.rdbuf() << "\n[sampling]\nTs = 0.001\n";
  const scenario::Scenario s = scenario::parse_scenario(text.str(), "three_carts_mimo.toml");
  const scenario::GammaCase& c = scenario::find_case(s, "diag(0,5,0,5,0,5)");
  const design::Design d = scenario::design_case(s, c);
  const std::vector<double> lo(3, -0.5), hi(3, 0.5);
  check_one_step<6, 3, 3, 3>("carts", emit_fixed_header(s, c, d, ranges(lo, hi)), d, lo, hi, {}, {});
}

TEST(EmitFixedHeader, CaseStudy10kHzOneStepWithinTheStatedBound) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study_10khz.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  check_one_step<2, 1, 1, 1>("cs10k", emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2})), d, {-2}, {2},
                             {}, {});
}

TEST(EmitFixedHeader, IwpWithMeasuredStateOneStepWithinTheStatedBound) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_iwp.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, "[1,20]"));
  HeaderOptions o = ranges({-0.5}, {0.5});
  o.x_min = {-0.5, -35};
  o.x_max = {0.5, 35};
  check_one_step<2, 1, 1, 1>("iwp", emit_fixed_header(s, scenario::find_case(s, "[1,20]"), d, o), d, {-0.5}, {0.5},
                             {-0.5, -35}, {0.5, 35});
}

TEST(EmitFixedHeader, CaseStudyCurrentFormOneStepWithinTheStatedBound) {
  scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  s.spec.form = core::EsoForm::current;
  s.spec.discretization = design::EsoDiscretization::zoh;
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  check_one_step<2, 1, 1, 1>("cs_current", emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2})), d, {-2},
                             {2}, {}, {});
}

}  // namespace
}  // namespace adrc::codegen

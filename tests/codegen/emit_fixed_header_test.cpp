// `adrc design --emit-header --fixed-point`: the generated fixed-point header
// compiles on its own (host compiler, -std=c++14 -Wpedantic -Wconversion
// -Werror, as avr-gcc 5.4 sees it) and its controller is checked against the
// double reference core::Controller<double> of the same design
// (design::to_gains<double>, an independent path: the float core and the
// design layer, not the emitter's arithmetic):
//   - one step from random states, measurements and held outputs inside the
//     proven bounds: |e+_fix - e+_double| <= kStepErrorE, |u_fix - u_double|
//     <= kStepErrorU, the header's one-step bounds;
//   - the case study in closed loop with its plant: max |u_fix - u_double|
//     within the bound propagated from those one-step bounds through the
//     sampled closed loop (derivation at ClosedLoop below), and the IAE;
//   - range faults, and the refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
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

namespace adrc::codegen {
namespace {

using scenario::test::shipped;
using ::testing::HasSubstr;

// ---- shared with the checker program (pasted between the markers) ----
// The case-study loop: a ZOH-sampled plant x+ = Ad x + Bu u + Bd d, y = C x,
// regulated to 0 from x0, with a disturbance step and a sinusoid on the
// B_f channel; noise0 is added to the first measurement. step(y) returns
// the controller's u. Records u and y per sample; returns the IAE.
struct Loop {
  int n = 2, steps = 0;
  double Ad[2][2], Bu[2], Bd[2], C[2], x0[2], Ts = 0;
  double d_step = 0, t_step = 0, d_amp = 0, d_freq = 0, noise0 = 0;
};

template <class Step>
double run_loop(const Loop& p, Step step, std::vector<double>& u_out, std::vector<double>& y_out) {
  double x[2] = {p.x0[0], p.x0[1]}, iae = 0;
  u_out.assign(static_cast<std::size_t>(p.steps), 0.0);
  y_out.assign(static_cast<std::size_t>(p.steps), 0.0);
  for (int k = 0; k < p.steps; ++k) {
    const double t = k * p.Ts;
    const double y = p.C[0] * x[0] + p.C[1] * x[1];
    const double u = step(y + (k == 0 ? p.noise0 : 0.0));
    u_out[static_cast<std::size_t>(k)] = u;
    y_out[static_cast<std::size_t>(k)] = y;
    iae += std::fabs(y) * p.Ts;
    const double d = (t >= p.t_step ? p.d_step : 0.0) + p.d_amp * std::sin(p.d_freq * t);
    const double n0 = p.Ad[0][0] * x[0] + p.Ad[0][1] * x[1] + p.Bu[0] * u + p.Bd[0] * d;
    const double n1 = p.Ad[1][0] * x[0] + p.Ad[1][1] * x[1] + p.Bu[1] * u + p.Bd[1] * d;
    x[0] = n0;
    x[1] = n1;
  }
  return iae;
}
// ---- end of shared code ----

std::string read_text(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string shared_code() {
  const std::string me = read_text(std::string(ADRC_SOURCE_DIR) + "/tests/codegen/emit_fixed_header_test.cpp");
  const std::string a = "// ---- shared with the checker", b = "// ---- end of shared code";
  const auto i = me.find(a), j = me.find(b);
  if (i == std::string::npos || j == std::string::npos) return "";
  return me.substr(i, j - i);
}

// The checker: reads a mode and records on stdin, answers on stdout.
//   "info": NE NU NY, Q formats, kStepErrorE, kStepErrorU
//   "step" then records (e raw[NE], u0 raw[NU], y raw[NY], x raw[NX]):
//          status, e+ raw, u raw
//   "loop" then a Loop: per sample u y status
std::string checker_source(const std::string& ns, bool measured) {
  std::string c = "#include <cmath>\n#include <cstdio>\n#include <iostream>\n#include <string>\n#include <vector>\n"
                  "#include \"gains.h\"\nnamespace chk {\n" + shared_code() + "}\n";
  c += "namespace g = " + ns + ";\nnamespace fx = adrc::core::fixed;\n";
  c += R"(int main() {
  std::string mode;
  std::cin >> mode;
  std::printf("%.17g", 0.0);
  std::printf("\n");
  if (mode == "info") {
    std::printf("%u %u %u\n", g::NE, g::NU, g::NY);
    for (unsigned i = 0; i < g::NE; ++i) std::printf("%d %.17g %.17g\n", g::kQe[i], g::kStepErrorE[i], g::kRoundErrorE[i]);
    for (unsigned i = 0; i < g::NU; ++i) std::printf("%d %.17g %.17g\n", g::kQu[i], g::kStepErrorU[i], g::kRoundErrorU[i]);
    for (unsigned i = 0; i < g::NY; ++i) std::printf("%d\n", g::kQy[i]);
)";
  c += measured ? "    for (unsigned i = 0; i < g::NX; ++i) std::printf(\"%d\\n\", g::kQx[i]);\n" : "";
  c += R"(    return 0;
  }
  if (mode == "step") {
    long long v;
    for (;;) {
      fx::q32 e[g::NE], u0[g::NU], y[g::NY], x[g::NX], u[g::NU];
      for (unsigned i = 0; i < g::NE; ++i) { if (!(std::cin >> v)) return 0; e[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NU; ++i) { std::cin >> v; u0[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NY; ++i) { std::cin >> v; y[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NX; ++i) { std::cin >> v; x[i] = static_cast<fx::q32>(v); }
      g::FixedController ctl;
      ctl.reset(e, u0);
)";
  c += measured ? "      const int st = ctl.step(y, x, u);\n" : "      (void)x;\n      const int st = ctl.step(y, u);\n";
  c += R"(      std::printf("%d", st);
      for (unsigned i = 0; i < g::NE; ++i) std::printf(" %ld", static_cast<long>(ctl.state()[i]));
      for (unsigned i = 0; i < g::NU; ++i) std::printf(" %ld", static_cast<long>(u[i]));
      std::printf("\n");
    }
  }
)";
  if (!measured)
    c += R"(  if (mode == "loop") {
    chk::Loop p;
    std::cin >> p.steps >> p.Ts;
    for (int i = 0; i < 2; ++i) std::cin >> p.Ad[i][0] >> p.Ad[i][1] >> p.Bu[i] >> p.Bd[i] >> p.C[i] >> p.x0[i];
    std::cin >> p.d_step >> p.t_step >> p.d_amp >> p.d_freq >> p.noise0;
    g::FixedController ctl;
    std::vector<int> sts;
    std::vector<double> u, y;
    chk::run_loop(p, [&](double yv) {
      fx::q32 yr[g::NY] = {}, ur[g::NU];  // the loop is SISO; sized by the header so MIMO headers compile
      yr[0] = fx::from_real(yv, g::kQy[0]);
      sts.push_back(ctl.step(yr, ur));
      return fx::to_real<double>(ur[0], g::kQu[0]);
    }, u, y);
    for (std::size_t k = 0; k < u.size(); ++k) std::printf("%.17g %.17g %d\n", u[k], y[k], sts[k]);
  }
)";
  c += "  return 0;\n}\n";
  return c;
}

struct Compiled {
  std::filesystem::path dir;
  std::string exe;
  bool ok = false;
};

Compiled compile(const std::string& tag, const std::string& header, bool measured) {
  Compiled r;
  r.dir = std::filesystem::path(ADRC_BINARY_DIR) / "tests" / "io" / ("emit_fixed_" + tag);
  std::filesystem::create_directories(r.dir);
  scenario::write_text_file((r.dir / "gains.h").string(), header);
  const auto p = header.find("namespace "), q = header.find(" {", p);
  std::ofstream(r.dir / "checker.cpp") << checker_source(header.substr(p + 10, q - p - 10), measured);
  r.exe = (r.dir / "checker").string();
  const std::string log = (r.dir / "compile.log").string();
  const int rc = std::system((std::string("'") + ADRC_CXX_COMPILER +
                              "' -std=c++14 -O1 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion "
                              "-Werror -I'" + ADRC_SOURCE_DIR + "/include' -I'" + r.dir.string() + "' '" +
                              (r.dir / "checker.cpp").string() + "' -o '" + r.exe + "' > '" + log + "' 2>&1")
                                 .c_str());
  r.ok = rc == 0;
  EXPECT_TRUE(r.ok) << "the generated header does not compile:\n" << read_text(log) << "\n" << header;
  return r;
}

std::string run(const Compiled& c, const std::string& input, const std::string& name) {
  const auto in = c.dir / (name + ".in"), out = c.dir / (name + ".out");
  std::ofstream(in) << input;
  const int rc = std::system(("'" + c.exe + "' < '" + in.string() + "' > '" + out.string() + "'").c_str());
  EXPECT_EQ(rc, 0);
  return read_text(out.string());
}

struct Info {
  unsigned ne = 0, nu = 0, ny = 0;
  std::vector<int> qe, qu, qy, qx;
  std::vector<double> re, ru, qe_err, qu_err;  // kStepError*, kRoundError*
};

Info info(const Compiled& c, unsigned nx, bool measured) {
  std::istringstream s(run(c, "info\n", "info"));
  Info i;
  double zero;
  s >> zero >> i.ne >> i.nu >> i.ny;
  i.qe.resize(i.ne);
  i.re.resize(i.ne);
  i.qu.resize(i.nu);
  i.ru.resize(i.nu);
  i.qy.resize(i.ny);
  i.qe_err.resize(i.ne);
  i.qu_err.resize(i.nu);
  for (unsigned k = 0; k < i.ne; ++k) s >> i.qe[k] >> i.re[k] >> i.qe_err[k];
  for (unsigned k = 0; k < i.nu; ++k) s >> i.qu[k] >> i.ru[k] >> i.qu_err[k];
  for (unsigned k = 0; k < i.ny; ++k) s >> i.qy[k];
  if (measured) {
    i.qx.resize(nx);
    for (unsigned k = 0; k < nx; ++k) s >> i.qx[k];
  }
  EXPECT_TRUE(static_cast<bool>(s)) << "bad info output";
  return i;
}

double q2d(long long v, int q) { return std::ldexp(static_cast<double>(v), -q); }

// A gain as the documented rule quantizes it (docs/fixed_point.md): 0 and
// +-1 exact, else an int16 mantissa m = round(g 2^k) with |g| 2^k in
// [2^14, 2^15), one bit less if rounding reaches 2^15. (The emitter's
// fallback for gains tiny against the ulp ratio does not arise in these
// designs: no header here reports one.)
double quantized(double g) {
  if (g == 0 || g == 1 || g == -1) return g;
  int e = 0;
  std::frexp(std::fabs(g), &e);
  int k = 15 - e;
  long long m = std::llround(std::ldexp(g, k));
  if (std::llabs(m) > 32767) m = std::llround(std::ldexp(g, --k));
  return std::ldexp(static_cast<double>(m), -k);
}

template <class G>
G quantized_gains(G g) {
  constexpr unsigned NE = G::kNE;
  for (unsigned i = 0; i < NE; ++i) {
    for (unsigned j = 0; j < NE; ++j) g.Phi[i][j] = quantized(g.Phi[i][j]);
    for (unsigned j = 0; j < G::kNU; ++j) g.Gam[i][j] = quantized(g.Gam[i][j]);
    for (unsigned j = 0; j < G::kNY; ++j) {
      g.Lp[i][j] = quantized(g.Lp[i][j]);
      g.M[i][j] = quantized(g.M[i][j]);
      g.Ct[j][i] = quantized(g.Ct[j][i]);
    }
  }
  for (unsigned i = 0; i < G::kNU; ++i) {
    for (unsigned j = 0; j < NE; ++j) g.F[i][j] = quantized(g.F[i][j]);
    for (unsigned j = 0; j < G::kNX; ++j) g.G[i][j] = quantized(g.G[i][j]);
  }
  return g;
}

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

HeaderOptions ranges(std::vector<double> ylo, std::vector<double> yhi) {
  HeaderOptions o;
  o.y_min = std::move(ylo);
  o.y_max = std::move(yhi);
  return o;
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

TEST(EmitFixedHeader, RangeFaultHoldsTheOutput) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  const Compiled c = compile("fault", emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2})), false);
  if (!c.ok) return;
  const Info in = info(c, 2, false);
  const long long two = 1LL << in.qy[0];
  // e = 0, held u = 3 (raw), y = 2 (edge: valid), 2 + 1 ulp, -2 - 1 ulp, NaN (from_real: int32 minimum).
  std::ostringstream input;
  input << "step\n";
  for (long long y : {2 * two, 2 * two + 1, -2 * two - 1, -2147483648LL}) input << "0 0 0 3 " << y << " 0 0\n";
  std::istringstream out(run(c, input.str(), "fault"));
  double zero;
  out >> zero;
  int st;
  long long e[3], u;
  out >> st >> e[0] >> e[1] >> e[2] >> u;
  EXPECT_EQ(st & core::kInputFault, 0);
  EXPECT_NE(u, 3);
  for (int k = 0; k < 3; ++k) {
    out >> st >> e[0] >> e[1] >> e[2] >> u;
    ASSERT_TRUE(static_cast<bool>(out));
    EXPECT_EQ(st, core::kInputFault) << k;
    EXPECT_EQ(u, 3) << "the held output";
    EXPECT_EQ(e[0], 0);
    EXPECT_EQ(e[2], 0) << "the state is untouched";
  }
}

std::string refusal(const scenario::Scenario& s, const HeaderOptions& o) {
  try {
    emit_fixed_header(s, s.cases.at(0), scenario::design_case(s, s.cases.at(0)), o);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

TEST(EmitFixedHeader, Refusals) {
  scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  EXPECT_THAT(refusal(s, {}), HasSubstr("--y-min has 0 and --y-max has 0 values; expected 1 each"));
  EXPECT_THAT(refusal(s, ranges({1}, {-1})), HasSubstr("--y-min[0] = 1, --y-max[0] = -1: expected finite bounds"));
  EXPECT_THAT(refusal(s, ranges({-1e9}, {1e9})), HasSubstr("above 2^30"));
  const scenario::Scenario iwp = scenario::load_scenario(shipped("embedded_iwp.toml"));
  EXPECT_THAT(refusal(iwp, ranges({-0.5}, {0.5})), HasSubstr("--x-min has 0 and --x-max has 0 values; expected 2"));
  scenario::Scenario cont = scenario::load_scenario(shipped("paper_case_study.toml"));
  EXPECT_THAT(refusal(cont, ranges({-1}, {1})), HasSubstr("the design is continuous"));
  s.spec.u_min.resize(0);
  s.spec.u_max.resize(0);
  EXPECT_THAT(refusal(s, ranges({-1}, {1})), HasSubstr("limits.u_min / limits.u_max are not set"));
}

}  // namespace
}  // namespace adrc::codegen

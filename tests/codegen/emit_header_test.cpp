// `adrc design --emit-header`: the generated C++14 header compiles on its own
// (the host compiler with -std=c++14 -Wpedantic -Wconversion -Werror, as
// avr-gcc 5.4 would see it), holds bit-for-bit the values of
// design::to_gains<T> (the independent reference: the design layer's own
// conversion, not the emitter's text), steps identically to an in-process
// core::Controller, and refuses what firmware must not run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "adrc/core/controller.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "../scenario/scenario_test_util.hpp"

namespace adrc::codegen {
namespace {

using scenario::test::shipped;
using scenario::test::Toml;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// The input sequence both controllers are stepped with: a decaying,
// sign-changing measurement that drives u into and out of saturation.
// Values as %a, exact for float (promoted) and double: equal strings = equal bits,
// except that it also tells -0 from 0.
template <typename T>
std::string hex(T v) {
  char b[64];
  std::snprintf(b, sizeof b, "%a", static_cast<double>(v));
  return b;
}

constexpr int kSteps = 200;
double y_at(int k) { return 0.05 * std::cos(0.07 * k) * std::exp(-0.01 * k) + (k == 40 ? 0.5 : 0.0); }
double x_at(int k, int i) { return i == 0 ? y_at(k) : -0.3 * std::sin(0.05 * k); }

// The dump both sides produce: every field, then (status, u) per step of a
// Ctl built on g (in process: core::Controller; in the checker: the header's
// ControllerType, the StaticController with the gains as a constant).
template <typename Ctl, typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
std::string dump(const core::Gains<T, NX, NQ, NU, NY>& g) {
  constexpr unsigned NE = NX + NQ;
  std::ostringstream o;
  o << "form " << static_cast<int>(g.form) << "\nTs " << hex(g.Ts) << "\n";
  for (unsigned i = 0; i < NE; ++i) {
    for (unsigned j = 0; j < NE; ++j) o << "Phi " << hex(g.Phi[i][j]) << "\n";
    for (unsigned j = 0; j < NU; ++j) o << "Gam " << hex(g.Gam[i][j]) << "\n";
    for (unsigned j = 0; j < NY; ++j) o << "Lp " << hex(g.Lp[i][j]) << "\nM " << hex(g.M[i][j]) << "\n";
  }
  for (unsigned i = 0; i < NY; ++i)
    for (unsigned j = 0; j < NE; ++j) o << "Ct " << hex(g.Ct[i][j]) << "\n";
  for (unsigned i = 0; i < NU; ++i) {
    for (unsigned j = 0; j < NE; ++j) o << "F " << hex(g.F[i][j]) << "\n";
    for (unsigned j = 0; j < NX; ++j) o << "G " << hex(g.G[i][j]) << "\n";
    o << "u " << hex(g.u_min[i]) << " " << hex(g.u_max[i]) << "\n";
  }
  o << "measured " << g.use_measured_state << "\n";
  for (unsigned i = 0; i < NY; ++i) o << "y " << hex(g.y_min[i]) << " " << hex(g.y_max[i]) << "\n";
  for (unsigned i = 0; i < NX; ++i) o << "x " << hex(g.x_min[i]) << " " << hex(g.x_max[i]) << "\n";
  Ctl c(g);
  for (int k = 0; k < kSteps; ++k) {
    T y[NY], x[NX], u[NU];
    for (unsigned i = 0; i < NY; ++i) y[i] = static_cast<T>(y_at(k));
    for (unsigned i = 0; i < NX; ++i) x[i] = static_cast<T>(x_at(k, static_cast<int>(i)));
    const core::Status st = g.use_measured_state ? c.step(y, x, u) : c.step(y, u);
    o << "step " << int(st);
    for (unsigned i = 0; i < NU; ++i) o << " " << hex(u[i]);
    o << "\n";
  }
  return o.str();
}

// The program compiled against the header: dump() of its gains, on stdout.
// dump() is this file's, pasted in so both sides run the same code.
const char* kCheckerHead = R"(
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include HEADER
namespace adrc { namespace io { namespace {
)";

std::string read_file(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// This file's text between two markers: the shared dump code.
std::string shared_code() {
  const std::string me = read_file(std::string(ADRC_SOURCE_DIR) + "/tests/codegen/emit_header_test.cpp");
  const std::string a = "// The input sequence both", b = "// The program compiled";
  const auto i = me.find(a), j = me.find(b);
  if (i == std::string::npos || j == std::string::npos) return "";
  return me.substr(i, j - i);
}

struct Run {
  int rc = -1;
  std::string out;
};

Run shell(const std::string& cmd, const std::string& out_file) {
  Run r;
  r.rc = std::system((cmd + " > '" + out_file + "' 2>&1").c_str());
  r.out = read_file(out_file);
  return r;
}

// Writes the header, compiles the checker against it and returns its dump.
std::string compiled_dump(const std::string& tag, const std::string& header) {
  const std::filesystem::path dir =
      std::filesystem::path(ADRC_BINARY_DIR) / "tests" / "io" / ("emit_header_" + tag);
  std::filesystem::create_directories(dir);
  scenario::write_text_file((dir / "gains.h").string(), header);
  const std::string ns = header.substr(header.find("namespace ") + 10,
                                       header.find(" {", header.find("namespace ")) - header.find("namespace ") - 10);
  std::ofstream(dir / "checker.cpp") << kCheckerHead << shared_code() << "}}}\nint main() { std::cout << adrc::io::dump<"
                                     << ns << "::ControllerType>(" << ns << "::gains); return 0; }\n";
  const std::string exe = (dir / "checker").string();
  const Run c = shell(std::string("'") + ADRC_CXX_COMPILER +
                          "' -std=c++14 -O1 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion "
                          "-Werror -DHEADER='\"gains.h\"' -I'" + ADRC_SOURCE_DIR + "/include' -I'" +
                          dir.string() + "' '" + (dir / "checker.cpp").string() + "' -o '" + exe + "'",
                      (dir / "compile.log").string());
  EXPECT_EQ(c.rc, 0) << "the generated header does not compile:\n" << c.out << "\n" << header;
  if (c.rc != 0) return "";
  const Run r = shell("'" + exe + "'", (dir / "dump.txt").string());
  EXPECT_EQ(r.rc, 0);
  return r.out;
}

TEST(EmitHeader, IwpFloatRoundTripsBitExactlyAndSteps) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_iwp.toml"));
  const scenario::GammaCase& c = scenario::find_case(s, "[1,20]");
  const design::Design d = scenario::design_case(s, c);
  HeaderOptions o;
  o.y_min = {-0.5};
  o.y_max = {0.5};
  o.x_min = {-0.5, -35};
  o.x_max = {0.5, 35};
  const std::string h = emit_header(s, c, d, o);
  EXPECT_THAT(h, AllOf(HasSubstr("namespace embedded_iwp_1_20 {"), HasSubstr("\"[1,20]\", Gamma = [1, 0; 1, 20]"),
                       HasSubstr("Ts = 0.001 s (1000 Hz), forward Euler ESO, predictor form"),
                       HasSubstr("Spectral radius:"), HasSubstr("typedef float Scalar;"),
                       HasSubstr("Observer poles:"), HasSubstr("embedded_iwp (embedded_iwp.toml)"),
                       HasSubstr("--y-min -0.5 --y-max 0.5 --x-min -0.5,-35 --x-max 0.5,35`")));
  EXPECT_EQ(h.find(ADRC_SOURCE_DIR), std::string::npos) << "no machine paths in the header";
  auto ref = design::to_gains<float, 2, 1, 1, 1>(d);
  for (unsigned i = 0; i < 2; ++i) {
    ref.x_min[i] = static_cast<float>(o.x_min[i]);
    ref.x_max[i] = static_cast<float>(o.x_max[i]);
  }
  ref.y_min[0] = -0.5f;
  ref.y_max[0] = 0.5f;
  const std::string want = dump<core::Controller<float, 2, 1, 1, 1>>(ref);
  // The paper's own IWP scenario has no input limit: refused.
  const scenario::Scenario paper = scenario::load_scenario(shipped("paper_iwp.toml"));
  const scenario::GammaCase& pc = scenario::find_case(paper, "[1,20]");
  EXPECT_THROW(emit_header(paper, pc, scenario::design_case(paper, pc), o), scenario::ScenarioError);
  ASSERT_THAT(want, HasSubstr("step 1 "));  // saturation is exercised
  EXPECT_EQ(compiled_dump("iwp", h), want);
}

TEST(EmitHeader, CaseStudyDoubleRoundTripsBitExactly) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  const scenario::GammaCase& c = scenario::find_case(s, "");  // the only case
  const design::Design d = scenario::design_case(s, c);
  HeaderOptions o;
  o.scalar = HeaderScalar::float64;
  o.name = "cs";
  const std::string h = emit_header(s, c, d, o);
  EXPECT_THAT(h, AllOf(HasSubstr("typedef double Scalar;"), HasSubstr("namespace cs {")));
  auto ref = design::to_gains<double, 2, 1, 1, 1>(d);
  ref.y_min[0] = -DBL_MAX;  // the default range: only NaN and Inf fault
  ref.y_max[0] = DBL_MAX;
  for (unsigned i = 0; i < 2; ++i) {
    ref.x_min[i] = -DBL_MAX;
    ref.x_max[i] = DBL_MAX;
  }
  EXPECT_EQ(compiled_dump("cs_double", h), (dump<core::Controller<double, 2, 1, 1, 1>>(ref)));
}

// MIMO beyond the simulator's fixed sizes: the three-carts example (n = 6,
// q = 3, m = r = 3) sampled at 1 ms. The emitter is size-generic; the header
// compiles and steps bit for bit like core::Controller<double, 6, 3, 3, 3>.
TEST(EmitHeader, MimoSixStatesThreeInputsRoundTripsBitExactly) {
  // |u| <= 2 rather than the file's 5: the test's input sequence then saturates
  std::string text = read_file(shipped("examples/three_carts_mimo.toml")) + "\n[sampling]\nTs = 0.001\n";
  for (int i = 0; i < 3; ++i)
    text = scenario::set_numeric(text, {{"limits.u_min[" + std::to_string(i) + "]", -2.0},
                              {"limits.u_max[" + std::to_string(i) + "]", 2.0}});
  const scenario::Scenario s = scenario::parse_scenario(text, "three_carts_mimo.toml");
  const scenario::GammaCase& c = scenario::find_case(s, "diag(0,5,0,5,0,5)");
  const design::Design d = scenario::design_case(s, c);
  HeaderOptions o;
  o.scalar = HeaderScalar::float64;
  o.name = "carts";
  const std::string h = emit_header(s, c, d, o);
  EXPECT_THAT(h, HasSubstr("constexpr unsigned NX = 6, NQ = 3, NU = 3, NY = 3;"));
  auto ref = design::to_gains<double, 6, 3, 3, 3>(d);
  for (unsigned i = 0; i < 3; ++i) {
    ref.y_min[i] = -DBL_MAX;  // the default range: only NaN and Inf fault
    ref.y_max[i] = DBL_MAX;
  }
  for (unsigned i = 0; i < 6; ++i) {
    ref.x_min[i] = -DBL_MAX;
    ref.x_max[i] = DBL_MAX;
  }
  const std::string want = dump<core::Controller<double, 6, 3, 3, 3>>(ref);
  ASSERT_THAT(want, HasSubstr("step 1 "));  // saturation is exercised
  EXPECT_EQ(compiled_dump("carts_double", h), want);
}

TEST(EmitHeader, CaseStudyFloatDefaultRangesAreTheLargestFloat) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  const design::Design d = scenario::design_case(s, s.cases[0]);
  const std::string h = emit_header(s, s.cases[0], d);
  EXPECT_THAT(h, AllOf(HasSubstr("{-3.40282347e+38f},  // y_min"), HasSubstr("false,  // use_measured_state"),
                       HasSubstr("{-10.0f},  // u_min")));
}

// [simulation] rate_limit = [200] at Ts = 1 ms: 0.2 per sample, as the float
// nearest 0.2 (%.9g: 0.200000003); none without the key.
TEST(EmitHeader, RateLimitPerSampleFromTheScenario) {
  const scenario::Scenario s = scenario::load_scenario(shipped("examples/case_study_transfer.toml"));
  const std::string h = emit_header(s, s.cases[0], scenario::design_case(s, s.cases[0]));
  EXPECT_THAT(h, HasSubstr("constexpr Scalar kRateLimit[NU] = {0.200000003f};"));
  const scenario::Scenario plain = scenario::load_scenario(shipped("embedded_case_study.toml"));
  EXPECT_THAT(emit_header(plain, plain.cases[0], scenario::design_case(plain, plain.cases[0])),
              Not(HasSubstr("kRateLimit")));
}

std::string emit_error(const scenario::Scenario& s, const design::Design& d, const HeaderOptions& o = {}) {
  try {
    emit_header(s, s.cases[0], d, o);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected emit_header to refuse";
  return "";
}

TEST(EmitHeader, RefusesAContinuousDesign) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_case_study.toml"));
  const design::Design d = scenario::design_case(s, s.cases[0]);
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("paper_case_study.toml"), HasSubstr("\"conventional\""),
                                      HasSubstr("continuous"), HasSubstr("expected a sampled design")));
}

TEST(EmitHeader, RefusesAnUnstableSampledLoop) {
  // eso_c2d.hpp: the case study at Ts = 1 ms with the zoh predictor ESO and
  // Gamma = 0 has spectral radius 1.0011.
  Toml t;
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nname = \"conventional\"\nvalue = [[0, 0], [0, 0]]\n";
  t.extra = "[limits]\nu_min = [-10]\nu_max = [10]\n[sampling]\nTs = 0.001\ndiscretization = \"zoh\"\n";
  const scenario::Scenario s = scenario::parse_scenario(t.str(), "zoh.toml");
  const design::Design d = scenario::design_case(s, s.cases[0]);
  ASSERT_GE(d.sampled->spectral_radius, 1.0);
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("zoh.toml"), HasSubstr("not stable"), HasSubstr("spectral radius 1.001"),
                                      HasSubstr("expected < 1"), HasSubstr("zoh ESO")));
}

class EmitRefusal : public ::testing::Test {
 protected:
  scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  design::Design d = scenario::design_case(s, s.cases[0]);
};

TEST_F(EmitRefusal, TsNotRepresentable) {
  d.eso->Ts = 1e-40;  // subnormal in float, zero in avr-gcc's float arithmetic after flush
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("sampling.Ts = 1e-40"), HasSubstr("not representable in float"),
                                      HasSubstr("positive normal number")));
  d.eso->Ts = 1e39;
  EXPECT_THAT(emit_error(s, d), HasSubstr("sampling.Ts = 1e+39"));
  HeaderOptions o;
  o.scalar = HeaderScalar::float64;
  EXPECT_NO_THROW(emit_header(s, s.cases[0], d, o));  // fine as a double
}

TEST_F(EmitRefusal, LimitsNotFiniteOrMissing) {
  d.u_max(0) = std::numeric_limits<double>::infinity();
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("limits.u_max[0] = inf"), HasSubstr("expected finite input limits")));
  d.u_max(0) = 1e39;  // finite as a double, not as a float
  EXPECT_THAT(emit_error(s, d), HasSubstr("limits.u_max[0] = 1e+39"));
  d.u_min.resize(0);
  d.u_max.resize(0);
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("limits.u_min / limits.u_max are not set")));
}

TEST_F(EmitRefusal, GainThatOverflowsFloat) {
  d.eso->Phi(1, 2) = -4e38;
  EXPECT_THAT(emit_error(s, d), AllOf(HasSubstr("Phi(1,2) = -4e+38 is not finite in float")));
  d.eso->Phi(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(emit_error(s, d), HasSubstr("Phi(1,2) = nan"));
}

TEST_F(EmitRefusal, BadMeasurementRanges) {
  HeaderOptions o;
  o.y_min = {-1, -1};
  o.y_max = {1, 1};
  EXPECT_THAT(emit_error(s, d, o), HasSubstr("y_min has 2 and y_max has 2 values; expected 1 each (one per output)"));
  o.y_min = {1};
  o.y_max = {-1};
  EXPECT_THAT(emit_error(s, d, o), HasSubstr("y_min[0] = 1 >= y_max[0] = -1: expected min < max"));
  o.y_min = {-INFINITY};
  o.y_max = {1};
  EXPECT_THAT(emit_error(s, d, o), HasSubstr("expected finite bounds"));
  o = {};
  o.x_min = {-1};
  o.x_max = {1};
  EXPECT_THAT(emit_error(s, d, o), HasSubstr("expected 2 each (one per state)"));
  o = {};
  o.name = "9lives";
  EXPECT_THAT(emit_error(s, d, o), HasSubstr("\"9lives\" is not a C++ identifier"));
}

TEST(EmitHeader, FindCaseAndNames) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_iwp.toml"));
  try {
    scenario::find_case(s, "");
    ADD_FAILURE() << "expected a refusal: three cases";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("has 3"), HasSubstr("--case NAME"), HasSubstr("\"conventional\", \"[1,20]\", \"[1,50]\"")));
  }
  try {
    scenario::find_case(s, "[1,30]");
    ADD_FAILURE() << "expected a refusal: no such case";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_THAT(std::string(e.what()), AllOf(HasSubstr("--case \"[1,30]\": no such Gamma case")));
  }
  EXPECT_EQ(make_header_name(s, scenario::find_case(s, "[1,20]")), "paper_iwp_1_20");
  EXPECT_EQ(make_header_name(s, scenario::find_case(s, "conventional")), "paper_iwp_conventional");
}

}  // namespace
}  // namespace adrc::codegen

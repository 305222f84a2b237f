// Bad input: every error is a ScenarioError naming the file, the key and the
// value. Parse-time errors (schema, shapes, Gamma >= 0) carry the line; design
// errors (Assumptions 1-2, Q, R, observer) come from the design layer,
// prefixed with the file and the Gamma case. Most cases are one row of a
// table (a part of the valid scenario Toml replaced, and the substrings the
// message must hold); the ones that check more than one message's text are
// plain tests below it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using test::design_error;
using test::parse_error;
using test::Toml;
using ::testing::AllOf;
using ::testing::HasSubstr;

const char* kSim =
    "[simulation]\nT = 1.0\nh = 1e-3\n"
    "[[simulation.disturbance]]\nname = \"pulse\"\n"
    "terms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";

// Where the broken scenario is refused: parse_scenario, or design_all after
// it parsed.
enum class Stage { parse, design };

// One part of the valid Toml replaced by a section's text. Toml::str() puts
// extra right after compensator, so an extra of [[compensator.Gamma]] adds a
// Gamma case.
struct Edit {
  std::string Toml::*part;
  std::string text;
};

// A scenario broken in one way, and the substrings its error message holds.
struct BadScenario {
  const char* name;
  Stage stage;
  std::vector<Edit> edits;
  std::vector<std::string> expected;
};

void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.name; }

std::vector<BadScenario> bad_scenarios() {
  return {
      // ---------------------------------------------------------------- design errors
      {"UncontrollablePlant", Stage::design,
       {{&Toml::plant, "[plant]\nA = [[1, 0], [0, 2]]\nB_u = [[1], [0]]\nB_f = [[1], [0]]\nC = [[1, 1]]\n"}},
       {"bad.toml", "Gamma case \"g\"", "(A, B_u) must be controllable", "rank(ctrb) = 1"}},
      // Double integrator measured by its velocity: e1 never reaches y = e2.
      {"UnobservableAugmentedPlant", Stage::design,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nB_f = [[0], [1]]\nC = [[0, 1]]\n"}},
       {"bad.toml", "Gamma case \"g\"", "(A~, C~) must be observable", "rank(obsv) = 2"}},
      {"SingularBuTransposeBu", Stage::design,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0, 0], [1, 1]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n"},
        {&Toml::lq, "[lq]\nQ = [[1, 0], [0, 1]]\nR = [[1, 0], [0, 1]]\n"}},
       {"bad.toml", "compensator: B_u'B_u must be invertible", "B_u = [[0, 0], [1, 1]]"}},
      {"QNotPositiveSemidefinite", Stage::design,
       {{&Toml::lq, "[lq]\nQ = [[-1, 0], [0, 1]]\nR = [[100]]\n"}},
       {"bad.toml", "Q must be positive semidefinite", "[[-1, 0], [0, 1]]"}},
      {"RNotPositiveDefinite", Stage::design,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[-3]]\n"}},
       {"bad.toml", "R must be symmetric positive definite", "-3"}},
      {"UnstableObserverPole", Stage::design,
       {{&Toml::observer, "[observer]\npoles = [1, -400, -400]\n"}},
       {"bad.toml", "observer: poles must be stable", "[1, -400, -400]"}},
      // The paper's printed L = [60, 1100, 6e6] for the IWP is not stabilizing.
      {"NonHurwitzObserverGain", Stage::design,
       {{&Toml::plant, "[plant]\nbuiltin = \"iwp\"\n"}, {&Toml::observer, "[observer]\nL = [60, 1100, 6e6]\n"}},
       {"Gamma case \"g\"", "A~ - L C~ must be Hurwitz", "6e+06"}},

      // ---------------------------------------------------------------- Gamma
      {"GammaNotPositiveSemidefinite", Stage::parse,
       {{&Toml::compensator, "[compensator]\n[[compensator.Gamma]]\nname = \"bad\"\nvalue = [[0, 0], [1, 20]]\n"}},
       {"bad.toml: [[compensator.Gamma]][0] (\"bad\") value", "must be positive semidefinite", "got [[0, 0], [1, 20]]",
        "(line 15)"}},
      {"GammaWrongDimensions", Stage::parse,
       {{&Toml::compensator,
         "[compensator]\n[[compensator.Gamma]]\nname = \"g3\"\nvalue = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"}},
       {"[[compensator.Gamma]][0] (\"g3\") value", "expected a 2x2 matrix", "got 3x3 [[1, 0, 0],"}},
      {"GammaDuplicateNames", Stage::parse,
       {{&Toml::extra, "[[compensator.Gamma]]\nname = \"g\"\nvalue = [[0, 0], [0, 0]]\n"}},
       {"[[compensator.Gamma]][1] name", "unique", "\"g\"", "[[compensator.Gamma]][0]"}},
      {"GammaMissing", Stage::parse,
       {{&Toml::compensator, "[compensator]\nacts_on = \"estimate\"\n"}},
       {"[compensator] Gamma", "missing required key"}},
      {"GammaGivenAsAMatrix", Stage::parse,
       {{&Toml::compensator, "[compensator]\nGamma = [[1, 0], [0, 1]]\n"}},
       {"[compensator] Gamma", "array of tables", "[[1, 0], [0, 1]]"}},
      {"GammaEmptyArray", Stage::parse,
       {{&Toml::compensator, "[compensator]\nGamma = []\n"}},
       {"[compensator] Gamma", "at least one"}},
      {"GammaCaseWithoutName", Stage::parse,
       {{&Toml::compensator, "[compensator]\n[[compensator.Gamma]]\nvalue = [[0, 0], [0, 0]]\n"}},
       {"[[compensator.Gamma]][0] name", "missing"}},
      {"ActsOnUnknown", Stage::parse,
       {{&Toml::compensator,
         "[compensator]\nacts_on = \"both\"\n[[compensator.Gamma]]\nname = \"g\"\nvalue = [[0, 0], [0, 0]]\n"}},
       {"[compensator] acts_on", "\"both\"", "\"estimate\", \"measured\""}},

      // ---------------------------------------------------------------- dimensions
      {"QWrongDimensions", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\nR = [[100]]\n"}},
       {"bad.toml: [lq] Q", "expected a 2x2 matrix (n x n, n = 2)", "got 3x3", "(line 8)"}},
      {"RWrongDimensions", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[1, 0], [0, 1]]\n"}},
       {"[lq] R", "expected a 1x1 matrix (m x m, m = 1)", "got 2x2 [[1, 0], [0, 1]]"}},
      {"ObserverGainWrongRows", Stage::parse,
       {{&Toml::observer, "[observer]\nL = [[60], [1100]]\n"}},
       {"[observer] L", "expected a 3x1 matrix", "got 2x1 [[60], [1100]]"}},
      {"ObserverColumnNeedsOneOutput", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nB_f = [[0], [1]]\nC = [[1, 0], [0, 1]]\n"},
        {&Toml::observer, "[observer]\nL = [1, 2, 3]\n"}},
       {"[observer] L", "r = 2", "[1, 2, 3]"}},
      {"ObserverPoleCount", Stage::parse,
       {{&Toml::observer, "[observer]\npoles = [-1, -2]\n"}},
       {"[observer] poles", "n + q = 3 poles", "got 2 [-1, -2]"}},
      {"ObserverPoleBadEntry", Stage::parse,
       {{&Toml::observer, "[observer]\npoles = [-1, [-2, 1, 0], -3]\n"}},
       {"[observer] poles", "entry 1", "[re, im]", "[-2, 1, 0]"}},
      {"ObserverNeedsExactlyOneGotTwo", Stage::parse,
       {{&Toml::observer, "[observer]\npoles = [-1, -2, -3]\nbandwidth = 10\n"}},
       {"[observer]", "exactly one of poles, bandwidth, L", "got poles and bandwidth"}},
      {"ObserverNeedsExactlyOneGotNone", Stage::parse,
       {{&Toml::observer, "[observer]\n"}},
       {"exactly one", "got none"}},
      {"BandwidthNotPositive", Stage::parse,
       {{&Toml::observer, "[observer]\nbandwidth = -5\n"}},
       {"[observer] bandwidth", "> 0", "-5"}},
      {"PlantMatricesDisagreeBuRows", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1], [2]]\nC = [[1, 0]]\n"}},
       {"[plant] B_u", "n = 2 rows", "3x1"}},
      {"PlantMatricesDisagreeANotSquare", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1, 0], [0, 0, 1]]\nB_u = [[0], [1]]\nC = [[1, 0]]\n"}},
       {"[plant] A", "square", "2x3"}},
      {"PlantMatricesDisagreeCColumns", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nC = [[1, 0, 0]]\n"}},
       {"[plant] C", "n = 2 columns", "1x3"}},
      {"LimitsWrongCount", Stage::parse,
       {{&Toml::extra, "[limits]\nu_min = [-1, -1]\nu_max = [1, 1]\n"}},
       {"[limits] u_min", "m = 1 entries", "[-1, -1]"}},
      {"LimitsOnlyOneGiven", Stage::parse,
       {{&Toml::extra, "[limits]\nu_max = [1]\n"}},
       {"[limits] u_min", "both u_min and u_max"}},
      {"LimitsOutOfOrder", Stage::parse,
       {{&Toml::extra, "[limits]\nu_min = [10]\nu_max = [-10]\n"}},
       {"[limits] u_min", "u_min(0) < u_max(0)", "got 10 and -10"}},
      {"LimitsNan", Stage::parse,
       {{&Toml::extra, "[limits]\nu_min = [nan]\nu_max = [1]\n"}},
       {"[limits] u_min", "entry 0", "nan"}},
      {"SamplingTsNotPositive", Stage::parse,
       {{&Toml::extra, "[sampling]\nTs = 0\n"}},
       {"[sampling] Ts", "> 0", "got 0"}},
      {"SamplingTsMissing", Stage::parse,
       {{&Toml::extra, "[sampling]\nform = \"current\"\n"}},
       {"[sampling] Ts", "missing required key"}},
      {"SamplingUnknownDiscretization", Stage::parse,
       {{&Toml::extra, "[sampling]\nTs = 0.001\ndiscretization = \"tustin\"\n"}},
       {"[sampling] discretization", "\"tustin\"", "\"euler\", \"zoh\", \"matched\""}},

      // ---------------------------------------------------------------- numbers
      {"NanInA", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, nan], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n"}},
       {"bad.toml: [plant] A", "row 0, column 1", "expected a finite number, got nan", "(line 3)"}},
      {"InfInQ", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, inf]]\nR = [[100]]\n"}},
       {"[lq] Q", "row 1, column 1", "got inf"}},
      {"RaggedRows", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0]]\nR = [[100]]\n"}},
       {"[lq] Q", "row 1 has 1 entries, row 0 has 2", "got [0]"}},
      {"EmptyMatrix", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = []\nR = [[100]]\n"}},
       {"[lq] Q", "non-empty", "[]"}},
      {"OneDimensionalArrayForAMatrix", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\nR = [100]\n"}},
       {"[lq] R", "1-D array [100]", "[[100]]"}},
      {"NonNumericEntry", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, \"one\"]]\nR = [[100]]\n"}},
       {"[lq] Q", "row 1, column 1", "expected a number, got string \"one\""}},
      {"StringWhereAMatrixIsWanted", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = \"identity\"\nR = [[100]]\n"}},
       {"bad.toml: [lq] Q", "expected a matrix", "got string \"identity\"", "(line 8)"}},
      {"WrongTypesNameIsAnInteger", Stage::parse,
       {{&Toml::head, "name = 42\n"}},
       {"name", "expected a string, got integer 42"}},
      {"WrongTypesTableIsAnInteger", Stage::parse,
       {{&Toml::head, "name = \"t\"\nlq = 3\n"}, {&Toml::lq, ""}},
       {"[lq]", "expected a table, got integer 3"}},
      {"WrongTypesBandwidthIsAString", Stage::parse,
       {{&Toml::observer, "[observer]\nbandwidth = \"fast\"\n"}},
       {"[observer] bandwidth", "string \"fast\""}},

      // ---------------------------------------------------------------- keys
      {"UnknownTopLevelKeyTable", Stage::parse,
       {{&Toml::extra, "[simulate]\nT = 5\n"}},
       {"bad.toml: [simulate]", "unknown top-level key", "table {T}", "known keys: name, description"}},
      {"UnknownTopLevelKeyInteger", Stage::parse,
       {{&Toml::head, "seed = 3\nname = \"t\"\n"}},
       {"bad.toml: seed", "integer 3", "(line 1)"}},
      {"UnknownKeyInATable", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\nS = [[0], [0]]\n"}},
       {"bad.toml: [lq] S", "unknown key", "[[0], [0]]", "known keys: Q, R", "(line 10)"}},
      {"UnknownIwpParameter", Stage::parse,
       {{&Toml::plant, "[plant]\nbuiltin = \"iwp\"\n[plant.parameters]\nmass = 1.0\n"}},
       {"[plant.parameters] mass", "unknown parameter", "float 1", "builtin \"iwp\"", "m_b [kg], m_w [kg]",
        "(line 5)"}},
      {"BadIwpParameterValue", Stage::parse,
       {{&Toml::plant, "[plant]\nbuiltin = \"iwp\"\n[plant.parameters]\nI_w = -1.0\n"}},
       {"[plant.parameters]", "I_w", "-1"}},
      {"MissingRequiredKey", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\n"}},
       {"bad.toml: [lq] R", "missing required key", "1x1 input weight R > 0"}},
      {"MissingRequiredTable", Stage::parse,
       {{&Toml::lq, ""}},
       {"bad.toml: [lq]", "missing required table"}},
      {"MissingRequiredName", Stage::parse,
       {{&Toml::head, ""}},
       {"bad.toml: name", "missing required key"}},
      {"MissingPlantMatrix", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nC = [[1, 0]]\n"}},
       {"[plant] B_u", "missing required key"}},
      // The list is the registry's (sim::plant_names(), sorted), which holds at least the paper's two.
      {"UnknownBuiltin", Stage::parse,
       {{&Toml::plant, "[plant]\nbuiltin = \"pendulum\"\n"}},
       {"bad.toml: [plant] builtin", "\"pendulum\"", "expected one of " + adrc::sim::plant_names(), "\"case_study\"",
        "\"iwp\"", "(line 3)"}},
      {"BuiltinAndMatrices", Stage::parse,
       {{&Toml::plant, "[plant]\nbuiltin = \"case_study\"\nA = [[0, 1], [0, 0]]\n"}},
       {"[plant] A", "not both", "case_study"}},
      {"ParametersForTheWrongBuiltin", Stage::parse,
       {{&Toml::plant, "[plant]\nbuiltin = \"case_study\"\n[plant.parameters]\ng = 9.8\n"}},
       {"[plant.parameters] g", "unknown parameter", "builtin \"case_study\"", "its parameters: b, b0"}},
      {"ParametersForAMatrixPlant", Stage::parse,
       {{&Toml::plant, "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nC = [[1, 0]]\n[plant.parameters]\ng = 9.8\n"}},
       {"[plant.parameters]", "needs builtin", "given by matrices"}},

      // ---------------------------------------------------------------- files and syntax
      {"BadTomlSyntax", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]\nR = [[100]]\n"}},
       {"bad.toml: invalid TOML at line 9", "column"}},
      {"DuplicateKeyIsATomlError", Stage::parse,
       {{&Toml::lq, "[lq]\nQ = [[20, 0], [0, 1]]\nQ = [[1, 0], [0, 1]]\nR = [[100]]\n"}},
       {"invalid TOML at line 9", "Q"}},

      // ---------------------------------------------------------------- [simulation], [reference]
      {"ReferenceUnknownGammaCase", Stage::parse,
       {{&Toml::extra, std::string(kSim) + "[reference.iae.pulse]\nnobody = 1.0\n"}},
       {"unknown Gamma case", "nobody"}},
      {"ReferenceUnknownDisturbanceCase", Stage::parse,
       {{&Toml::extra, std::string(kSim) + "[reference.iae.sine]\n"}},
       {"unknown disturbance case", "\"pulse\""}},
      {"ReferenceUnknownKey", Stage::parse,
       {{&Toml::extra, std::string(kSim) + "[reference.area]\n"}},
       {"[reference] area", "known keys"}},
  };
}

class ScenarioErrorTable : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioErrorTable, IsRefused) {
  const BadScenario& c = GetParam();
  Toml t;
  for (const Edit& e : c.edits) t.*e.part = e.text;
  const std::string msg = c.stage == Stage::parse ? parse_error(t.str()) : design_error(t.str());
  for (const std::string& s : c.expected) EXPECT_THAT(msg, HasSubstr(s));
}

INSTANTIATE_TEST_SUITE_P(ScenarioErrors, ScenarioErrorTable, ::testing::ValuesIn(bad_scenarios()),
                         [](const ::testing::TestParamInfo<BadScenario>& i) { return std::string(i.param.name); });

// ---------------------------------------------------------------- design errors

TEST(ScenarioErrors, DesignErrorIsPrefixedWithSourceAndCase) {
  Toml t;
  t.observer = "[observer]\npoles = [-400, -400, 2]\n";
  t.compensator += "[[compensator.Gamma]]\nname = \"second\"\nvalue = [[0, 0], [0, 0]]\n";
  const Scenario s = parse_scenario(t.str(), "bad.toml");
  ASSERT_EQ(s.cases.size(), 2u);
  try {
    design_case(s, s.cases[1]);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("bad.toml: Gamma case \"second\": observer: poles must be stable"),
                                HasSubstr("2]")));
  }
}

// ---------------------------------------------------------------- files

TEST(ScenarioErrors, MissingFile) {
  try {
    load_scenario("/nonexistent/dir/none.toml");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("/nonexistent/dir/none.toml"), HasSubstr("no such file")));
  }
  EXPECT_THROW(load_scenario(ADRC_SOURCE_DIR), ScenarioError);  // a directory
}

// ---------------------------------------------------------------- [simulation], [reference]

TEST(ScenarioErrors, SimulationTableIsChecked) {
  Toml t;
  t.extra = kSim;
  EXPECT_NO_THROW(adrc::scenario::parse_scenario(t.str(), "bad.toml"));
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string x = kSim;
    x.replace(x.find(from), from.size(), to);
    Toml u;
    u.extra = x;
    return parse_error(u.str());
  };
  EXPECT_THAT(with("T = 1.0", "T = -1.0"), AllOf(HasSubstr("[simulation] T"), HasSubstr("> 0"), HasSubstr("-1")));
  EXPECT_THAT(with("h = 1e-3", "h = 2.0"), AllOf(HasSubstr("[simulation] h"), HasSubstr("h <= T")));
  // A run that cannot finish is refused before it starts, naming T, h and the steps.
  EXPECT_THAT(with("T = 1.0", "T = 1e300"),
              AllOf(HasSubstr("[simulation] T"), HasSubstr("T = 1e+300 s at h = 0.001 s is 1e+303 steps"),
                    HasSubstr("more than max_steps = 100000000"), HasSubstr("line")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\nmax_steps = 999"),
              AllOf(HasSubstr("1000 steps, more than max_steps = 999")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\nmax_steps = 0.5"), HasSubstr("[simulation] max_steps"));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\nintegrator = \"euler\""),
              AllOf(HasSubstr("[simulation] integrator"), HasSubstr("\"rk4\", \"dopri5\""), HasSubstr("\"euler\"")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\nx0 = [1.0]"),
              AllOf(HasSubstr("[simulation] x0"), HasSubstr("expected 2 entries"), HasSubstr("line")));
  EXPECT_THAT(with("t0 = 0.1, t1 = 0.5", "t0 = 0.5, t1 = 0.1"),
              AllOf(HasSubstr("terms[0] t1"), HasSubstr("expected t1 > t0")));
  EXPECT_THAT(with("kind = \"pulse\"", "kind = \"ramp\""), HasSubstr("expected one of \"constant\""));
  EXPECT_THAT(with("amp = 1.0,", "amp = 1.0, channel = 1,"), HasSubstr("channel in [0, 1)"));
  EXPECT_THAT(with("amp = 1.0,", "amp = 1.0, width = 1,"), AllOf(HasSubstr("unknown key"), HasSubstr("width")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\ncontroller = \"sampled\""), HasSubstr("needs a [sampling] table"));
  // input_delay: seconds >= 0, and only for a sampled controller (this scenario has no [sampling])
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\ninput_delay = -0.001"),
              AllOf(HasSubstr("[simulation] input_delay"), HasSubstr(">= 0, got -0.001"), HasSubstr("line")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\ninput_delay = 0.002"),
              AllOf(HasSubstr("[simulation] input_delay"), HasSubstr("needs the sampled controller")));
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\ninput_delay = \"1 ms\""), HasSubstr("[simulation] input_delay"));
  Toml sampled;  // with [sampling]: a delay is accepted, a fraction of Ts included
  sampled.extra = std::string("[sampling]\nTs = 2e-3\n") + kSim;
  sampled.extra.replace(sampled.extra.find("h = 1e-3"), 8, "h = 1e-3\ninput_delay = 0.0037");
  EXPECT_EQ(adrc::scenario::parse_scenario(sampled.str(), "ok.toml").simulation->options.input_delay, 0.0037);
  EXPECT_THAT(with("h = 1e-3", "h = 1e-3\n[simulation.plant]\nactuator = \"pi2_motor\""),
              AllOf(HasSubstr("[simulation.plant]"), HasSubstr("unknown key")));  // case study: only b
  Toml none;
  none.extra = "[simulation]\nT = 1.0\nh = 1e-3\n";
  EXPECT_THAT(parse_error(none.str()), AllOf(HasSubstr("[simulation] disturbance"), HasSubstr("missing")));
}

TEST(ScenarioErrors, FaultsAreChecked) {
  // [[simulation.fault]] (sim/fault.hpp): sampled controller only; kind, on,
  // channel, window and value checked at the table's line.
  const auto scenario = [](const std::string& fault, bool sampled = true) {
    Toml t;
    t.extra = std::string(sampled ? "[sampling]\nTs = 2e-3\n" : "") + kSim + "[[simulation.fault]]\n" + fault;
    return t.str();
  };
  const Scenario ok = adrc::scenario::parse_scenario(
      scenario("kind = \"dropout\"\nstart = 0.2\nend = 0.3\n[[simulation.fault]]\nkind = \"limit\"\nstart = 0.4\n"
               "value = 2.5\n"),
      "ok.toml");
  const auto& f = ok.simulation->options.faults;
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, adrc::sim::FaultKind::dropout);
  EXPECT_EQ(f[0].on, adrc::sim::FaultOn::output);
  EXPECT_EQ(f[0].end, 0.3);
  EXPECT_EQ(f[1].on, adrc::sim::FaultOn::input);  // limit acts on u without saying so
  EXPECT_TRUE(std::isinf(f[1].end));
  EXPECT_EQ(f[1].value, 2.5);
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\nstart = 0.2\n", false)),
              AllOf(HasSubstr("[simulation] fault"), HasSubstr("faults need the sampled controller")));
  EXPECT_THAT(parse_error(scenario("kind = \"melt\"\nstart = 0.2\n")),
              AllOf(HasSubstr("[[simulation.fault]] 0 kind"), HasSubstr("\"dropout\""), HasSubstr("\"melt\"")));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\n")),
              AllOf(HasSubstr("[[simulation.fault]] 0"), HasSubstr("start"), HasSubstr("missing")));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\nstart = 0.5\nend = 0.1\n")),
              AllOf(HasSubstr("[[simulation.fault]] 0"), HasSubstr("end = 0.1 s; expected end > start = 0.5"),
                    HasSubstr("line")));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\nstart = 0.1\nchannel = 1\n")),
              AllOf(HasSubstr("[[simulation.fault]] 0 channel"), HasSubstr("in [0, 1)")));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\non = \"x\"\nstart = 0.1\n")),
              HasSubstr("needs a design that feeds back a measured state"));
  EXPECT_THAT(parse_error(scenario("kind = \"effectiveness\"\nstart = 0.1\nvalue = 2\n")),
              HasSubstr("value = 2; kind = \"effectiveness\" expects the remaining effectiveness in [0, 1]"));
  EXPECT_THAT(parse_error(scenario("kind = \"spike\"\nstart = 0.1\n")), HasSubstr("needs value, the spike's height"));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\nstart = 0.1\nevery = 0.1\n")),
              HasSubstr("every is for kind = \"spike\" only"));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\nstart = 0.1\nwhen = 2\n")),
              AllOf(HasSubstr("unknown key"), HasSubstr("when")));
  EXPECT_THAT(parse_error(scenario("kind = \"nan\"\non = \"z\"\nstart = 0.1\n")),
              AllOf(HasSubstr("[[simulation.fault]] 0 on"), HasSubstr("\"y\", \"x\", \"u\"")));
}

// ---------------------------------------------------------------- [simulation.reference]

TEST(ScenarioErrors, TrackingReferenceIsChecked) {
  const auto with_ref = [](const std::string& ref, const std::string& plant = "") {
    Toml t;
    if (!plant.empty()) t.plant = plant;
    t.extra = std::string(kSim) + "[simulation.reference]\n" + ref;
    return t.str();
  };
  // A valid one parses, with its terms on the output.
  const Scenario s = adrc::scenario::parse_scenario(
      with_ref("terms = [{kind = \"step\", amp = 1.0, t0 = 0.2}, {kind = \"move\", amp = 2, t0 = 0.5, duration = "
               "0.3}]\nprefilter = {order = 3, bandwidth = 8.0}\nsetpoint_weight = 0.2\n"),
      "ok.toml");
  ASSERT_EQ(s.simulation->options.reference.size(), 1u);
  EXPECT_EQ(s.simulation->options.reference[0].terms().size(), 2u);
  EXPECT_EQ(s.simulation->options.reference[0].prefilter().order, 3u);

  EXPECT_THAT(parse_error(with_ref("terms = []\n")),
              AllOf(HasSubstr("[simulation.reference] terms"), HasSubstr("non-empty array of terms")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"pulse\", amp = 1}]\n")),
              AllOf(HasSubstr("[simulation.reference] terms[0] kind"), HasSubstr("\"ramp\""), HasSubstr("\"pulse\"")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1, channel = 1}]\n")),
              AllOf(HasSubstr("terms[0] channel"), HasSubstr("expected an integer output in [0, 1) (the plant has 1 output)")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"ramp\", slope = 1, t0 = 2, t1 = 1}]\n")),
              AllOf(HasSubstr("terms[0] t1"), HasSubstr("t1 > t0 = 2, got 1")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"move\", amp = 1, duration = 0}]\n")),
              AllOf(HasSubstr("terms[0] duration"), HasSubstr("> 0")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"move\", amp = 1, duration = 1, smoothness = 9}]\n")),
              AllOf(HasSubstr("terms[0] smoothness"), HasSubstr("[1, 8]")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1}]\nsetpoint_weight = 0.5\n")),
              AllOf(HasSubstr("setpoint_weight"), HasSubstr("needs a prefilter")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1}]\nprefilter = {order = 0, bandwidth = 1}\n")),
              AllOf(HasSubstr("prefilter order"), HasSubstr("[1, 12]")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1}]\nprefilter = {order = 2, bandwidth = 1}\n"
                                   "setpoint_weight = 1.5\n")),
              AllOf(HasSubstr("setpoint_weight"), HasSubstr("[0, 1], got 1.5")));
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1}]\nfilter = 3\n")),
              AllOf(HasSubstr("unknown key"), HasSubstr("prefilter")));
  // A design model with a zero: y = x1 + x2 has relative degree 1 < n = 2.
  const std::string zero =
      "[plant]\nA = [[0, 1], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 1]]\n";
  EXPECT_THAT(parse_error(with_ref("terms = [{kind = \"step\", amp = 1}]\n", zero)),
              AllOf(HasSubstr("[simulation.reference]"), HasSubstr("relative degrees to sum to n = 2"),
                    HasSubstr("they are [1], sum 1")));
}

}  // namespace
}  // namespace adrc::scenario

// Bad input: every error is a ScenarioError naming the file, the key and the
// value. Parse-time errors (schema, shapes, Gamma >= 0) carry the line; design
// errors (Assumptions 1-2, Q, R, observer) come from the design layer,
// prefixed with the file and the Gamma case.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/scenario/scenario.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using test::design_error;
using test::parse_error;
using test::Toml;
using ::testing::AllOf;
using ::testing::HasSubstr;

// ---------------------------------------------------------------- design errors

TEST(ScenarioErrors, UncontrollablePlant) {
  Toml t;
  t.plant = "[plant]\nA = [[1, 0], [0, 2]]\nB_u = [[1], [0]]\nB_f = [[1], [0]]\nC = [[1, 1]]\n";
  EXPECT_THAT(design_error(t.str()), AllOf(HasSubstr("bad.toml"), HasSubstr("Gamma case \"g\""),
                                           HasSubstr("(A, B_u) must be controllable"), HasSubstr("rank(ctrb) = 1")));
}

TEST(ScenarioErrors, UnobservableAugmentedPlant) {
  // Double integrator measured by its velocity: e1 never reaches y = e2.
  Toml t;
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nB_f = [[0], [1]]\nC = [[0, 1]]\n";
  EXPECT_THAT(design_error(t.str()), AllOf(HasSubstr("bad.toml"), HasSubstr("Gamma case \"g\""),
                                           HasSubstr("(A~, C~) must be observable"), HasSubstr("rank(obsv) = 2")));
}

TEST(ScenarioErrors, SingularBuTransposeBu) {
  Toml t;
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0, 0], [1, 1]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n";
  t.lq = "[lq]\nQ = [[1, 0], [0, 1]]\nR = [[1, 0], [0, 1]]\n";
  EXPECT_THAT(design_error(t.str()),
              AllOf(HasSubstr("bad.toml"), HasSubstr("compensator: B_u'B_u must be invertible"),
                    HasSubstr("B_u = [[0, 0], [1, 1]]")));
}

TEST(ScenarioErrors, QNotPositiveSemidefinite) {
  Toml t;
  t.lq = "[lq]\nQ = [[-1, 0], [0, 1]]\nR = [[100]]\n";
  EXPECT_THAT(design_error(t.str()), AllOf(HasSubstr("bad.toml"), HasSubstr("Q must be positive semidefinite"),
                                           HasSubstr("[[-1, 0], [0, 1]]")));
}

TEST(ScenarioErrors, RNotPositiveDefinite) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[-3]]\n";
  EXPECT_THAT(design_error(t.str()),
              AllOf(HasSubstr("bad.toml"), HasSubstr("R must be symmetric positive definite"), HasSubstr("-3")));
}

TEST(ScenarioErrors, UnstableObserverPole) {
  Toml t;
  t.observer = "[observer]\npoles = [1, -400, -400]\n";
  EXPECT_THAT(design_error(t.str()),
              AllOf(HasSubstr("bad.toml"), HasSubstr("observer: poles must be stable"), HasSubstr("[1, -400, -400]")));
}

TEST(ScenarioErrors, NonHurwitzObserverGain) {
  // The paper's printed L = [60, 1100, 6e6] for the IWP is not stabilizing.
  Toml t;
  t.plant = "[plant]\nbuiltin = \"iwp\"\n";
  t.observer = "[observer]\nL = [60, 1100, 6e6]\n";
  EXPECT_THAT(design_error(t.str()), AllOf(HasSubstr("Gamma case \"g\""), HasSubstr("A~ - L C~ must be Hurwitz"),
                                           HasSubstr("6e+06")));
}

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

// ---------------------------------------------------------------- Gamma

TEST(ScenarioErrors, GammaNotPositiveSemidefinite) {
  Toml t;
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nname = \"bad\"\nvalue = [[0, 0], [1, 20]]\n";
  EXPECT_THAT(parse_error(t.str()),
              AllOf(HasSubstr("bad.toml: [[compensator.Gamma]][0] (\"bad\") value"),
                    HasSubstr("must be positive semidefinite"), HasSubstr("got [[0, 0], [1, 20]]"),
                    HasSubstr("(line 15)")));
}

TEST(ScenarioErrors, GammaWrongDimensions) {
  Toml t;
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nname = \"g3\"\nvalue = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[[compensator.Gamma]][0] (\"g3\") value"),
                                          HasSubstr("expected a 2x2 matrix"), HasSubstr("got 3x3 [[1, 0, 0],")));
}

TEST(ScenarioErrors, GammaDuplicateNames) {
  Toml t;
  t.compensator += "[[compensator.Gamma]]\nname = \"g\"\nvalue = [[0, 0], [0, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[[compensator.Gamma]][1] name"), HasSubstr("unique"),
                                          HasSubstr("\"g\""), HasSubstr("[[compensator.Gamma]][0]")));
}

TEST(ScenarioErrors, GammaMissing) {
  Toml t;
  t.compensator = "[compensator]\nacts_on = \"estimate\"\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[compensator] Gamma"), HasSubstr("missing required key")));
}

TEST(ScenarioErrors, GammaGivenAsAMatrix) {
  Toml t;
  t.compensator = "[compensator]\nGamma = [[1, 0], [0, 1]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[compensator] Gamma"), HasSubstr("array of tables"),
                                          HasSubstr("[[1, 0], [0, 1]]")));
}

TEST(ScenarioErrors, GammaEmptyArray) {
  Toml t;
  t.compensator = "[compensator]\nGamma = []\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[compensator] Gamma"), HasSubstr("at least one")));
}

TEST(ScenarioErrors, GammaCaseWithoutName) {
  Toml t;
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nvalue = [[0, 0], [0, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[[compensator.Gamma]][0] name"), HasSubstr("missing")));
}

TEST(ScenarioErrors, ActsOnUnknown) {
  Toml t;
  t.compensator = "[compensator]\nacts_on = \"both\"\n[[compensator.Gamma]]\nname = \"g\"\nvalue = [[0, 0], [0, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[compensator] acts_on"), HasSubstr("\"both\""),
                                          HasSubstr("\"estimate\", \"measured\"")));
}

// ---------------------------------------------------------------- dimensions

TEST(ScenarioErrors, QWrongDimensions) {
  Toml t;
  t.lq = "[lq]\nQ = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [lq] Q"), HasSubstr("expected a 2x2 matrix (n x n, n = 2)"),
                                          HasSubstr("got 3x3"), HasSubstr("(line 8)")));
}

TEST(ScenarioErrors, RWrongDimensions) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[1, 0], [0, 1]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[lq] R"), HasSubstr("expected a 1x1 matrix (m x m, m = 1)"),
                                          HasSubstr("got 2x2 [[1, 0], [0, 1]]")));
}

TEST(ScenarioErrors, ObserverGainWrongRows) {
  Toml t;
  t.observer = "[observer]\nL = [[60], [1100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer] L"), HasSubstr("expected a 3x1 matrix"),
                                          HasSubstr("got 2x1 [[60], [1100]]")));
}

TEST(ScenarioErrors, ObserverColumnNeedsOneOutput) {
  Toml t;
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nB_f = [[0], [1]]\nC = [[1, 0], [0, 1]]\n";
  t.observer = "[observer]\nL = [1, 2, 3]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer] L"), HasSubstr("r = 2"), HasSubstr("[1, 2, 3]")));
}

TEST(ScenarioErrors, ObserverPoleCount) {
  Toml t;
  t.observer = "[observer]\npoles = [-1, -2]\n";
  EXPECT_THAT(parse_error(t.str()),
              AllOf(HasSubstr("[observer] poles"), HasSubstr("n + q = 3 poles"), HasSubstr("got 2 [-1, -2]")));
}

TEST(ScenarioErrors, ObserverPoleBadEntry) {
  Toml t;
  t.observer = "[observer]\npoles = [-1, [-2, 1, 0], -3]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer] poles"), HasSubstr("entry 1"),
                                          HasSubstr("[re, im]"), HasSubstr("[-2, 1, 0]")));
}

TEST(ScenarioErrors, ObserverNeedsExactlyOne) {
  Toml t;
  t.observer = "[observer]\npoles = [-1, -2, -3]\nbandwidth = 10\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer]"), HasSubstr("exactly one of poles, bandwidth, L"),
                                          HasSubstr("got poles and bandwidth")));
  t.observer = "[observer]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("exactly one"), HasSubstr("got none")));
}

TEST(ScenarioErrors, BandwidthNotPositive) {
  Toml t;
  t.observer = "[observer]\nbandwidth = -5\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer] bandwidth"), HasSubstr("> 0"), HasSubstr("-5")));
}

TEST(ScenarioErrors, PlantMatricesDisagree) {
  Toml t;
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1], [2]]\nC = [[1, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant] B_u"), HasSubstr("n = 2 rows"), HasSubstr("3x1")));
  t.plant = "[plant]\nA = [[0, 1, 0], [0, 0, 1]]\nB_u = [[0], [1]]\nC = [[1, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant] A"), HasSubstr("square"), HasSubstr("2x3")));
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nC = [[1, 0, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant] C"), HasSubstr("n = 2 columns"), HasSubstr("1x3")));
}

TEST(ScenarioErrors, LimitsWrongCount) {
  Toml t;
  t.extra = "[limits]\nu_min = [-1, -1]\nu_max = [1, 1]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[limits] u_min"), HasSubstr("m = 1 entries"), HasSubstr("[-1, -1]")));
}

TEST(ScenarioErrors, LimitsOnlyOneGiven) {
  Toml t;
  t.extra = "[limits]\nu_max = [1]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[limits] u_min"), HasSubstr("both u_min and u_max")));
}

TEST(ScenarioErrors, LimitsOutOfOrder) {
  Toml t;
  t.extra = "[limits]\nu_min = [10]\nu_max = [-10]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[limits] u_min"), HasSubstr("u_min(0) < u_max(0)"),
                                          HasSubstr("got 10 and -10")));
}

TEST(ScenarioErrors, LimitsNan) {
  Toml t;
  t.extra = "[limits]\nu_min = [nan]\nu_max = [1]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[limits] u_min"), HasSubstr("entry 0"), HasSubstr("nan")));
}

TEST(ScenarioErrors, SamplingTsNotPositive) {
  Toml t;
  t.extra = "[sampling]\nTs = 0\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[sampling] Ts"), HasSubstr("> 0"), HasSubstr("got 0")));
  t.extra = "[sampling]\nform = \"current\"\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[sampling] Ts"), HasSubstr("missing required key")));
}

TEST(ScenarioErrors, SamplingUnknownDiscretization) {
  Toml t;
  t.extra = "[sampling]\nTs = 0.001\ndiscretization = \"tustin\"\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[sampling] discretization"), HasSubstr("\"tustin\""),
                                          HasSubstr("\"euler\", \"zoh\", \"matched\"")));
}

// ---------------------------------------------------------------- numbers

TEST(ScenarioErrors, NanInA) {
  Toml t;
  t.plant = "[plant]\nA = [[0, nan], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [plant] A"), HasSubstr("row 0, column 1"),
                                          HasSubstr("expected a finite number, got nan"), HasSubstr("(line 3)")));
}

TEST(ScenarioErrors, InfInQ) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, inf]]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[lq] Q"), HasSubstr("row 1, column 1"), HasSubstr("got inf")));
}

TEST(ScenarioErrors, RaggedRows) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0]]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()),
              AllOf(HasSubstr("[lq] Q"), HasSubstr("row 1 has 1 entries, row 0 has 2"), HasSubstr("got [0]")));
}

TEST(ScenarioErrors, EmptyMatrix) {
  Toml t;
  t.lq = "[lq]\nQ = []\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[lq] Q"), HasSubstr("non-empty"), HasSubstr("[]")));
}

TEST(ScenarioErrors, OneDimensionalArrayForAMatrix) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\nR = [100]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[lq] R"), HasSubstr("1-D array [100]"), HasSubstr("[[100]]")));
}

TEST(ScenarioErrors, NonNumericEntry) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, \"one\"]]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()),
              AllOf(HasSubstr("[lq] Q"), HasSubstr("row 1, column 1"), HasSubstr("expected a number, got string \"one\"")));
}

TEST(ScenarioErrors, StringWhereAMatrixIsWanted) {
  Toml t;
  t.lq = "[lq]\nQ = \"identity\"\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [lq] Q"), HasSubstr("expected a matrix"),
                                          HasSubstr("got string \"identity\""), HasSubstr("(line 8)")));
}

TEST(ScenarioErrors, WrongTypes) {
  Toml t;
  t.head = "name = 42\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("name"), HasSubstr("expected a string, got integer 42")));
  t = Toml{};
  t.head = "name = \"t\"\nlq = 3\n";
  t.lq = "";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[lq]"), HasSubstr("expected a table, got integer 3")));
  t = Toml{};
  t.observer = "[observer]\nbandwidth = \"fast\"\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[observer] bandwidth"), HasSubstr("string \"fast\"")));
}

// ---------------------------------------------------------------- keys

TEST(ScenarioErrors, UnknownTopLevelKey) {
  Toml t;
  t.extra = "[simulate]\nT = 5\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [simulate]"), HasSubstr("unknown top-level key"),
                                          HasSubstr("table {T}"), HasSubstr("known keys: name, description")));
  t.extra = "seed = 3\n";
  t.head = "seed = 3\nname = \"t\"\n";
  t.extra = "";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: seed"), HasSubstr("integer 3"), HasSubstr("(line 1)")));
}

TEST(ScenarioErrors, UnknownKeyInATable) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\nS = [[0], [0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [lq] S"), HasSubstr("unknown key"),
                                          HasSubstr("[[0], [0]]"), HasSubstr("known keys: Q, R"), HasSubstr("(line 10)")));
}

TEST(ScenarioErrors, UnknownIwpParameter) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"iwp\"\n[plant.parameters]\nmass = 1.0\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant.parameters] mass"), HasSubstr("unknown parameter"),
                                          HasSubstr("float 1"), HasSubstr("builtin \"iwp\""),
                                          HasSubstr("m_b [kg], m_w [kg]"), HasSubstr("(line 5)")));
}

TEST(ScenarioErrors, BadIwpParameterValue) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"iwp\"\n[plant.parameters]\nI_w = -1.0\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant.parameters]"), HasSubstr("I_w"), HasSubstr("-1")));
}

TEST(ScenarioErrors, MissingRequiredKey) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [lq] R"), HasSubstr("missing required key"),
                                          HasSubstr("1x1 input weight R > 0")));
}

TEST(ScenarioErrors, MissingRequiredTable) {
  Toml t;
  t.lq = "";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [lq]"), HasSubstr("missing required table")));
  t = Toml{};
  t.head = "";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: name"), HasSubstr("missing required key")));
}

TEST(ScenarioErrors, MissingPlantMatrix) {
  Toml t;
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nC = [[1, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant] B_u"), HasSubstr("missing required key")));
}

TEST(ScenarioErrors, UnknownBuiltin) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"pendulum\"\n";
  // The list is the registry's (sim::plant_names(), sorted), which holds at least the paper's two.
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: [plant] builtin"), HasSubstr("\"pendulum\""),
                                          HasSubstr("expected one of " + adrc::sim::plant_names()),
                                          HasSubstr("\"case_study\""), HasSubstr("\"iwp\""), HasSubstr("(line 3)")));
}

TEST(ScenarioErrors, BuiltinAndMatrices) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"case_study\"\nA = [[0, 1], [0, 0]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant] A"), HasSubstr("not both"), HasSubstr("case_study")));
}

TEST(ScenarioErrors, ParametersForTheWrongPlant) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"case_study\"\n[plant.parameters]\ng = 9.8\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant.parameters] g"), HasSubstr("unknown parameter"),
                                          HasSubstr("builtin \"case_study\""), HasSubstr("its parameters: b, b0")));
  t.plant += "";
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nC = [[1, 0]]\n[plant.parameters]\ng = 9.8\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[plant.parameters]"), HasSubstr("needs builtin"),
                                          HasSubstr("given by matrices")));
}

// ---------------------------------------------------------------- files and syntax

TEST(ScenarioErrors, BadTomlSyntax) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("bad.toml: invalid TOML at line 9"), HasSubstr("column")));
}

TEST(ScenarioErrors, DuplicateKeyIsATomlError) {
  Toml t;
  t.lq = "[lq]\nQ = [[20, 0], [0, 1]]\nQ = [[1, 0], [0, 1]]\nR = [[100]]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("invalid TOML at line 9"), HasSubstr("Q")));
}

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

const char* kSim =
    "[simulation]\nT = 1.0\nh = 1e-3\n"
    "[[simulation.disturbance]]\nname = \"pulse\"\n"
    "terms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";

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

TEST(ScenarioErrors, ReferenceNamesMustExist) {
  Toml t;
  t.extra = std::string(kSim) + "[reference.iae.pulse]\nnobody = 1.0\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("unknown Gamma case"), HasSubstr("nobody")));
  t.extra = std::string(kSim) + "[reference.iae.sine]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("unknown disturbance case"), HasSubstr("\"pulse\"")));
  t.extra = std::string(kSim) + "[reference.area]\n";
  EXPECT_THAT(parse_error(t.str()), AllOf(HasSubstr("[reference] area"), HasSubstr("known keys")));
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

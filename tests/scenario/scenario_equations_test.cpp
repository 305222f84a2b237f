// Scenarios whose plant is given as equations ([plant.equations], design by
// linearization at [plant.operating_point]) and whose true plant is
// overridden by parameters or by its own [simulation.plant.equations]. The
// design models are checked against the closed-form Jacobian of the
// equations; the simulated plants against the builtin case study they
// transcribe; every bad input by the parts of its message, its TOML line
// included.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/simulate.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using design::Matrix;
using design::Vector;
using test::parse_error;
using ::testing::AllOf;
using ::testing::HasSubstr;

// The 1-based line of the first line of text that contains needle (0 if none).
int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  for (int k = 1; std::getline(in, line); ++k)
    if (line.find(needle) != std::string::npos) return k;
  ADD_FAILURE() << "no line contains " << needle;
  return 0;
}

std::string line_text(const std::string& text, const std::string& needle) {
  return "(line " + std::to_string(line_of(text, needle)) + ")";
}

// The case study's true plant, eq. (15), with b = 10 as equations, linearized
// at x* = (0.3, -0.7); the design sections as in scenario_test_util's Toml.
// Each test replaces one part.
struct EqToml {
  std::string head = "name = \"eq\"\n";
  std::string plant = "[plant]\nmodel = \"linearized\"\n";
  std::string states = "states = [\"x1\", \"x2\"]\n";
  std::string inputs = "inputs = [\"u\"]\n";
  std::string disturbances = "disturbances = [\"d\"]\n";
  std::string parameters = "parameters = {b = 10.0}\n";
  std::string dx = "dx = [\"x2\", \"(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u\"]\n";
  std::string y = "y = [\"x1\"]\n";
  std::string plant_parameters;  // e.g. "[plant.parameters]\nb = 10.0\n"
  std::string operating_point = "[plant.operating_point]\nx = [0.3, -0.7]\n";
  std::string design =
      "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\n"
      "[observer]\npoles = [-400, -400, -400]\n"
      "[compensator]\n[[compensator.Gamma]]\nname = \"g\"\nvalue = [[1, 0], [0, 10]]\n"
      "[limits]\nu_min = [-10]\nu_max = [10]\n";
  std::string simulation;
  std::string str() const {
    return head + plant + "[plant.equations]\n" + states + inputs + disturbances + parameters + dx + y +
           plant_parameters + operating_point + design + simulation;
  }
};

// The closed-form Jacobian of eq. (15) at (x1, x2), u = d = 0:
//   A = [[0, 1], [(1 + cos x1)/40, (1 + cos x2)/40]], B_u = [0; b],
// B_f = [0; 1] (the input's channel), C = [1, 0].
design::PlantModel eq15_jacobian(double x1, double x2, double b) {
  design::PlantModel p;
  p.A = (Matrix(2, 2) << 0, 1, (1 + std::cos(x1)) / 40, (1 + std::cos(x2)) / 40).finished();
  p.Bu = (Matrix(2, 1) << 0, b).finished();
  p.Bf = (Matrix(2, 1) << 0, 1).finished();
  p.C = (Matrix(1, 2) << 1, 0).finished();
  return p;
}

// The linearization's tolerance (design/linearize.hpp): Richardson-extrapolated
// central differences, truncation O(h^4) ~ 1e-20, rounding ~ 3 eps |f| / h
// ~ 1e-11 absolute for |f| ~ 0.7 and h ~ 6e-6, against entries >= 0.02:
// 1e-7 relative leaves a margin of 1e4 and catches any wrong formula.
constexpr double kLinearization = 1e-7;

void expect_model_near(const design::PlantModel& a, const design::PlantModel& e, double rtol) {
  const auto near = [&](const Matrix& x, const Matrix& y, const char* what) {
    ASSERT_EQ(x.rows(), y.rows()) << what;
    ASSERT_EQ(x.cols(), y.cols()) << what;
    const double scale = y.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < y.rows(); ++i)
      for (Eigen::Index j = 0; j < y.cols(); ++j)
        EXPECT_NEAR(x(i, j), y(i, j), rtol * (y(i, j) != 0 ? std::abs(y(i, j)) : scale))
            << what << "(" << i << ", " << j << ")";
  };
  near(a.A, e.A, "A");
  near(a.Bu, e.Bu, "B_u");
  near(a.Bf, e.Bf, "B_f");
  near(a.C, e.C, "C");
}

// ---------------------------------------------------------------- the design model

TEST(ScenarioEquations, DesignModelIsTheClosedFormLinearization) {
  const EqToml t;
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  EXPECT_EQ(s.builtin, "");
  EXPECT_EQ(s.plant.plant().name, "equations");
  EXPECT_EQ(s.model.kind, ModelOrigin::Kind::linearized);
  ASSERT_EQ(s.model.x.size(), 2);
  EXPECT_EQ(s.model.x(0), 0.3);
  EXPECT_EQ(s.model.x(1), -0.7);
  EXPECT_EQ(s.model.u, Vector::Zero(1));  // not given: 0
  EXPECT_EQ(s.model.d, Vector::Zero(1));
  expect_model_near(s.spec.plant, eq15_jacobian(0.3, -0.7, 10), kLinearization);
  // f(x*) in closed form (not an equilibrium): (x2, (x1 + x2 + sin x1 + sin x2)/40).
  ASSERT_EQ(s.model.f0.size(), 2);
  EXPECT_NEAR(s.model.f0(0), -0.7, 1e-15);
  EXPECT_NEAR(s.model.f0(1), (0.3 - 0.7 + std::sin(0.3) + std::sin(-0.7)) / 40, 1e-16);
  EXPECT_GT(s.model.error_estimate, 0.0);
  EXPECT_LT(s.model.error_estimate, 1e-9);
  // The design runs on it.
  const design::Design d = design_case(s, s.cases[0]);
  EXPECT_EQ(d.lq.K.cols(), 2);
  EXPECT_EQ(d.aug.A.rows(), 3);
}

TEST(ScenarioEquations, DefaultModelOfEquationsIsLinearized) {
  // Equations have no analytic model, so model = "linearized" is implied;
  // without [plant.operating_point] the point is 0, where A = [[0, 1], [1/20, 1/20]].
  EqToml t;
  t.plant = "[plant]\n";
  t.operating_point = "";
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  EXPECT_EQ(s.model.kind, ModelOrigin::Kind::linearized);
  EXPECT_EQ(s.model.x, Vector::Zero(2));
  expect_model_near(s.spec.plant, eq15_jacobian(0, 0, 10), kLinearization);
}

TEST(ScenarioEquations, EquationPointOfEquation16) {
  // At (pi/2, pi/2) the Jacobian is eq. (16)'s [[0, 1], [1/40, 1/40]] (cos = 6e-17).
  EqToml t;
  t.operating_point = "[plant.operating_point]\nx = [1.5707963267948966, 1.5707963267948966]\nu = [0]\nd = [0]\n";
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  expect_model_near(s.spec.plant, design::case_study_model(), kLinearization);
}

TEST(ScenarioEquations, ParameterNamesWithValuesFromPlantParameters) {
  // parameters = ["b"] declares the name; [plant.parameters] gives its value.
  EqToml t;
  t.parameters = "parameters = [\"b\"]\n";
  t.plant_parameters = "[plant.parameters]\nb = 12.5\n";
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  EXPECT_EQ(s.plant.values["b"], 12.5);
  expect_model_near(s.spec.plant, eq15_jacobian(0.3, -0.7, 12.5), kLinearization);
  // [plant.parameters] also overrides a value the table form gives.
  EqToml o;
  o.plant_parameters = "[plant.parameters]\nb = 11.0\n";
  expect_model_near(parse_scenario(o.str(), "eq.toml").spec.plant, eq15_jacobian(0.3, -0.7, 11), kLinearization);
}

TEST(ScenarioEquations, DxAsATableKeyedByState) {
  // The keys may come in any order; each equation goes to its state.
  EqToml t;
  t.dx = "dx = {x2 = \"(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u\", x1 = \"x2\"}\n";
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  expect_model_near(s.spec.plant, eq15_jacobian(0.3, -0.7, 10), kLinearization);
  EXPECT_EQ(s.plant.plant().outputs[0].description, "x1");
}

// ---------------------------------------------------------------- the true plant

// A [simulation] with the sine of Table 1, continuous controller, T = 10, h = 1e-4.
std::string simulation_with(const std::string& plant) {
  return "[simulation]\nT = 10.0\nh = 1e-4\ncontroller = \"continuous\"\n" + plant +
         "[[simulation.disturbance]]\nname = \"sin\"\nterms = [{kind = \"sine\", amp = 2.0, omega = 1.0}]\n";
}

// The metrics of the scenario's true plant under its first case, and of the
// builtin case study (eq. 15 compiled, b = 10.5) under the same design and
// options: the equations are the builtin's formula, evaluated by muparser
// with the same IEEE operations (a few ulp apart at most); the closed loop
// is exponentially stable, so over 1e5 RK4 steps the integrals agree to
// ~1e-14. 1e-12 relative.
void expect_runs_like_builtin_case_study(const Scenario& s) {
  ASSERT_TRUE(s.simulation);
  const design::Design d = design_case(s, s.cases[0]);
  sim::SimOptions o = s.simulation->options;
  o.disturbance = s.simulation->disturbances[0].d;
  const sim::Metrics a = sim::simulate(s.simulation->plant, d, o).metrics;
  const sim::Metrics b = sim::simulate(sim::builtin_plant("case_study"), d, o).metrics;
  EXPECT_NEAR(a["iae"][0], b["iae"][0], 1e-12 * b["iae"][0]);
  EXPECT_NEAR(a["ise"][0], b["ise"][0], 1e-12 * b["ise"][0]);
  EXPECT_NEAR(a["int_u2"][0], b["int_u2"][0], 1e-12 * b["int_u2"][0]);
  EXPECT_NEAR(a["peak_abs_e"][0], b["peak_abs_e"][0], 1e-12 * b["peak_abs_e"][0]);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(ScenarioEquations, SimulationPlantOverridesAnEquationParameter) {
  // [plant.equations] has b = 10 (the design model's B_u), [simulation.plant]
  // b = 10.5 (eq. 15's true gain): the simulated plant changes, the design
  // model does not.
  EqToml t;
  t.simulation = simulation_with("[simulation.plant]\nb = 10.5\n");
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  ASSERT_TRUE(s.simulation);
  EXPECT_EQ(s.plant.values["b"], 10.0);
  EXPECT_EQ(s.simulation->plant.values["b"], 10.5);
  EXPECT_TRUE(s.simulation->plant.values.given("b"));
  expect_model_near(s.spec.plant, eq15_jacobian(0.3, -0.7, 10), kLinearization);
  // The true plant's B_u in closed form, from its f.
  const design::Linearization truth = sim::linearize_plant(s.simulation->plant, Vector::Zero(2), Vector::Zero(1),
                                                           Vector::Zero(1));
  EXPECT_NEAR(truth.Bu(1, 0), 10.5, kLinearization * 10.5);
  expect_runs_like_builtin_case_study(s);

  // Without the override the true plant is [plant.equations]' own (b = 10).
  EqToml same;
  same.simulation = simulation_with("");
  const Scenario s2 = parse_scenario(same.str(), "eq.toml");
  EXPECT_EQ(s2.simulation->plant.values["b"], 10.0);
}

TEST(ScenarioEquations, SimulationPlantEquationsForAMismatchedTruePlant) {
  // The design model: the nominal equations of eq. (16) (linear, b = 10),
  // linearized at 0 exactly up to rounding (no truncation for a linear f;
  // f(+-h) = O(h |A|)): 1e-14 relative. The true plant: eq. (15) in
  // [simulation.plant.equations], its b from the other keys of
  // [simulation.plant], runs as the builtin case study.
  EqToml t;
  t.dx = "dx = [\"x2\", \"(x1 + x2)/40 + d + b*u\"]\n";
  t.operating_point = "";
  t.simulation = simulation_with(
      "[simulation.plant]\nb = 10.5\n"
      "[simulation.plant.equations]\n"
      "states = [\"x1\", \"x2\"]\ninputs = [\"u\"]\ndisturbances = [\"d\"]\nparameters = [\"b\"]\n"
      "dx = [\"x2\", \"(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u\"]\ny = [\"x1\"]\n");
  const Scenario s = parse_scenario(t.str(), "eq.toml");
  expect_model_near(s.spec.plant, design::case_study_model(), 1e-14);
  ASSERT_TRUE(s.simulation);
  EXPECT_EQ(s.simulation->plant.plant().name, "equations");
  EXPECT_NE(s.simulation->plant.info, s.plant.info);
  EXPECT_EQ(s.simulation->plant.values["b"], 10.5);
  // f of the true plant at a point, in closed form: x2' = (x1 + x2 + sin x1 + sin x2)/40 + d + b u.
  const double x[2] = {0.4, -0.2}, u = 0.3, dd = 0.1;
  double dx[2];
  s.simulation->plant.plant().f(s.simulation->plant.values, 0, x, &u, &dd, dx);
  const double ref = (0.4 - 0.2 + std::sin(0.4) + std::sin(-0.2)) / 40 + 0.1 + 10.5 * 0.3;
  EXPECT_NEAR(dx[1], ref, 1e-15 * 4);  // a few ulp of |ref| ~ 3.3
  expect_runs_like_builtin_case_study(s);
}

// ---------------------------------------------------------------- bad input

TEST(ScenarioEquationsErrors, SyntaxErrorNamesEquationPositionAndToken) {
  EqToml t;
  t.dx = "dx = [\"x2\", \"x1 + * 2\"]\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("bad.toml: [plant.equations] dx.x2 = \"x1 + * 2\": syntax error"),
                    HasSubstr("at position 5 (0-based)"), HasSubstr("near \"*\""),
                    HasSubstr(line_text(text, "dx = "))));
}

TEST(ScenarioEquationsErrors, CompileErrorsCarryTheLineOfTheirKey) {
  // The texts are compiled as a whole, after parsing; the message must still
  // carry the line of the key the fault is in, not of [plant.equations].
  EqToml t;
  t.y = "y = [\"x1 + u\"]\n";  // an output may not depend on the input
  std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant.equations] outputs[0] = \"x1 + u\""),
                                       HasSubstr("is an input"), HasSubstr(line_text(text, "y = "))));
  t = EqToml();
  t.states = "states = [\"x1\", \"sin\"]\n";
  text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("states[1] \"sin\": \"sin\" is reserved"),
                                       HasSubstr(line_text(text, "states = "))));
  t = EqToml();
  t.inputs = "inputs = [\"t\"]\n";
  text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("inputs[0] \"t\": \"t\" is reserved (time)"),
                                       HasSubstr(line_text(text, "inputs = "))));
}

TEST(ScenarioEquationsErrors, UnknownSymbol) {
  EqToml t;
  t.dx = "dx = [\"x2\", \"x2 + 3*x3 + b*u\"]\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("[plant.equations] dx.x2 = \"x2 + 3*x3 + b*u\": unknown symbol \"x3\" at position 7"),
                    HasSubstr("x1, x2 (states); u (inputs); d (disturbances); b (parameters)"),
                    HasSubstr(line_text(text, "dx = "))));
}

TEST(ScenarioEquationsErrors, DuplicateSymbol) {
  EqToml t;
  t.parameters = "parameters = {b = 10.0, x1 = 1.0}\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("[plant.equations] parameters[1] \"x1\": \"x1\" is already declared as states[0]"),
                    HasSubstr(line_text(text, "parameters = "))));
  EqToml u;
  u.disturbances = "disturbances = [\"u\"]\n";
  const std::string text2 = u.str();
  EXPECT_THAT(parse_error(text2), AllOf(HasSubstr("disturbances[0] \"u\": \"u\" is already declared as inputs[0]"),
                                        HasSubstr(line_text(text2, "disturbances = "))));
}

TEST(ScenarioEquationsErrors, DxArrayShorterThanStates) {
  EqToml t;
  t.dx = "dx = [\"x2\"]\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("[plant.equations] derivatives: expected one expression per state (n = 2: x1, x2), "
                              "got 1"),
                    HasSubstr(line_text(text, "dx = "))));
}

TEST(ScenarioEquationsErrors, DxTableMissingAState) {
  EqToml t;
  t.dx = "dx = {x1 = \"x2\"}\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("bad.toml: [plant.equations] dx"),
                                       HasSubstr("no equation for state x2 (one per state)"),
                                       HasSubstr(line_text(text, "dx = "))));
}

TEST(ScenarioEquationsErrors, DxTableWithAnUnknownStateKey) {
  EqToml t;
  t.dx = "dx = {x1 = \"x2\", x2 = \"b*u\", x3 = \"0\"}\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("bad.toml: [plant.equations] dx x3"),
                                       HasSubstr("not a state; the states: x1, x2"),
                                       HasSubstr(line_text(text, "dx = "))));
}

TEST(ScenarioEquationsErrors, ParameterWithoutAValue) {
  EqToml t;
  t.parameters = "parameters = [\"b\"]\n";  // and no [plant.parameters]
  const std::string text0 = t.str();
  EXPECT_THAT(parse_error(text0), AllOf(HasSubstr("[plant.equations] parameters[0] \"b\": no value given"),
                                        HasSubstr(line_text(text0, "parameters = "))));
  // [plant.parameters] may only set declared parameters.
  EqToml u;
  u.plant_parameters = "[plant.parameters]\nc = 1.0\n";
  const std::string text = u.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant.parameters] c"), HasSubstr("unknown parameter (= float 1)"),
                                       HasSubstr("their parameters: b"), HasSubstr(line_text(text, "c = 1.0"))));
}

TEST(ScenarioEquationsErrors, AnalyticModelForEquations) {
  EqToml t;
  t.plant = "[plant]\nmodel = \"analytic\"\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("bad.toml: [plant] model"), HasSubstr("no analytic design model; use \"linearized\""),
                    HasSubstr(line_text(text, "model = "))));
}

TEST(ScenarioEquationsErrors, OperatingPointOfTheWrongLength) {
  EqToml t;
  t.operating_point = "[plant.operating_point]\nx = [0.3]\n";
  std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("bad.toml: [plant.operating_point] x"), HasSubstr("expected 2 entries (x1, x2), got 1"),
                    HasSubstr(line_text(text, "x = [0.3]"))));
  t.operating_point = "[plant.operating_point]\nx = [0, 0]\nu = [1, 2]\n";
  text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant.operating_point] u"),
                                       HasSubstr("expected 1 entries (u), got 2"),
                                       HasSubstr(line_text(text, "u = [1, 2]"))));
  t.operating_point = "[plant.operating_point]\nx = [0, 0]\nv = [1]\n";
  text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant.operating_point]"), HasSubstr("unknown key"),
                                       HasSubstr("v"), HasSubstr(line_text(text, "v = [1]"))));
}

TEST(ScenarioEquationsErrors, OperatingPointOutsideTheDomain) {
  // sqrt(x1) at x1* = 0: the central differences evaluate it at -h.
  EqToml t;
  t.dx = "dx = [\"x2\", \"sqrt(x1) + d + b*u\"]\n";
  t.operating_point = "[plant.operating_point]\nx = [0, 0]\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("bad.toml: [plant.operating_point]"),
                                       HasSubstr("cannot linearize the equations here"), HasSubstr("sqrt(x1)"),
                                       HasSubstr(line_text(text, "[plant.operating_point]"))));
}

TEST(ScenarioEquationsErrors, OperatingPointAtAKink) {
  // x2' = -sign(x2) + b u linearized at x2* = 0, where f is not
  // differentiable: the central differences give D(h) = -1/h, D(h/2) = -2/h,
  // so d/dx2 = (4 D(h/2) - D(h))/3 = -7/(3h) ~ -3.9e5, and
  // design/linearize.hpp's error estimate |J - D(h/2)| = 1/(3h) flags it
  // (1/7 of the entry). The parser keeps the model regardless (ModelOrigin
  // stores the estimate, nothing reads it); the design then fails far from
  // the cause or runs on a meaningless model. (The same for the builtin
  // dc_motor with omega_c = 0: its header says model = "linearized" needs
  // omega_c > 0; A(1,1) comes out -1.5e7 and the design reports
  // "(A, B_u) must be controllable".) Expected: a ScenarioError at
  // [plant.operating_point] naming the unreliable Jacobian. Fails: see the
  // report.
  EqToml t;
  t.dx = "dx = [\"x2\", \"-sign(x2) + d + b*u\"]\n";
  t.operating_point = "[plant.operating_point]\nx = [0, 0]\n";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("bad.toml: [plant"), HasSubstr("(line ")));
}

TEST(ScenarioEquationsErrors, SimulationPlantEquationsErrorsNameTheirTable) {
  EqToml t;
  t.simulation = simulation_with(
      "[simulation.plant.equations]\n"
      "states = [\"x1\", \"x2\"]\ninputs = [\"u\"]\ndisturbances = [\"d\"]\nparameters = {b = 10.5}\n"
      "dx = [\"x2\", \"(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u + c\"]\ny = [\"x1\"]\n");
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text),
              AllOf(HasSubstr("bad.toml: [simulation.plant.equations] dx.x2"), HasSubstr("unknown symbol \"c\""),
                    HasSubstr(line_text(text, "+ c\""))));
  // The other keys of [simulation.plant] are the true equations' parameters.
  EqToml u;
  u.simulation = simulation_with(
      "[simulation.plant]\nk = 2.0\n"
      "[simulation.plant.equations]\n"
      "states = [\"x1\", \"x2\"]\ninputs = [\"u\"]\ndisturbances = [\"d\"]\nparameters = {b = 10.5}\n"
      "dx = [\"x2\", \"b*u + d\"]\ny = [\"x1\"]\n");
  const std::string text2 = u.str();
  EXPECT_THAT(parse_error(text2), AllOf(HasSubstr("[simulation.plant] k"), HasSubstr("their parameters: b"),
                                        HasSubstr(line_text(text2, "k = 2.0"))));
}

TEST(ScenarioEquationsErrors, EquationsAndBuiltinOrMatricesTogether) {
  EqToml t;
  t.plant = "[plant]\nbuiltin = \"case_study\"\n";
  const std::string text0 = t.str();
  EXPECT_THAT(parse_error(text0), AllOf(HasSubstr("[plant.equations]"), HasSubstr("give either builtin or equations"),
                                        HasSubstr(line_text(text0, "[plant.equations]"))));
  EqToml m;
  m.plant = "[plant]\nA = [[0, 1], [0, 0]]\n";
  const std::string text = m.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant] A"), HasSubstr("give either equations or the matrices"),
                                       HasSubstr(line_text(text, "A = "))));
}

TEST(ScenarioEquationsErrors, MissingStatesOrDx) {
  // The line of the table that lacks the key.
  EqToml t;
  t.states = "";
  const std::string text = t.str();
  EXPECT_THAT(parse_error(text), AllOf(HasSubstr("[plant.equations] states"), HasSubstr("missing required key"),
                                       HasSubstr(line_text(text, "[plant.equations]"))));
  EqToml d;
  d.dx = "";
  const std::string text2 = d.str();
  EXPECT_THAT(parse_error(text2), AllOf(HasSubstr("[plant.equations] dx"), HasSubstr("missing required key"),
                                        HasSubstr(line_text(text2, "[plant.equations]"))));
}

}  // namespace
}  // namespace adrc::scenario

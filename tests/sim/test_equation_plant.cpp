// Plants given as equations (sim/equation_plant.hpp) against the compiled
// builtins they transcribe: the paper's case study (eq. 15) and the inertia
// wheel pendulum with the ideal actuator (eq. 20's nonlinear form) run under
// the paper's designs give the builtins' metrics; their linearizations are
// eqs. (16) and (20) in closed form; a domain error at run time stops the
// simulation naming the time, the expression and the state.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/equation_plant.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/simulate.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using design::Matrix;
using design::Vector;
using ::testing::AllOf;
using ::testing::HasSubstr;

const double kPi = 3.14159265358979323846;

// Eq. (15) as text: the same formula as sim/plants/case_study.hpp's struct.
sim::EquationSpec case_study_equations(double b = 10.5) {
  sim::EquationSpec e;
  e.where = "[plant.equations]";
  e.states = {"x1", "x2"};
  e.inputs = {"u"};
  e.disturbances = {"d"};
  e.parameters = {{"b", b}};
  e.derivatives = {"x2", "(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u"};
  e.outputs = {"x1"};
  return e;
}

// The IWP with the ideal actuator (wheel acceleration = u) in its two body
// states, from the mechanics of sim/plants/iwp.hpp's header:
//   theta'' = (M g sin(theta) - C_b theta' + tau_d - I_w u) / J,
//   J = I_b + I_w + m_w l^2,  M = m_b l_b + m_w l,  Table 2's values.
sim::EquationSpec iwp_equations() {
  sim::EquationSpec e;
  e.where = "[plant.equations]";
  e.states = {"theta", "theta_dot"};
  e.inputs = {"u"};
  e.disturbances = {"tau_d"};
  e.parameters = {{"m_b", 0.19}, {"m_w", 0.04}, {"l_b", 0.080}, {"l", 0.081},
                  {"C_b", 1.02e-3}, {"I_b", 1.89e-3}, {"I_w", 2.23e-4}, {"g", 9.81}};
  e.derivatives = {"theta_dot",
                   "((m_b*l_b + m_w*l)*g*sin(theta) - C_b*theta_dot + tau_d - I_w*u) / (I_b + I_w + m_w*l^2)"};
  e.outputs = {"theta"};
  return e;
}

// Every metric of the table (sim/metrics.hpp) of a to rtol relative of b's
// (a metric that is 0 in b must be 0 in a; one not defined, NaN, in b must
// be NaN in a), the step count exactly.
void expect_metrics_near(const sim::Metrics& a, const sim::Metrics& b, double rtol, const std::string& what) {
  for (std::size_t k = 0; k < sim::kMetricCount; ++k) {
    const std::string name(sim::kMetrics[k].name);
    const std::vector<double>&x = a.value[k], &y = b.value[k];
    ASSERT_EQ(x.size(), y.size()) << what << " " << name;
    ASSERT_FALSE(y.empty()) << what << " " << name;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::isnan(y[i])) {
        EXPECT_TRUE(std::isnan(x[i])) << what << " " << name << "[" << i << "] = " << x[i] << ", expected NaN";
        continue;
      }
      EXPECT_NEAR(x[i], y[i], rtol * std::abs(y[i])) << what << " " << name << "[" << i << "]";
    }
  }
  EXPECT_EQ(a.steps, b.steps) << what;
}

// Entrywise |actual - expected| <= rtol |expected| (rtol times the largest
// |entry| where the closed form is 0).
void expect_matrix_near(const Matrix& actual, const Matrix& expected, double rtol, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  const double scale = expected.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      const double e = expected(i, j);
      EXPECT_NEAR(actual(i, j), e, rtol * (e != 0 ? std::abs(e) : scale)) << what << "(" << i << ", " << j << ")";
    }
}

// The case study's sampled design of scenarios/paper_case_study_sampled.toml:
// test_support's continuous one with Ts = 1 ms, forward-Euler predictor ESO.
design::Design case_study_sampled_design(double g22, bool conventional) {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  s.Gamma = conventional ? Matrix::Zero(2, 2) : (Matrix(2, 2) << 1, 0, 0, g22).finished();
  s.u_min = Vector::Constant(1, -10);
  s.u_max = Vector::Constant(1, 10);
  s.Ts = 1e-3;
  s.discretization = design::EsoDiscretization::euler;
  s.form = core::EsoForm::predictor;
  return design::design(s);
}

// The builtins are compiled C++ (an independent transcription of the same
// formula), the equations muparser bytecode on the same IEEE operations, in
// an order muparser may change: the plants' derivatives differ by at most a
// few ulp, and the closed loops are exponentially stable, so such
// perturbations do not grow; over 1e5 RK4 steps they would accumulate to
// ~1e-14 relative in the integrals (observed: bit-identical metrics for both
// plants). 1e-12 relative as the brief asks.
constexpr double kSameFormula = 1e-12;

TEST(EquationPlant, CaseStudyContinuousMatchesTheBuiltin) {
  const sim::PlantSpec eq = sim::equation_plant(case_study_equations());
  const sim::PlantSpec builtin = sim::builtin_plant("case_study");  // b = 10.5
  ASSERT_EQ(builtin.values["b"], 10.5);
  EXPECT_EQ(eq.plant().name, "equations");
  EXPECT_EQ(eq.values["b"], 10.5);
  for (const double g22 : {-1.0, 1.0, 100.0}) {  // -1: conventional (Gamma = 0)
    const design::Design des = sim_test::case_study_design(g22, g22 < 0);
    for (const sim::Signal& d : {sim::Signal::sine(2, 1), sim::Signal::pulse(0.1, 0.5, 1)}) {
      sim::SimOptions o;  // T = 10, h = 1e-4, RK4
      o.mode = sim::ControllerMode::continuous;
      o.disturbance = {d};
      const std::string what = "g22 = " + std::to_string(g22) + (d.smooth() ? ", sine" : ", pulse");
      const sim::Result a = sim::simulate(eq, des, o), b = sim::simulate(builtin, des, o);
      EXPECT_FALSE(a.sampled) << what;
      EXPECT_EQ(a.metrics.steps, 100000u) << what;
      expect_metrics_near(a.metrics, b.metrics, kSameFormula, what);
    }
  }
}

TEST(EquationPlant, CaseStudySampledMatchesTheBuiltin) {
  const sim::PlantSpec eq = sim::equation_plant(case_study_equations());
  const sim::PlantSpec builtin = sim::builtin_plant("case_study");
  for (const double g22 : {-1.0, 10.0}) {
    const design::Design des = case_study_sampled_design(g22, g22 < 0);
    for (const sim::Signal& d : {sim::Signal::sine(2, 1), sim::Signal::pulse(0.1, 0.5, 1)}) {
      sim::SimOptions o;
      o.mode = sim::ControllerMode::sampled;
      o.disturbance = {d};
      const std::string what = "sampled, g22 = " + std::to_string(g22) + (d.smooth() ? ", sine" : ", pulse");
      const sim::Result a = sim::simulate(eq, des, o), b = sim::simulate(builtin, des, o);
      EXPECT_TRUE(a.sampled) << what;
      EXPECT_EQ(a.Ts, 1e-3) << what;
      expect_metrics_near(a.metrics, b.metrics, kSameFormula, what);
    }
  }
}

TEST(EquationPlant, CaseStudyParameterOverrideIsTheBuiltinsB) {
  // The equations' parameter b set through ParameterValues (as a scenario's
  // [simulation.plant] does) against the builtin with the same b.
  sim::PlantSpec eq = sim::equation_plant(case_study_equations(10.5));
  eq.values.set("b", 9.0);
  const sim::PlantSpec builtin = [] {
    sim::PlantSpec s = sim::builtin_plant("case_study");
    s.values.set("b", 9.0);
    return s;
  }();
  const design::Design des = sim_test::case_study_design(10, false);
  sim::SimOptions o;
  o.mode = sim::ControllerMode::continuous;
  o.T = 3;
  o.disturbance = {sim::Signal::pulse(0.1, 0.5, 1)};
  expect_metrics_near(sim::simulate(eq, des, o).metrics, sim::simulate(builtin, des, o).metrics, kSameFormula,
                      "b = 9");
}

// The paper's IWP design (scenarios/paper_iwp.toml): Q = I, R = 30,
// L = [60, 1100, 6000], Gamma on the measured state, Ts = 1 ms, Euler predictor.
design::Design iwp_design(double g1, double g2) {
  design::DesignSpec s;
  s.plant = design::iwp_model();
  s.Q = Matrix::Identity(2, 2);
  s.R = Matrix::Constant(1, 1, 30);
  s.observer.gain = (Matrix(3, 1) << 60, 1100, 6000).finished();
  s.Gamma = (Matrix(2, 2) << g1, 0, g1, g2).finished();
  s.gamma_acts_on = design::ActsOn::measured;
  s.Ts = 1e-3;
  s.discretization = design::EsoDiscretization::euler;
  s.form = core::EsoForm::predictor;
  return design::design(s);
}

TEST(EquationPlant, IwpIdealActuatorMatchesTheBuiltin) {
  // The builtin has 6 states (theta, theta', omega, omega_ref, z1, z2); with
  // the ideal actuator (theta, theta') evolve on their own, by the formula of
  // iwp_equations(), and are the builtin's measured state, so the measured-
  // state design (G on (theta, theta')) sees the same signals in both.
  // the 0.1 s reading of the pulse (scenarios/examples/paper_iwp_pulse_0p1s.toml): sampled, T = 10, RK4 h = 1e-4, the torque
  // pulse 5.7693e-3 N m on [1, 1.1). kSameFormula: as for the case study.
  const sim::PlantSpec eq = sim::equation_plant(iwp_equations());
  sim::PlantSpec builtin = sim::builtin_plant("iwp");
  builtin.values.set("actuator", 1);  // "ideal"
  ASSERT_EQ(builtin.plant().parameter("actuator").choices[1], "ideal");
  builtin.plant().prepare(builtin.values);
  ASSERT_EQ(eq.plant().n(), 2u);
  ASSERT_EQ(builtin.plant().n(), 6u);
  ASSERT_EQ(builtin.plant().nm(), 2u);
  sim::SimOptions o;
  o.T = 10;
  o.h = 1e-4;
  o.mode = sim::ControllerMode::sampled;
  o.disturbance = {sim::Signal::pulse(1.0, 1.1, 5.7693e-3)};
  for (const auto& [g1, g2] : {std::pair{0.0, 0.0}, std::pair{1.0, 20.0}, std::pair{1.0, 50.0}}) {
    const design::Design des = iwp_design(g1, g2);
    const std::string what = "Gamma row [" + std::to_string(g1) + ", " + std::to_string(g2) + "]";
    sim::Result a, b;
    ASSERT_NO_THROW(a = sim::simulate(eq, des, o)) << what;
    ASSERT_NO_THROW(b = sim::simulate(builtin, des, o)) << what;
    EXPECT_GT(a.metrics["iae"][0], 0.0) << what;
    EXPECT_NEAR(a.metrics["iae"][0], b.metrics["iae"][0], kSameFormula * b.metrics["iae"][0]) << what;
    expect_metrics_near(a.metrics, b.metrics, kSameFormula, what);
  }
}

TEST(EquationPlant, LinearizationIsEquation16) {
  // As for the builtin (test_plant_registry.cpp): df2/dx_i = (1 + cos x_i)/40
  // is 1/40 at pi/2; finite-difference error ~ 4e-10 relative there. 1e-7.
  const sim::PlantSpec eq = sim::equation_plant(case_study_equations(10.0));
  const design::Linearization lin =
      sim::linearize_plant(eq, Vector::Constant(2, kPi / 2), Vector::Zero(1), Vector::Zero(1));
  const Matrix eq16 = (Matrix(2, 2) << 0, 1, 1.0 / 40, 1.0 / 40).finished();
  const Matrix Bu = (Matrix(2, 1) << 0, 10).finished();
  expect_matrix_near(lin.A, eq16, 1e-7, "A");
  expect_matrix_near(lin.Bu, Bu, 1e-7, "B_u");
  expect_matrix_near(lin.Bd, (Matrix(2, 1) << 0, 1).finished(), 1e-7, "B_d");
  expect_matrix_near(lin.C, (Matrix(1, 2) << 1, 0).finished(), 1e-7, "C");
  const design::PlantModel pm = sim::linearized_model(lin);
  expect_matrix_near(pm.Bf, (Matrix(2, 1) << 0, 1).finished(), 0, "B_f (the input's channel)");

  // The nominal model as equations, (x1 + x2)/40 + b0 u, is linear: at 0 the
  // central differences have no truncation error and f(+-h) = O(h |A|), so
  // only the rounding of a few operations remains (observed 1.4e-16
  // relative, one ulp of 1/40): 1e-14 relative.
  sim::EquationSpec nominal = case_study_equations(10.0);
  nominal.parameters = {{"b0", 10.0}};
  nominal.derivatives[1] = "(x1 + x2)/40 + d + b0*u";
  const design::Linearization ln =
      sim::linearize_plant(sim::equation_plant(nominal), Vector::Zero(2), Vector::Zero(1), Vector::Zero(1));
  const design::PlantModel model = design::case_study_model();
  expect_matrix_near(ln.A, model.A, 1e-14, "nominal A");
  expect_matrix_near(ln.Bu, model.Bu, 1e-14, "nominal B_u");
  expect_matrix_near(ln.C, model.C, 1e-14, "nominal C");
  expect_matrix_near(sim::linearized_model(ln).Bf, model.Bf, 0, "nominal B_f");
  EXPECT_LT(ln.error_estimate, 1e-9);
}

TEST(EquationPlant, LinearizationIsEquation20) {
  // Eq. (20) with Table 2's values in closed form; finite differences of
  // sin(theta) at 0: truncation O(h^4), rounding ~ eps |A|. 1e-7 relative.
  const double m_b = 0.19, m_w = 0.04, l_b = 0.080, l = 0.081, C_b = 1.02e-3, I_b = 1.89e-3, I_w = 2.23e-4,
               g = 9.81;
  const double J = I_b + I_w + m_w * l * l, M = m_b * l_b + m_w * l;
  const Matrix A = (Matrix(2, 2) << 0, 1, M * g / J, -C_b / J).finished();
  const Matrix Bu = (Matrix(2, 1) << 0, -I_w / J).finished();
  const design::Linearization lin =
      sim::linearize_plant(sim::equation_plant(iwp_equations()), Vector::Zero(2), Vector::Zero(1), Vector::Zero(1));
  expect_matrix_near(lin.A, A, 1e-7, "A");
  expect_matrix_near(lin.Bu, Bu, 1e-7, "B_u");
  expect_matrix_near(lin.Bd, (Matrix(2, 1) << 0, 1 / J).finished(), 1e-7, "B_d");
  const design::PlantModel paper = design::iwp_model();
  expect_matrix_near(lin.A, paper.A, 1e-7, "iwp_model A");
  expect_matrix_near(lin.Bu, paper.Bu, 1e-7, "iwp_model B_u");
}

TEST(EquationPlant, DomainErrorStopsTheSimulationNamingTimeExpressionAndState) {
  // x1' = -1 whatever the controller does, so x1(t) = 0.010025 - t exactly
  // (RK4 integrates a constant exactly; rounding over 100 steps ~ 1e-16);
  // x2' = sqrt(x1) + b u + d. On the grid h = 1e-4, x1(0.01) = 2.5e-5 > 0 and
  // the next RK stage, at t = 0.01 + h/2 with x1 = 2.5e-5 - h/2 = -2.5e-5, is
  // the first with x1 < 0: its sqrt must stop the run there, not clamp.
  // Both printed with %.9g: 1e-9 relative.
  sim::EquationSpec e = case_study_equations(10.0);
  e.derivatives = {"-1", "sqrt(x1) + b*u + d"};
  const sim::PlantSpec eq = sim::equation_plant(e);
  const design::Design des = sim_test::case_study_design(0, true);
  sim::SimOptions o;
  o.T = 1;
  o.h = 1e-4;
  o.mode = sim::ControllerMode::continuous;
  o.x0 = {0.010025, -1};
  EXPECT_THROW(sim::simulate(eq, des, o), sim::EquationError);
  const std::string msg = sim_test::what_of([&] { sim::simulate(eq, des, o); });
  EXPECT_THAT(msg, AllOf(HasSubstr("[plant.equations] dx.x2 = \"sqrt(x1) + b*u + d\" gave nan at t = "),
                         HasSubstr(": x1 = -"), HasSubstr(", x2 = "), HasSubstr(", u = "), HasSubstr(", d = 0")));
  double t = -1, x1 = 1;
  const auto at = msg.find("at t = "), xp = msg.find("x1 = ");
  ASSERT_NE(at, std::string::npos);
  ASSERT_NE(xp, std::string::npos);
  ASSERT_EQ(std::sscanf(msg.c_str() + at, "at t = %lf", &t), 1) << msg;
  ASSERT_EQ(std::sscanf(msg.c_str() + xp, "x1 = %lf", &x1), 1) << msg;
  EXPECT_NEAR(t, 0.01005, 1e-9 * 0.01005) << msg;
  EXPECT_NEAR(x1, -2.5e-5, 1e-9 * 2.5e-5) << msg;
}

TEST(EquationPlant, SizeMismatchNamesBothSizes) {
  sim::EquationSpec e;
  e.states = {"x"};
  e.inputs = {"u"};
  e.derivatives = {"-x + u"};
  e.outputs = {"x"};
  const sim::PlantSpec first_order = sim::equation_plant(e);
  EXPECT_EQ(first_order.plant().p(), 0u);
  sim::SimOptions o;
  o.T = 0.01;
  // A truth of another n runs under a design on the estimate only; a design
  // that feeds back the measured state needs the design's n.
  EXPECT_NO_THROW(sim::simulate(first_order, sim_test::case_study_design(0, true), o));
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate(first_order, sim_test::case_study_design(1, false, 10, design::ActsOn::measured), o); }),
            "simulation: the design feeds back the measured state (Gamma acts on the measured state), so the "
            "plant must have the design's n = 2 states; it has n = 1");
}

TEST(EquationPlant, DeclarationFollowsTheEquations) {
  const sim::PlantSpec eq = sim::equation_plant(iwp_equations());
  const sim::PlantInfo& info = eq.plant();
  EXPECT_EQ(info.n(), 2u);
  EXPECT_EQ(info.m(), 1u);
  EXPECT_EQ(info.r(), 1u);
  EXPECT_EQ(info.p(), 1u);
  EXPECT_EQ(info.nm(), 2u);  // the measured state is x
  EXPECT_EQ(info.states[1].name, "theta_dot");
  EXPECT_EQ(info.disturbances[0].name, "tau_d");
  EXPECT_FALSE(info.design_model);  // design by linearization only
  ASSERT_EQ(info.parameters.size(), 8u);
  EXPECT_EQ(info.parameters[7].name, "g");
  EXPECT_EQ(eq.values["I_w"], 2.23e-4);
  // An equation parameter is unbounded: any finite value is admitted.
  EXPECT_TRUE(info.parameter("C_b").admits(-1.0));
  EXPECT_THAT(sim_test::what_of([&] { (void)info.parameter("C_w"); }),
              AllOf(HasSubstr("no parameter \"C_w\""), HasSubstr("m_b, m_w, l_b, l, C_b, I_b, I_w, g")));
}

}  // namespace

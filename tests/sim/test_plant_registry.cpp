// The plant registry (sim/plant_registry.hpp) and its builtins: the
// declarations, the linearizations (sim/linearize_plant.hpp) against closed
// forms derived here, the dynamics f against the equations of each plant
// file's header comment written out independently (an Eigen mass-matrix
// solve, closed-form responses, conserved energy and momentum integrated by
// an RK4 of this file), the closed loops of the two new builtins, and the
// error messages. Each numerical test names its tolerance and why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/simulate.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using design::Matrix;
using design::Vector;
using ::testing::AllOf;
using ::testing::HasSubstr;

const double kPi = 3.14159265358979323846;

// Entrywise |actual - expected| <= rtol |expected|; an entry the closed form
// has at 0 gets rtol times the matrix's largest |entry| (a relative tolerance
// has no scale of its own there).
void expect_matrix_near(const Matrix& actual, const Matrix& expected, double rtol, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  const double scale = expected.size() ? expected.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      const double e = expected(i, j);
      EXPECT_NEAR(actual(i, j), e, rtol * (e != 0 ? std::abs(e) : scale))
          << what << "(" << i << ", " << j << ")";
    }
}

// The choice parameter's index of `choice`, from its declaration.
double choice_index(const sim::PlantInfo& info, const std::string& name, const std::string& choice) {
  const sim::Parameter& p = info.parameter(name);
  const auto it = std::find(p.choices.begin(), p.choices.end(), choice);
  EXPECT_NE(it, p.choices.end()) << name << " has no choice " << choice;
  return static_cast<double>(it - p.choices.begin());
}

// A builtin with some parameters changed, prepared.
sim::PlantSpec builtin_with(const std::string& name, const std::vector<std::pair<std::string, double>>& set) {
  sim::PlantSpec s = sim::builtin_plant(name);
  for (const auto& [k, v] : set) s.values.set(k, v);
  if (s.plant().prepare) s.plant().prepare(s.values);
  return s;
}

std::vector<double> eval_f(const sim::PlantSpec& s, const std::vector<double>& x, const std::vector<double>& u,
                           const std::vector<double>& d, double t = 0) {
  std::vector<double> dx(s.plant().n(), std::numeric_limits<double>::quiet_NaN());
  s.plant().f(s.values, t, x.data(), u.data(), d.data(), dx.data());
  return dx;
}

// ---------------------------------------------------------------- declarations

// The channel counts each plant file's header comment gives (n, m, r, p, the
// measured state), and whether it has an analytic design model.
struct Declared {
  const char* name;
  unsigned n, m, r, p, nm;
};
constexpr Declared kDeclared[] = {
    {"cart_pendulum", 4, 1, 2, 1, 4},  // [p, p', phi, phi'], F, y = [p, phi], F_d
    {"case_study", 2, 1, 1, 1, 2},     // eq. (15)
    {"dc_motor", 2, 1, 1, 1, 2},       // [theta, omega], voltage, theta, load torque
    {"iwp", 6, 1, 1, 1, 2},            // [theta, theta', omega, omega_ref, z1, z2], measured (theta, theta')
};

TEST(PlantRegistry, NamesSortedUniqueAndFindable) {
  const auto& reg = sim::plant_registry();
  std::vector<std::string> names;
  for (const auto& p : reg) {
    ASSERT_TRUE(p);
    names.push_back(p->name);
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate name";
  for (const Declared& d : kDeclared)
    EXPECT_NE(std::find(names.begin(), names.end(), d.name), names.end()) << d.name;
  std::string quoted;
  for (const std::string& n : names) quoted += (quoted.empty() ? "\"" : ", \"") + n + "\"";
  EXPECT_EQ(sim::plant_names(), quoted);
  for (const auto& p : reg) {
    EXPECT_EQ(sim::find_plant(p->name), p) << p->name;  // the registry's one object
    const sim::PlantSpec s = sim::builtin_plant(p->name);
    EXPECT_EQ(s.info, p) << p->name;
    EXPECT_EQ(s.values.values(), p->defaults().values()) << p->name;
  }
}

TEST(PlantRegistry, DeclaredChannelCounts) {
  for (const Declared& d : kDeclared) {
    SCOPED_TRACE(d.name);
    const auto info = sim::find_plant(d.name);
    EXPECT_EQ(info->n(), d.n);
    EXPECT_EQ(info->m(), d.m);
    EXPECT_EQ(info->r(), d.r);
    EXPECT_EQ(info->p(), d.p);
    EXPECT_EQ(info->nm(), d.nm);
    ASSERT_TRUE(info->design_model) << "every builtin so far has an analytic model";
    // The design model lives on the measured state (the design's n is nm).
    const design::PlantModel pm = info->design_model(info->defaults());
    EXPECT_EQ(pm.A.rows(), d.nm);
    EXPECT_EQ(pm.A.cols(), d.nm);
    EXPECT_EQ(pm.Bu.rows(), d.nm);
    EXPECT_EQ(pm.Bu.cols(), d.m);
    EXPECT_EQ(pm.Bf.rows(), d.nm);
    EXPECT_GE(pm.Bf.cols(), 1);
    EXPECT_EQ(pm.C.rows(), d.r);
    EXPECT_EQ(pm.C.cols(), d.nm);
  }
}

TEST(PlantRegistry, EveryEntryIsWellFormed) {
  for (const auto& info : sim::plant_registry()) {
    SCOPED_TRACE(info->name);
    EXPECT_FALSE(info->description.empty());
    EXPECT_FALSE(info->reference.empty());
    EXPECT_GE(info->n(), 1u);
    EXPECT_GE(info->m(), 1u);
    EXPECT_GE(info->r(), 1u);
    EXPECT_GE(info->nm(), 1u);
    EXPECT_LE(info->nm(), info->n());
    for (const auto* kind : {&info->states, &info->inputs, &info->outputs, &info->disturbances, &info->measured}) {
      std::set<std::string> seen;
      for (const sim::Channel& c : *kind) {
        EXPECT_FALSE(c.name.empty());
        EXPECT_TRUE(seen.insert(c.name).second) << "duplicate channel " << c.name;
      }
    }
    ASSERT_TRUE(info->simulate);
    ASSERT_TRUE(info->f);
    ASSERT_TRUE(info->h);

    std::set<std::string> pnames;
    for (const sim::Parameter& p : info->parameters) {
      SCOPED_TRACE(p.name);
      EXPECT_TRUE(pnames.insert(p.name).second) << "duplicate parameter";
      EXPECT_TRUE(p.admits(p.value)) << "default " << p.value << " outside " << p.range_text();
      EXPECT_FALSE(p.range_text().empty());
      EXPECT_EQ(&info->parameter(p.name), &p);
      if (p.is_choice()) {
        EXPECT_FALSE(p.admits(static_cast<double>(p.choices.size())));
        EXPECT_FALSE(p.admits(0.5));
      }
      EXPECT_FALSE(p.admits(std::numeric_limits<double>::quiet_NaN()));
    }

    sim::ParameterValues v;
    ASSERT_NO_THROW(v = info->defaults());
    ASSERT_EQ(v.values().size(), info->parameters.size());
    for (std::size_t i = 0; i < info->parameters.size(); ++i) {
      const sim::Parameter& p = info->parameters[i];
      SCOPED_TRACE(p.name);
      EXPECT_FALSE(v.given(p.name));  // defaults are not "given", derived ones included
      EXPECT_TRUE(p.admits(v.values()[i]));
      if (!p.derived) {
        EXPECT_EQ(v.values()[i], p.value);
      }
      EXPECT_EQ(v[p.name], v.values()[i]);
    }

    // f and h at the origin with the defaults are finite.
    const std::vector<double> x(info->n(), 0.0), u(info->m(), 0.0), d(info->p(), 0.0);
    std::vector<double> dx(info->n(), std::numeric_limits<double>::quiet_NaN()), y(info->r(), std::nan(""));
    info->f(v, 0.0, x.data(), u.data(), d.data(), dx.data());
    info->h(v, x.data(), y.data());
    for (double e : dx) EXPECT_TRUE(std::isfinite(e));
    for (double e : y) EXPECT_TRUE(std::isfinite(e));
  }
}

TEST(PlantRegistry, IwpDerivedTorqueConstantMatchesItsDeclaredDefault) {
  // k_t is derived (calibrated to speed_bandwidth = 30 rad/s in prepare); the
  // declared default is that calibration's result printed to 16 digits, and
  // the calibration stops at a relative bracket of 1e-14: 1e-12 relative.
  const auto info = sim::find_plant("iwp");
  const sim::Parameter& kt = info->parameter("k_t");
  EXPECT_TRUE(kt.derived);
  EXPECT_NEAR(info->defaults()["k_t"], kt.value, 1e-12 * kt.value);
  // With the ideal actuator there is no speed loop and nothing to calibrate.
  const sim::PlantSpec ideal = builtin_with("iwp", {{"actuator", choice_index(*info, "actuator", "ideal")}});
  EXPECT_FALSE(ideal.values.given("k_t"));
}

// ---------------------------------------------------------------- linearization

// Closed form of the cart-pendulum's linearization at the upright rest, from
// the mass matrix of the header comment with cos(0) = 1, sin(phi) ~ phi and
// the phi_dot^2 term (zero derivative at phi_dot = 0) dropped:
//   [M+m  ml; ml  Jp] [p''; phi''] = [F + d - b p'; m g l phi - c phi'].
struct CartParams {
  double M = 0.5, m = 0.2, l = 0.3, I = 6e-3, b = 0.1, c = 1e-3, g = 9.81;  // the header's defaults
};

void cart_linear(const CartParams& q, Matrix& A, Matrix& Bu, Matrix& Bd) {
  const double ml = q.m * q.l, Jp = q.I + q.m * q.l * q.l;
  Eigen::Matrix2d Mass;
  Mass << q.M + q.m, ml, ml, Jp;
  // Right-hand side rows as linear forms in [p, p', phi, phi', F, d].
  Eigen::Matrix<double, 2, 6> rhs;
  rhs << 0, -q.b, 0, 0, 1, 1,                       //
      0, 0, q.m * q.g * q.l, -q.c, 0, 0;
  const Eigen::Matrix<double, 2, 6> acc = Mass.inverse() * rhs;  // [p''; phi''] per variable
  A = Matrix::Zero(4, 4);
  A(0, 1) = 1;
  A(2, 3) = 1;
  A.row(1) = acc.row(0).head(4);
  A.row(3) = acc.row(1).head(4);
  Bu = Matrix::Zero(4, 1);
  Bu(1, 0) = acc(0, 4);
  Bu(3, 0) = acc(1, 4);
  Bd = Matrix::Zero(4, 1);
  Bd(1, 0) = acc(0, 5);
  Bd(3, 0) = acc(1, 5);
}

TEST(PlantLinearization, CartPendulumAtUprightRestIsItsAnalyticModel) {
  // At x = 0 the analytic model is the exact Jacobian (see cart_linear), so
  // linearize_plant differs from it only by its finite-difference error: the
  // Richardson truncation is O(h^4 f^(5)) ~ (6e-6)^4 ~ 1e-21 and the rounding
  // ~ eps |f(x* +- h)| / h ~ eps |A| since f(0) = 0 (observed 3e-16
  // relative). 1e-7 relative as the brief asks; a wrong sign, factor or
  // parameter shows at O(1).
  for (const bool other : {false, true}) {
    CartParams q;
    std::vector<std::pair<std::string, double>> set;
    if (other) {  // every parameter different, so a swapped name in make() would show
      q = {1.2, 0.35, 0.5, 0.01, 0.3, 0.02, 9.7};
      set = {{"M", q.M}, {"m", q.m}, {"l", q.l}, {"I", q.I}, {"b", q.b}, {"c", q.c}, {"g", q.g}};
    }
    SCOPED_TRACE(other ? "other parameters" : "defaults");
    const sim::PlantSpec s = builtin_with("cart_pendulum", set);
    Matrix A, Bu, Bd;
    cart_linear(q, A, Bu, Bd);
    const design::Linearization lin =
        sim::linearize_plant(s, Vector::Zero(4), Vector::Zero(1), Vector::Zero(1));
    expect_matrix_near(lin.A, A, 1e-7, "A");
    expect_matrix_near(lin.Bu, Bu, 1e-7, "B_u");
    expect_matrix_near(lin.Bd, Bd, 1e-7, "B_d");  // d is a force on the cart: B_d = B_u
    const Matrix C = (Matrix(2, 4) << 1, 0, 0, 0, 0, 0, 1, 0).finished();
    expect_matrix_near(lin.C, C, 1e-7, "C");
    EXPECT_EQ(lin.f0.cwiseAbs().maxCoeff(), 0.0);  // the upright rest is an equilibrium
    EXPECT_LT(lin.error_estimate, 1e-7 * A.cwiseAbs().maxCoeff());

    const design::PlantModel pm = s.plant().design_model(s.values);
    expect_matrix_near(pm.A, A, 1e-12, "analytic A");  // two closed forms: roundoff only
    expect_matrix_near(pm.Bu, Bu, 1e-12, "analytic B_u");
    expect_matrix_near(pm.C, C, 0, "analytic C");
    const Matrix Bf = (Matrix(4, 2) << 0, 0, 1, 0, 0, 0, 0, 1).finished();  // the input's channels
    expect_matrix_near(pm.Bf, Bf, 0, "analytic B_f");
    expect_matrix_near(sim::input_channels(lin.Bu), Bf, 0, "input_channels");
  }
}

// The DC motor's closed forms, from J omega' = k_t (u - k_e omega)/R - b omega
// - T_c s(omega) + tau_d with s = tanh(omega/omega_c):
//   d omega'/d omega = -(b + k_t k_e/R)/J - T_c sech^2(omega/omega_c)/(omega_c J)
//   d omega'/d u = k_t/(R J),  d omega'/d tau_d = 1/J.
struct MotorParams {
  double J = 5e-5, b = 1e-5, k_t = 0.05, k_e = 0.05, R = 2.0, T_c = 2e-3, omega_c = 0;  // the header's defaults
};

TEST(PlantLinearization, DcMotorWithoutCoulombFrictionIsItsAnalyticModel) {
  // T_c = 0 makes f linear: no truncation error at all, rounding ~ eps |f| / h
  // relative to the entries (~1e-10 at omega = 3, where |f| ~ 1e4 and
  // h ~ 1.8e-5; ~1e-15 at 0). 1e-7 relative as the brief asks.
  const MotorParams q;
  const sim::PlantSpec s = builtin_with("dc_motor", {{"T_c", 0.0}});
  const double a22 = -(q.b + q.k_t * q.k_e / q.R) / q.J, b2 = q.k_t / (q.R * q.J);
  EXPECT_DOUBLE_EQ(a22, -25.2);
  EXPECT_DOUBLE_EQ(b2, 500.0);
  const Matrix A = (Matrix(2, 2) << 0, 1, 0, a22).finished();
  const Matrix Bu = (Matrix(2, 1) << 0, b2).finished();
  const Matrix Bd = (Matrix(2, 1) << 0, 1 / q.J).finished();
  for (const double omega : {0.0, 3.0, -40.0}) {
    SCOPED_TRACE(omega);
    const design::Linearization lin =
        sim::linearize_plant(s, (Vector(2) << 0.4, omega).finished(), Vector::Constant(1, 2.0), Vector::Zero(1));
    expect_matrix_near(lin.A, A, 1e-7, "A");
    expect_matrix_near(lin.Bu, Bu, 1e-7, "B_u");
    expect_matrix_near(lin.Bd, Bd, 1e-7, "B_d");
    expect_matrix_near(lin.C, (Matrix(1, 2) << 1, 0).finished(), 1e-7, "C");
  }
  const design::PlantModel pm = s.plant().design_model(s.values);
  expect_matrix_near(pm.A, A, 1e-15, "analytic A");
  expect_matrix_near(pm.Bu, Bu, 1e-15, "analytic B_u");
  expect_matrix_near(pm.Bf, (Matrix(2, 1) << 0, 1).finished(), 0, "analytic B_f");
  expect_matrix_near(pm.C, (Matrix(1, 2) << 1, 0).finished(), 0, "analytic C");
}

TEST(PlantLinearization, DcMotorSmoothCoulombSlopeIsClosedForm) {
  // With omega_c > 0 the friction is T_c tanh(omega/omega_c): at omega = 0 the
  // linearization's A(1,1) is the analytic model's (which drops the friction)
  // minus T_c/(omega_c J) = 2e-3/(0.5 * 5e-5) = 80, exactly (tanh'(0) = 1);
  // at omega = 0.3 minus 80 sech^2(0.6). tanh is smooth at the scale
  // omega_c = 0.5 >> h ~ 6e-6: truncation (h/omega_c)^4 ~ 2e-20, rounding
  // ~ eps |f| / h ~ 1e-10 relative. 1e-7 relative to the slope.
  MotorParams q;
  q.omega_c = 0.5;
  const sim::PlantSpec s = builtin_with("dc_motor", {{"omega_c", q.omega_c}});
  const double slope = q.T_c / (q.omega_c * q.J);
  EXPECT_DOUBLE_EQ(slope, 80.0);
  const design::PlantModel pm = s.plant().design_model(s.values);
  for (const double omega : {0.0, 0.3}) {
    SCOPED_TRACE(omega);
    const double sech = 1 / std::cosh(omega / q.omega_c);
    const design::Linearization lin =
        sim::linearize_plant(s, (Vector(2) << 0, omega).finished(), Vector::Zero(1), Vector::Zero(1));
    const double expected = -slope * sech * sech;
    EXPECT_NEAR(lin.A(1, 1) - pm.A(1, 1), expected, 1e-7 * std::abs(expected));
    EXPECT_NEAR(lin.A(1, 1), -(q.b + q.k_t * q.k_e / q.R) / q.J + expected, 1e-7 * std::abs(expected));
    EXPECT_NEAR(lin.Bu(1, 0), pm.Bu(1, 0), 1e-7 * pm.Bu(1, 0));  // the friction does not touch B_u
    EXPECT_EQ(lin.A(0, 0), 0.0);
    EXPECT_NEAR(lin.A(0, 1), 1.0, 1e-7);
  }
}

TEST(PlantLinearization, IwpIdealActuatorIsEquation20) {
  // Table 2, written out: J = I_b + I_w + m_w l^2, M = m_b l_b + m_w l;
  // eq. (20) with the friction sign corrected: A = [[0, 1], [M g/J, -C_b/J]],
  // B_u = [0; -I_w/J]. The ideal actuator imposes omega' = u, so the 6-state
  // plant's (theta, theta') rows at theta = 0 are eq. (20) exactly up to
  // sin(theta) ~ theta, whose central-difference truncation after Richardson
  // is O(h^4) ~ 1e-21, and rounding ~ eps |A| (f(0) = 0). 1e-7 relative.
  const double m_b = 0.19, m_w = 0.04, l_b = 0.080, l = 0.081, C_b = 1.02e-3, I_b = 1.89e-3, I_w = 2.23e-4,
               g = 9.81;
  const double J = I_b + I_w + m_w * l * l, M = m_b * l_b + m_w * l;
  const Matrix A = (Matrix(2, 2) << 0, 1, M * g / J, -C_b / J).finished();
  const Matrix Bu = (Matrix(2, 1) << 0, -I_w / J).finished();

  const auto info = sim::find_plant("iwp");
  const sim::PlantSpec s = builtin_with("iwp", {{"actuator", choice_index(*info, "actuator", "ideal")}});
  const design::Linearization lin = sim::linearize_plant(s, Vector::Zero(6), Vector::Zero(1), Vector::Zero(1));
  expect_matrix_near(lin.A.topLeftCorner(2, 2), A, 1e-7, "A");
  expect_matrix_near(lin.Bu.topRows(2), Bu, 1e-7, "B_u");
  EXPECT_NEAR(lin.Bd(1, 0), 1 / J, 1e-7 / J);  // tau_d on the body
  // The body does not see the wheel's states with the ideal actuator.
  EXPECT_EQ(lin.A.topRightCorner(2, 4).cwiseAbs().maxCoeff(), 0.0);
  // omega' = u and omega_ref' = u: the wheel rows' B_u.
  EXPECT_NEAR(lin.Bu(2, 0), 1.0, 1e-7);
  EXPECT_NEAR(lin.Bu(3, 0), 1.0, 1e-7);

  const design::PlantModel paper = design::iwp_model();
  expect_matrix_near(paper.A, A, 1e-15, "iwp_model A");  // closed form vs closed form: roundoff
  expect_matrix_near(paper.Bu, Bu, 1e-15, "iwp_model B_u");
  const design::PlantModel pm = s.plant().design_model(s.values);
  expect_matrix_near(pm.A, A, 1e-15, "analytic A");
  expect_matrix_near(pm.Bu, Bu, 1e-15, "analytic B_u");
}

TEST(PlantLinearization, CaseStudyEquation16) {
  // f2 = (x1 + x2 + sin x1 + sin x2)/40 + d + b u: df2/dx_i = (1 + cos x_i)/40,
  // so at x = (pi/2, pi/2) (cos = 6e-17) the Jacobian is eq. (16)'s
  // A = [[0, 1], [1/40, 1/40]], B_u = [0; b] with b = b0 = 10, and at 0
  // [[0, 1], [1/20, 1/20]]. Truncation after Richardson O(h^4) ~ 1e-20;
  // rounding ~ 3 eps |f| / h ~ 1e-11 absolute at pi/2 (|f| ~ 0.13,
  // h ~ 9.5e-6), 4e-10 relative to 1/40. 1e-7 relative.
  const sim::PlantSpec s = builtin_with("case_study", {{"b", 10.0}});
  const Matrix eq16 = (Matrix(2, 2) << 0, 1, 1.0 / 40, 1.0 / 40).finished();
  const Matrix Bu = (Matrix(2, 1) << 0, 10).finished();
  const design::Linearization at_half_pi =
      sim::linearize_plant(s, Vector::Constant(2, kPi / 2), Vector::Zero(1), Vector::Zero(1));
  expect_matrix_near(at_half_pi.A, eq16, 1e-7, "A at (pi/2, pi/2)");
  expect_matrix_near(at_half_pi.Bu, Bu, 1e-7, "B_u at (pi/2, pi/2)");
  expect_matrix_near(at_half_pi.Bd, (Matrix(2, 1) << 0, 1).finished(), 1e-7, "B_d at (pi/2, pi/2)");
  // Not an equilibrium: f(x*) = (pi/2, (pi + 2)/40).
  EXPECT_NEAR(at_half_pi.f0(0), kPi / 2, 1e-15);
  EXPECT_NEAR(at_half_pi.f0(1), (kPi + 2) / 40, 1e-15);

  const design::Linearization at_zero = sim::linearize_plant(s, Vector::Zero(2), Vector::Zero(1), Vector::Zero(1));
  expect_matrix_near(at_zero.A, (Matrix(2, 2) << 0, 1, 1.0 / 20, 1.0 / 20).finished(), 1e-7, "A at 0");
  expect_matrix_near(at_zero.Bu, Bu, 1e-7, "B_u at 0");

  // The analytic model (b0 = 10) and design::case_study_model() are eq. (16).
  expect_matrix_near(s.plant().design_model(s.values).A, eq16, 0, "analytic A");
  expect_matrix_near(s.plant().design_model(s.values).Bu, Bu, 0, "analytic B_u");
  expect_matrix_near(design::case_study_model().A, eq16, 0, "case_study_model A");
}

// ---------------------------------------------------------------- dynamics

TEST(PlantDynamics, DcMotorMatchesItsEquationAtRandomPoints) {
  // J omega' = k_t (u - k_e omega)/R - b omega - T_c s(omega) + tau_d, written
  // out here; the same IEEE operations in a possibly different order: the
  // difference is a few ulp of the largest term, 1e-14 relative to the sum of
  // the terms' magnitudes (over J).
  std::mt19937 rng(20220611);
  std::uniform_real_distribution<double> xs(-5, 5), us(-12, 12), ds(-0.01, 0.01);
  for (const double omega_c : {0.0, 0.5}) {
    MotorParams q;
    q.omega_c = omega_c;
    const sim::PlantSpec s = builtin_with("dc_motor", {{"omega_c", omega_c}});
    for (int k = 0; k < 200; ++k) {
      const double theta = xs(rng), u = us(rng), d = ds(rng);
      const double omega = k == 0 ? 0.0 : xs(rng);  // sign(0) = 0 once
      const double fr =
          omega_c > 0 ? q.T_c * std::tanh(omega / omega_c) : (omega > 0 ? q.T_c : omega < 0 ? -q.T_c : 0.0);
      const double terms[] = {q.k_t * u / q.R, q.k_t * q.k_e * omega / q.R, q.b * omega, fr, d};
      const double ref = (terms[0] - terms[1] - terms[2] - terms[3] + terms[4]) / q.J;
      double mag = 0;
      for (double t : terms) mag += std::abs(t);
      const std::vector<double> dx = eval_f(s, {theta, omega}, {u}, {d});
      EXPECT_EQ(dx[0], omega);
      EXPECT_NEAR(dx[1], ref, 1e-14 * mag / q.J) << "omega_c = " << omega_c << ", omega = " << omega;
      double y = 0;
      const double x[2] = {theta, omega};
      s.plant().h(s.values, x, &y);
      EXPECT_EQ(y, theta);
    }
  }
}

// Classical RK4 of dx = f(t, x) from x over [0, T] in steps of h.
using Rhs = std::function<void(double, const std::vector<double>&, std::vector<double>&)>;
std::vector<double> rk4(const Rhs& f, std::vector<double> x, double T, double h,
                        const std::function<void(double, const std::vector<double>&)>& each = nullptr) {
  const std::size_t n = x.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n);
  const long steps = std::lround(T / h);
  for (long s = 0; s < steps; ++s) {
    const double t = s * h;
    f(t, x, k1);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    f(t + 0.5 * h, tmp, k2);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    f(t + 0.5 * h, tmp, k3);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + h * k3[i];
    f(t + h, tmp, k4);
    for (std::size_t i = 0; i < n; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (each) each(t + h, x);
  }
  return x;
}

TEST(PlantDynamics, DcMotorOpenLoopStepIsFirstOrder) {
  // T_c = 0, u = 6 V, tau_d = 0 from rest: omega' = -a omega + beta u with
  // a = (b + k_t k_e/R)/J = 25.2 1/s, beta = k_t/(R J) = 500, so
  //   omega(t) = w (1 - e^{-a t}),  theta(t) = w (t - (1 - e^{-a t})/a),  w = beta u / a.
  // info.f integrated by this file's RK4 at h = 1e-4 for 0.5 s (12.6 time
  // constants): RK4's global error for this linear mode is ~ t a (a h)^4 / 120
  // ~ 4e-12 relative, rounding over 5000 steps ~ 1e-12. 1e-9 relative.
  const MotorParams q;
  const sim::PlantSpec s = builtin_with("dc_motor", {{"T_c", 0.0}});
  const double u = 6, a = (q.b + q.k_t * q.k_e / q.R) / q.J, beta = q.k_t / (q.R * q.J), w = beta * u / a;
  const Rhs f = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    const double uu = u, dd = 0;
    s.plant().f(s.values, t, x.data(), &uu, &dd, dx.data());
  };
  double worst = 0;
  const std::vector<double> x = rk4(f, {0, 0}, 0.5, 1e-4, [&](double t, const std::vector<double>& xs) {
    const double om = w * (1 - std::exp(-a * t));
    worst = std::max(worst, std::abs(xs[1] - om) / w);
  });
  EXPECT_LT(worst, 1e-9);
  const double T = 0.5, theta = w * (T - (1 - std::exp(-a * T)) / a);
  EXPECT_NEAR(x[0], theta, 1e-9 * theta);
  EXPECT_NEAR(x[1], w * (1 - std::exp(-a * T)), 1e-9 * w);
}

// The cart-pendulum's accelerations from the mass matrix of the header
// comment, by an Eigen 2x2 LU solve:
//   [M+m, m l cos phi; m l cos phi, I + m l^2] [p''; phi'']
//     = [F + d - b p' + m l sin(phi) phi'^2;  m g l sin(phi) - c phi'].
Eigen::Vector2d cart_accelerations(const CartParams& q, const double (&x)[4], double F, double d) {
  const double s = std::sin(x[2]), c = std::cos(x[2]);
  Eigen::Matrix2d Mass;
  Mass << q.M + q.m, q.m * q.l * c, q.m * q.l * c, q.I + q.m * q.l * q.l;
  const Eigen::Vector2d rhs(F + d - q.b * x[1] + q.m * q.l * s * x[3] * x[3], q.m * q.g * q.l * s - q.c * x[3]);
  return Mass.partialPivLu().solve(rhs);
}

TEST(PlantDynamics, CartPendulumMatchesMassMatrixSolve) {
  // Cramer's rule (the plant) against a pivoted LU (here): both backward
  // stable, so they agree to ~ cond(Mass) eps |acc|; cond <= ~40 for these
  // parameters (det is smallest upright, 0.0132, against entries ~ 0.7).
  // 1e-12 relative to max(1, |acc|) leaves a factor > 100.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-2, 2), ang(-kPi, kPi), rate(-6, 6), force(-5, 5);
  for (const bool other : {false, true}) {
    CartParams q;
    std::vector<std::pair<std::string, double>> set;
    if (other) {
      q = {1.2, 0.35, 0.5, 0.01, 0.3, 0.02, 9.7};
      set = {{"M", q.M}, {"m", q.m}, {"l", q.l}, {"I", q.I}, {"b", q.b}, {"c", q.c}, {"g", q.g}};
    }
    const sim::PlantSpec s = builtin_with("cart_pendulum", set);
    for (int k = 0; k < 300; ++k) {
      const double x[4] = {pos(rng), rate(rng), ang(rng), rate(rng)};
      const double F = force(rng), d = force(rng);
      const Eigen::Vector2d acc = cart_accelerations(q, x, F, d);
      const std::vector<double> dx = eval_f(s, {x[0], x[1], x[2], x[3]}, {F}, {d});
      const double tol = 1e-12 * std::max(1.0, acc.cwiseAbs().maxCoeff());
      EXPECT_EQ(dx[0], x[1]);
      EXPECT_EQ(dx[2], x[3]);
      EXPECT_NEAR(dx[1], acc(0), tol) << "phi = " << x[2];
      EXPECT_NEAR(dx[3], acc(1), tol) << "phi = " << x[2];
      double y[2];
      s.plant().h(s.values, x, y);
      EXPECT_EQ(y[0], x[0]);
      EXPECT_EQ(y[1], x[2]);
    }
  }
}

TEST(PlantDynamics, CartPendulumConservesEnergyAndMomentumWithoutFriction) {
  // b = c = 0, F = d = 0: the Lagrangian of the header's equations conserves
  //   E = (M+m) p'^2/2 + m l cos(phi) p' phi' + (I + m l^2) phi'^2/2 + m g l cos(phi)
  // and, p being cyclic, the horizontal momentum P = (M+m) p' + m l cos(phi) phi'.
  // From phi = 0.3 rad (tipping, p' = 0.2 m/s) the pendulum falls through the
  // bottom and swings back (|phi'| up to 11 rad/s). This file's RK4 at
  // h = 1e-4 over 2 s: RK4 is not conservative, its drift is O(h^4), here
  // ~ (11 h)^4 ~ 1.5e-12 relative per unit time; observed 4e-14 of m g l
  // (0.59 J) and 2e-14 kg m/s, at the level of rounding. Tolerance 1e-10 of
  // m g l and of (M+m) * 1 m/s; a wrong sign or factor in f drifts at O(1).
  CartParams q;
  q.b = 0;
  q.c = 0;
  const sim::PlantSpec s = builtin_with("cart_pendulum", {{"b", 0.0}, {"c", 0.0}});
  const auto energy = [&](const std::vector<double>& x) {
    return 0.5 * (q.M + q.m) * x[1] * x[1] + q.m * q.l * std::cos(x[2]) * x[1] * x[3] +
           0.5 * (q.I + q.m * q.l * q.l) * x[3] * x[3] + q.m * q.g * q.l * std::cos(x[2]);
  };
  const auto momentum = [&](const std::vector<double>& x) {
    return (q.M + q.m) * x[1] + q.m * q.l * std::cos(x[2]) * x[3];
  };
  const Rhs f = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    const double u = 0, d = 0;
    s.plant().f(s.values, t, x.data(), &u, &d, dx.data());
  };
  const std::vector<double> x0 = {0, 0.2, 0.3, 0};
  const double E0 = energy(x0), P0 = momentum(x0);
  double dE = 0, dP = 0, max_rate = 0, max_phi = 0;
  rk4(f, x0, 2.0, 1e-4, [&](double, const std::vector<double>& x) {
    dE = std::max(dE, std::abs(energy(x) - E0));
    dP = std::max(dP, std::abs(momentum(x) - P0));
    max_rate = std::max(max_rate, std::abs(x[3]));
    max_phi = std::max(max_phi, std::abs(x[2]));
  });
  EXPECT_GT(max_phi, kPi);  // it did swing through the bottom: the whole nonlinear range was used
  EXPECT_LT(max_rate, 20.0);
  EXPECT_LT(dE, 1e-10 * q.m * q.g * q.l) << "E0 = " << E0;
  EXPECT_LT(dP, 1e-10 * (q.M + q.m)) << "P0 = " << P0;
}

// ---------------------------------------------------------------- closed loops

// Bounded and settled: the run returns (no SimError: every state stayed
// below divergence_bound), every output's error settles into the band of
// 2 % of its peak before `settle_by`, and the last sample is inside it.
void expect_settles(const sim::Result& r, double settle_by, const std::vector<double>& peak_bound,
                    const std::string& what) {
  const sim::Metrics& m = r.metrics;
  ASSERT_EQ(m["iae"].size(), peak_bound.size()) << what;
  for (std::size_t j = 0; j < peak_bound.size(); ++j) {
    SCOPED_TRACE(what + ", output " + std::to_string(j));
    EXPECT_TRUE(std::isfinite(m["iae"][j]));
    EXPECT_GT(m["iae"][j], 0.0);
    EXPECT_GT(m["peak_abs_e"][j], 0.0);
    EXPECT_LT(m["peak_abs_e"][j], peak_bound[j]);
    EXPECT_EQ(m["settled"][j], 1.0);
    EXPECT_LT(m["settling_time"][j], settle_by);
    EXPECT_NEAR(m["settle_band"][j], 0.02 * m["peak_abs_e"][j], 1e-12 * m["peak_abs_e"][j]);
    ASSERT_GE(r.trace.size(), 2u);
    EXPECT_LE(std::abs(r.trace.y_at(r.trace.size() - 1, j)), m["settle_band"][j]);
  }
}

design::Design motor_design(double g22, bool sampled) {
  // The analytic model A = [[0, 1], [0, -25.2]], B_u = [0; 500]. Q = diag(10,
  // 0.01), R = 1: the CARE in closed form gives K = [3.162, 0.1083], closed
  // loop s^2 + 79.4 s + 1581 (omega_n = 39.8 rad/s, zeta = 1.0). ESO
  // bandwidth 200 rad/s (3 poles; 0.2 rad per sample at Ts = 1 ms).
  const sim::PlantSpec p = sim::builtin_plant("dc_motor");
  design::DesignSpec s;
  s.plant = p.plant().design_model(p.values);
  s.Q = (Matrix(2, 2) << 10, 0, 0, 0.01).finished();
  s.R = Matrix::Constant(1, 1, 1);
  s.observer.bandwidth = 200;
  s.Gamma = (Matrix(2, 2) << 0, 0, 0, g22).finished();
  s.u_min = Vector::Constant(1, -24);
  s.u_max = Vector::Constant(1, 24);
  if (sampled) s.Ts = 1e-3;
  return design::design(s);
}

TEST(PlantClosedLoop, DcMotorRejectsALoadTorqueStep) {
  // Holding theta = 0 against a load torque step of 1e-2 N m at t = 0.2 s
  // (200 rad/s^2 on the shaft, 5x the Coulomb torque T_c = 2e-3 N m, which
  // is part of the total disturbance). The ESO (200 rad/s) estimates it
  // within a few 1/200 s; the peak of theta is about the linear estimate
  // d_acc / (omega_o omega_n) = 200 / (200 * 40) = 0.025 rad (observed
  // 0.024-0.027), bounded here by twice that, 0.05 rad.
  //  - Smooth friction (omega_c = 0.05 rad/s): the loop settles into 2 % of
  //    the peak by t = 1.5 s (observed 1.00-1.05 s) and is inside it at T.
  //  - The default ideal sign(omega): the loop converges until omega reaches
  //    0, where the friction jumps by 2 T_c whenever omega changes sign; the
  //    fixed-step RK4 then chatters on omega = 0 and theta hunts slowly
  //    (observed up to 3.4 % of the peak, decaying by t ~ 18 s). Bounded:
  //    |theta| <= 10 % of the peak over [1 s, T], no divergence.
  // Both in continuous and sampled (Ts = 1 ms) mode, Gamma_22 = 0 and 20.
  const design::Design d0 = motor_design(0, false);
  const double beta = 500 * 500 / 1.0, p12 = std::sqrt(10.0) / 500,
               p22 = (-25.2 + std::sqrt(25.2 * 25.2 + beta * (2 * p12 + 0.01))) / beta;
  EXPECT_NEAR(d0.lq.K(0, 0), 500 * p12, 1e-9 * 500 * p12);  // the closed form of motor_design's comment
  EXPECT_NEAR(d0.lq.K(0, 1), 500 * p22, 1e-9 * 500 * p22);

  sim::SimOptions o;
  o.T = 3;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::step(0.2, 1e-2)};
  o.record_every = 10;  // 1 ms
  for (const double omega_c : {0.05, 0.0}) {
    const sim::PlantSpec plant = builtin_with("dc_motor", {{"omega_c", omega_c}});
    for (const bool sampled : {false, true}) {
      o.mode = sampled ? sim::ControllerMode::sampled : sim::ControllerMode::continuous;
      std::vector<double> iae;
      for (const double g22 : {0.0, 20.0}) {
        const std::string what = std::string(sampled ? "sampled" : "continuous") + ", omega_c = " +
                                 std::to_string(omega_c) + ", Gamma22 = " + std::to_string(g22);
        const design::Design d = motor_design(g22, sampled);
        sim::Result r;
        ASSERT_NO_THROW(r = sim::simulate(plant, d, o)) << what;
        EXPECT_EQ(r.sampled, sampled) << what;
        if (omega_c > 0) {
          expect_settles(r, 1.5, {0.05}, what);
        } else {
          const double peak = r.metrics["peak_abs_e"][0];
          EXPECT_LT(peak, 0.05) << what;
          double late = 0;
          for (std::size_t k = 0; k < r.trace.size(); ++k)
            if (r.trace.t[k] >= 1.0) late = std::max(late, std::abs(r.trace.y_at(k, 0)));
          EXPECT_LE(late, 0.1 * peak) << what;
        }
        iae.push_back(r.metrics["iae"][0]);
        RecordProperty(std::string("iae_") + (sampled ? "sampled" : "continuous") + "_omega_c_" +
                           (omega_c > 0 ? "0.05" : "0") + "_g22_" + std::to_string(static_cast<int>(g22)),
                       std::to_string(r.metrics["iae"][0]));
      }
      EXPECT_NE(iae[0], iae[1]) << "Gamma must act";  // the direction depends on the plant
    }
  }
}

design::Design cart_design(double gamma, bool sampled) {
  // The analytic model at the upright rest, q = 2 extended states (B_f on the
  // p'' and phi'' channels) and r = 2 outputs, so n + q = 6 observer poles,
  // placed by the MIMO method (place.hpp): -40, -45, ..., -65 (distinct, well
  // above the LQ loop's -7 and -1.2 pairs); Q = diag(10, 1, 100, 1), R = 1;
  // Gamma = gamma I_4, |F| <= 20 N.
  const sim::PlantSpec p = sim::builtin_plant("cart_pendulum");
  design::DesignSpec s;
  s.plant = p.plant().design_model(p.values);
  s.Q = (Vector(4) << 10, 1, 100, 1).finished().asDiagonal();
  s.R = Matrix::Constant(1, 1, 1);
  design::ComplexVector poles(6);
  for (int i = 0; i < 6; ++i) poles(i) = -40.0 - 5.0 * i;
  s.observer.poles = poles;
  s.Gamma = gamma * Matrix::Identity(4, 4);
  s.u_min = Vector::Constant(1, -20);
  s.u_max = Vector::Constant(1, 20);
  if (sampled) s.Ts = 1e-3;
  return design::design(s);
}

TEST(PlantClosedLoop, CartPendulumRejectsAForcePulse) {
  // Balancing upright at the cart's origin against a 0.5 N push on the cart
  // for 0.5 <= t < 0.7 s (matched: it enters where F does, so the ESO's two
  // channels see B_u d and Pi cancels it). Bounded: |p| < 0.05 m and |phi| <
  // 0.05 rad (peaks observed 4-5e-3 m and 6e-3 rad; 0.05 rad keeps sin(phi)
  // within 0.04 % of phi, the design model's regime). Settled into 2 % of
  // each peak by t = 8 s: the slowest closed-loop pole of the linear design
  // is at Re = -1.23 1/s (Gamma = 0) or -0.99 1/s (Gamma = 5 I), so
  // ln(50) / 0.99 ~ 4 s after the pulse plus its transient (observed
  // 4.1 s and 5.5 s for p, 2.5-2.9 s for phi); inside the band at T = 10 s.
  const design::Design d0 = cart_design(0, false);
  EXPECT_EQ(d0.aug.A.rows(), 6);  // n + q = 4 + 2
  EXPECT_EQ(d0.L.cols(), 2);
  EXPECT_LT(d0.continuous.slowest_rate, -1.0);
  sim::SimOptions o;
  o.T = 10;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::pulse(0.5, 0.7, 0.5)};
  o.record_every = 1000;
  const sim::PlantSpec plant = sim::builtin_plant("cart_pendulum");
  for (const bool sampled : {false, true}) {
    o.mode = sampled ? sim::ControllerMode::sampled : sim::ControllerMode::continuous;
    std::vector<double> iae;
    for (const double gamma : {0.0, 5.0}) {
      const std::string what = std::string(sampled ? "sampled" : "continuous") + ", Gamma = " +
                               std::to_string(gamma) + " I";
      const design::Design d = cart_design(gamma, sampled);
      sim::Result r;
      ASSERT_NO_THROW(r = sim::simulate(plant, d, o)) << what;
      expect_settles(r, 8.0, {0.05, 0.05}, what);
      iae.push_back(r.metrics["iae"][1]);
      RecordProperty(std::string("iae_phi_") + (sampled ? "sampled" : "continuous") + "_gamma_" +
                         std::to_string(static_cast<int>(gamma)),
                     std::to_string(r.metrics["iae"][1]));
    }
    EXPECT_NE(iae[0], iae[1]) << "Gamma must act";
  }
}

// ---------------------------------------------------------------- errors

TEST(PlantRegistryErrors, ParameterOutOfRangeNamesParameterValueAndRange) {
  sim::PlantSpec s = sim::builtin_plant("dc_motor");
  EXPECT_THROW(s.values.set("J", -1e-5), std::invalid_argument);
  EXPECT_EQ(sim_test::what_of([&] { s.values.set("J", -1e-5); }),
            "parameter J = -1e-05 is out of range, expected (0, inf) (kg m^2)");
  EXPECT_THAT(sim_test::what_of([&] { s.values.set("J", 0); }), HasSubstr("parameter J = 0 is out of range, expected (0, inf)"));
  EXPECT_THAT(sim_test::what_of([&] { s.values.set("b", std::numeric_limits<double>::quiet_NaN()); }),
              AllOf(HasSubstr("parameter b = nan"), HasSubstr("[0, inf)"), HasSubstr("N m s/rad")));
  EXPECT_EQ(s.values["J"], 5e-5);  // a rejected value leaves the old one
  EXPECT_FALSE(s.values.given("J"));
  sim::PlantSpec iwp = sim::builtin_plant("iwp");
  EXPECT_THAT(sim_test::what_of([&] { iwp.values.set("actuator", 2); }),
              AllOf(HasSubstr("parameter actuator = 2"), HasSubstr("one of \"pi2_motor\", \"ideal\"")));
  sim::PlantSpec cs = sim::builtin_plant("case_study");  // unbounded and dimensionless: no unit in the message
  EXPECT_EQ(sim_test::what_of([&] { cs.values.set("b", INFINITY); }), "parameter b = inf is out of range, expected (-inf, inf)");
}

TEST(PlantRegistryErrors, UnknownParameterListsTheParameters) {
  sim::PlantSpec s = sim::builtin_plant("dc_motor");
  EXPECT_THROW(s.values.set("L", 1e-3), std::out_of_range);
  EXPECT_EQ(sim_test::what_of([&] { s.values.set("L", 1e-3); }),
            "unknown parameter \"L\"; the plant's parameters: J, b, k_t, k_e, R, T_c, omega_c");
  EXPECT_THAT(sim_test::what_of([&] { (void)s.values["inductance"]; }), HasSubstr("unknown parameter \"inductance\""));
  EXPECT_THAT(sim_test::what_of([&] { (void)s.plant().parameter("L"); }),
              AllOf(HasSubstr("plant \"dc_motor\" has no parameter \"L\""),
                    HasSubstr("its parameters: J, b, k_t, k_e, R, T_c, omega_c")));
}

TEST(PlantRegistryErrors, UnknownPlantListsTheNames) {
  EXPECT_THROW(sim::find_plant("pendulum"), std::invalid_argument);
  const std::string msg = sim_test::what_of([] { sim::find_plant("pendulum"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("unknown builtin plant \"pendulum\""), HasSubstr("\"cart_pendulum\""),
                         HasSubstr("\"case_study\""), HasSubstr("\"dc_motor\""), HasSubstr("\"iwp\""),
                         HasSubstr(sim::plant_names())));
  EXPECT_THAT(sim_test::what_of([] { sim::builtin_plant(""); }), HasSubstr("unknown builtin plant \"\""));
}

TEST(PlantRegistryErrors, DesignOfTheWrongSizeNamesBothSizes) {
  const design::Design motor = motor_design(0, false);  // n = 2, m = 1, r = 1
  sim::SimOptions o;
  o.T = 0.01;
  const sim::PlantSpec cart = sim::builtin_plant("cart_pendulum");
  EXPECT_THROW(sim::simulate(cart, motor, o), sim::SimError);
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate(cart, motor, o); }),
            "simulation: plant \"cart_pendulum\" runs under designs with n = 4, m = 1, r = 2; the design has "
            "n = 2, m = 1, r = 1");
  // The IWP's designs live on its 2 measured states, not its 6 states.
  const design::Design cartd = cart_design(0, false);
  EXPECT_THAT(sim_test::what_of([&] { sim::simulate(sim::builtin_plant("iwp"), cartd, o); }),
              HasSubstr("plant \"iwp\" runs under designs with n = 2, m = 1, r = 1; the design has n = 4, m = 1, "
                        "r = 2"));
  EXPECT_THAT(sim_test::what_of([] { sim::simulate(sim::PlantSpec(), design::Design(), sim::SimOptions()); }),
              HasSubstr("no plant given"));
}

TEST(PlantRegistryErrors, IwpPrepareRejectsBothTorqueConstantAndBandwidth) {
  sim::PlantSpec s = sim::builtin_plant("iwp");
  s.values.set("k_t", 4e-3);
  s.values.set("speed_bandwidth", 25);
  EXPECT_THAT(sim_test::what_of([&] { s.plant().prepare(s.values); }),
              HasSubstr("give either k_t or speed_bandwidth"));
}

}  // namespace

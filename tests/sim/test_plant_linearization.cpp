// The builtins' linearizations (sim/linearize_plant.hpp) against closed
// forms derived here, and against their analytic design models. Each test
// names its tolerance and why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "plant_registry_test_util.hpp"

namespace {

using namespace adrc;
using design::Matrix;
using design::Vector;
using sim_test::builtin_with;
using sim_test::CartParams;
using sim_test::choice_index;
using sim_test::kPi;
using sim_test::MotorParams;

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

// ---------------------------------------------------------------- linearization

// Closed form of the cart-pendulum's linearization at the upright rest, from
// the mass matrix of the header comment with cos(0) = 1, sin(phi) ~ phi and
// the phi_dot^2 term (zero derivative at phi_dot = 0) dropped:
//   [M+m  ml; ml  Jp] [p''; phi''] = [F + d - b p'; m g l phi - c phi'].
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

}  // namespace

// The inertia wheel pendulum plant (adrc/sim/plants/iwp.hpp, docs/iwp_model.md):
// linearization against the design model of eq. (20), equilibria, the unstable
// pole, the PI^2 speed loop of eq. (24) and its 30 rad/s bandwidth calibration.
// Each test names its tolerance and what it compares against.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>

#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/plant.hpp"
#include "adrc/sim/plants/iwp.hpp"

namespace {

using adrc::sim::IwpActuator;
using adrc::sim::IwpPlant;
using adrc::sim::IwpPlantParameters;

static_assert(adrc::sim::is_plant_v<IwpPlant>);
static_assert(IwpPlant::N == 6 && IwpPlant::NU == 1 && IwpPlant::NY == 1 && IwpPlant::ND == 1 &&
              IwpPlant::NM == 2);

constexpr unsigned N = IwpPlant::N;
constexpr double kEps = std::numeric_limits<double>::epsilon();
using MatN = Eigen::Matrix<double, N, N>;
using VecN = Eigen::Matrix<double, N, 1>;

IwpPlant make(IwpActuator a, bool locked = false) {
  IwpPlant P;
  P.p.actuator = a;
  P.p.body_locked = locked;
  return P;
}

VecN f(const IwpPlant& P, const VecN& x, double u, double d) {
  double xa[N], dx[N];
  for (unsigned i = 0; i < N; ++i) xa[i] = x(i);
  const double ua[1] = {u}, da[1] = {d};
  P(0.0, xa, ua, da, dx);
  VecN r;
  for (unsigned i = 0; i < N; ++i) r(i) = dx[i];
  return r;
}

struct Jacobian {
  MatN Ax;
  VecN Bu, Bd;
};

// Central differences, step h in every direction.
Jacobian linearize(const IwpPlant& P, const VecN& x0, double h) {
  Jacobian J;
  for (unsigned j = 0; j < N; ++j) {
    VecN e = VecN::Zero();
    e(j) = h;
    J.Ax.col(j) = (f(P, x0 + e, 0, 0) - f(P, x0 - e, 0, 0)) / (2 * h);
  }
  J.Bu = (f(P, x0, h, 0) - f(P, x0, -h, 0)) / (2 * h);
  J.Bd = (f(P, x0, 0, h) - f(P, x0, 0, -h)) / (2 * h);
  return J;
}

// Classical RK4 on the closed loop dx = F(x); F(x, dx) fills dx.
template <class F>
void rk4(F&& rhs, VecN& x, double h, long steps) {
  for (long k = 0; k < steps; ++k) {
    VecN k1, k2, k3, k4;
    rhs(x, k1);
    rhs(VecN(x + 0.5 * h * k1), k2);
    rhs(VecN(x + 0.5 * h * k2), k3);
    rhs(VecN(x + h * k3), k4);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
}

// Open loop with constant u and d.
auto constant_input(const IwpPlant& P, double u, double d = 0) {
  return [&P, u, d](const VecN& x, VecN& dx) { dx = f(P, x, u, d); };
}

TEST(IwpPlant, IdealActuatorLinearizationIsTheDesignModel) {
  // Eq. (20) with the friction sign corrected, from the design layer.
  const auto model = adrc::design::iwp_model();
  const IwpPlant P = make(IwpActuator::ideal);
  const double h = 1e-5;
  const Jacobian J = linearize(P, VecN::Zero(), h);
  // Tolerance from the step: the only nonlinearity is M g sin(theta)/J, whose
  // central difference errs by (M g/J) h^2/6 = 1.3e-9; the linear terms and
  // rounding (eps |f| / h with |f| ~ |A| h) are far below. Twice the bound.
  const double tol = 2 * model.A(1, 0) * h * h / 6;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(J.Ax(i, j), model.A(i, j), tol) << i << "," << j;
    EXPECT_NEAR(J.Bu(i), model.Bu(i, 0), 1e-12) << i;
  }
  // The paper's b = -I_w/J of eq. (23): -I_w/J in numpy, once; rounding only.
  EXPECT_NEAR(J.Bu(1), -0.09387734482874752, 1e-14);
  // The torque disturbance enters as the design model's w = tau_d / J (B_f = [0; 1]).
  EXPECT_NEAR(J.Bd(1), model.Bf(1, 0) / P.p.J(), 1e-9);
  EXPECT_NEAR(J.Bd(0), 0.0, 1e-12);
  // With the acceleration imposed, the wheel's speed does not act on the body.
  EXPECT_NEAR(J.Ax(1, 2), 0.0, 1e-12);
}

TEST(IwpPlant, MotorModelObeysBothEquationsOfMotion) {
  // The solved mass matrix, at arbitrary states: residuals of
  //   J theta'' + I_w omega' = M g sin(theta) - C_b theta' + tau_d
  //   I_w (theta'' + omega') = k_t i* - C_w omega
  // relative to the largest term, a few eps (one 2x2 solve).
  const IwpPlant P = make(IwpActuator::pi2_motor);
  const auto& q = P.p;
  const VecN states[] = {(VecN() << 0.3, -1.2, 40.0, 45.0, 0.2, -0.7).finished(),
                         (VecN() << -2.5, 4.0, -300.0, 0.0, -3.0, 10.0).finished()};
  for (const VecN& x : states) {
    const double tau_d = 0.05;
    const VecN dx = f(P, x, 7.0, tau_d);
    const double rhs1 = q.gravity_moment() * std::sin(x(0)) - q.C_b * x(1) + tau_d;
    const double lhs1 = q.J() * dx(1) + q.I_w * dx(2);
    const double Tm = q.k_t * (q.k_p * (x(3) - x(2)) + q.k_i * x(4) + q.k_ii * x(5));
    const double rhs2 = Tm - q.C_w * x(2);
    const double lhs2 = q.I_w * (dx(1) + dx(2));
    const double scale1 = q.J() * std::abs(dx(1)) + q.I_w * std::abs(dx(2)) + std::abs(rhs1);
    const double scale2 = std::abs(Tm) + q.C_w * std::abs(x(2));
    EXPECT_NEAR(lhs1, rhs1, 16 * kEps * scale1);
    EXPECT_NEAR(lhs2, rhs2, 16 * kEps * scale2);
    EXPECT_EQ(dx(0), x(1));
    EXPECT_EQ(dx(3), 7.0);  // omega_ref' = u
    EXPECT_EQ(dx(4), x(3) - x(2));
    EXPECT_EQ(dx(5), x(4));
    EXPECT_DOUBLE_EQ(P.motor_torque(0, {x(0), x(1), x(2), x(3), x(4), x(5)}, {7.0}, {tau_d}), Tm);
  }
}

TEST(IwpPlant, EliminatingTheMotorTorqueGivesTheDesignModel) {
  // With the PI^2 actuator the torque acts on both bodies; eliminating it (first
  // row + (I_w/J) second row, i.e. substituting omega' = u) must leave
  // theta'' = A21 theta + A22 theta' + B_u omega' of eq. (20), for every k_t.
  const auto model = adrc::design::iwp_model();
  const IwpPlant P = make(IwpActuator::pi2_motor);
  const double h = 1e-5;
  const Jacobian J = linearize(P, VecN::Zero(), h);
  const Eigen::Matrix<double, 1, N> row = J.Ax.row(1) + (P.p.I_w / P.p.J()) * J.Ax.row(2);
  // Same truncation bound as above (the sin term, now divided by J0 and
  // recombined), plus rounding of the motor terms: eps |A_motor| (|A(2,*)| <= 1e5).
  const double tol = 4 * model.A(1, 0) * h * h / 6 + 1e-9;
  EXPECT_NEAR(row(0), model.A(1, 0), tol);
  EXPECT_NEAR(row(1), model.A(1, 1), tol);
  for (unsigned j = 2; j < N; ++j) EXPECT_NEAR(row(j), 0.0, 1e-9) << j;
  // And -I_w/J is the coefficient of omega' itself: theta'' - B_u omega' has no omega' term.
  EXPECT_NEAR(model.Bu(1, 0), -P.p.I_w / P.p.J(), 1e-15);
}

TEST(IwpPlant, UprightAtRestAndSteadySpinAreEquilibria) {
  for (IwpActuator a : {IwpActuator::ideal, IwpActuator::pi2_motor})
    for (bool locked : {false, true}) {
      const IwpPlant P = make(a, locked);
      EXPECT_EQ(f(P, VecN::Zero(), 0, 0), VecN::Zero());  // exact: every term is 0
    }
  // A steadily spinning wheel: the motor supplies the wheel friction C_w omega
  // (through z1 = C_w omega / (k_t k_i)); the reaction on the body and the friction
  // torque cancel, so the upright body stays at rest. Tolerance: rounding of
  // the cancellation k_t i* - C_w omega, eps C_w omega / J0 ~ 1e-14.
  const IwpPlant P = make(IwpActuator::pi2_motor);
  const double w = 120.0;
  VecN x = VecN::Zero();
  x(2) = x(3) = w;
  x(4) = P.p.C_w * w / (P.p.k_t * P.p.k_i);
  const VecN dx = f(P, x, 0, 0);
  const double tol = 8 * kEps * P.p.C_w * w / P.p.J0() * (P.p.J() / P.p.I_w);
  for (unsigned i = 0; i < N; ++i) {
    if (i != 5) {
      EXPECT_NEAR(dx(i), 0.0, tol) << i;
    }
  }
  EXPECT_EQ(dx(5), x(4));  // z2 keeps integrating z1; z1 is what holds the torque
  // Ideal actuator: any wheel speed with u = 0.
  const IwpPlant Pi = make(IwpActuator::ideal);
  x = VecN::Zero();
  x(2) = x(3) = w;
  EXPECT_EQ(f(Pi, x, 0, 0), VecN::Zero());
}

// Growth rate theta'/theta after a short uncontrolled fall from theta(0) = th0.
double growth_rate(const IwpPlant& P, double th0, double T) {
  VecN x = VecN::Zero();
  x(0) = th0;
  const double h = 1e-4;
  rk4(constant_input(P, 0.0), x, h, std::lround(T / h));
  return x(1) / x(0);
}

TEST(IwpPlant, UncontrolledTiltGrowsAtTheUnstablePole) {
  // Independent value: the positive eigenvalue of iwp_model().A (8.5145 rad/s,
  // slightly below sqrt(A21) = 8.7266 because of the body friction).
  const auto model = adrc::design::iwp_model();
  const Eigen::Vector2cd ev = model.A.eigenvalues();
  const double lambda = std::max(ev(0).real(), ev(1).real());
  EXPECT_NEAR(lambda, 8.5145005932705, 1e-10);  // numpy.linalg.eigvals, once
  // Ideal actuator, u = 0: theta'' = (M g sin(theta) - C_b theta')/J. From
  // theta(0) = 1e-9 over 1.5 s: the stable mode (-8.94) is down by e^-26 and
  // theta reaches 1.8e-4, so sin(theta) - theta moves the rate by ~2e-8;
  // RK4 at h = 1e-4 is far more accurate. Tolerance 1e-7 relative.
  const double r = growth_rate(make(IwpActuator::ideal), 1e-9, 1.5);
  EXPECT_NEAR(r / lambda, 1.0, 1e-7);
  // With the PI^2 speed loop holding omega_ref = 0 the wheel is not perfectly
  // still, and the fall is slightly faster: the positive eigenvalue of the full
  // 6-state linearization is 8.53841544981808 (numpy, computed once with the
  // default k_t). The other modes decay (or are 0, -0.016 with tiny theta
  // weight); over 2 s from 1e-12 the residue is ~1e-7. Tolerance 1e-6 relative.
  const double r2 = growth_rate(make(IwpActuator::pi2_motor), 1e-12, 2.0);
  EXPECT_NEAR(r2 / 8.53841544981808, 1.0, 1e-6);
}

TEST(IwpPlant, SpeedLoopIsThePlantWithTheBodyLocked) {
  // The bandwidth is computed from iwp_speed_loop(); it must be the linearization
  // of the plant itself with the body locked: rows/cols [omega, z1, z2], input
  // omega_ref. The plant is linear there, so only rounding: eps |A| / h.
  const IwpPlant P = make(IwpActuator::pi2_motor, true);
  const auto s = adrc::sim::iwp_speed_loop(P.p);
  const double h = 1e-3;
  const Jacobian J = linearize(P, VecN::Zero(), h);
  const unsigned idx[3] = {2, 4, 5};
  const double tol = 64 * kEps * s.A.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(J.Ax(idx[i], idx[j]), s.A(i, j), tol) << i << "," << j;
    EXPECT_NEAR(J.Ax(idx[i], 3), s.B(i), tol) << i;
  }
  EXPECT_EQ(J.Ax.row(0).norm() + J.Ax.row(1).norm(), 0.0);  // the body does not move
}

// Closed form of T(j w) = k_t N(j w) / D(j w) with N(s) = k_p s^2 + k_i s + k_ii and
// D(s) = I_w s^3 + (C_w + k_t k_p) s^2 + k_t k_i s + k_t k_ii, in real arithmetic.
double closed_form_gain2(const IwpPlantParameters& q, double w) {
  const double k = q.k_t;
  const double nr = k * (q.k_ii - q.k_p * w * w), ni = k * q.k_i * w;
  const double dr = k * q.k_ii - (q.C_w + k * q.k_p) * w * w, di = k * q.k_i * w - q.I_w * w * w * w;
  return (nr * nr + ni * ni) / (dr * dr + di * di);
}

TEST(IwpPlant, SpeedLoopBandwidthIs30AfterCalibration) {
  const IwpPlantParameters defaults;
  const double kt = adrc::sim::iwp_calibrated_torque_constant(defaults);
  // Second path: scipy.optimize.brentq on |scipy.signal.freqresp(T)(j 30)| = 1/sqrt(2),
  // computed once: 0.004441607532451099. Both bisect to ~1e-15; 1e-9 relative.
  EXPECT_NEAR(kt / 0.004441607532451099, 1.0, 1e-9);
  // The struct's default is this constant (1e-12: its 16 printed digits).
  EXPECT_NEAR(defaults.k_t / kt, 1.0, 1e-12);

  IwpPlantParameters q = defaults;
  q.k_t = kt;
  const double bw = adrc::sim::iwp_speed_loop_bandwidth(q);
  EXPECT_NEAR(bw / 30.0, 1.0, 1e-6);  // the requirement
  EXPECT_NEAR(bw / 30.0, 1.0, 1e-12);  // what the bisections deliver
  // Third path, the closed form: |T(j 30)|^2 = 1/2. d|T|^2/dw ~ -0.03 per rad/s at
  // 30, so a 1e-12 relative bandwidth error is ~1e-12 in |T|^2; 1e-10.
  EXPECT_NEAR(closed_form_gain2(q, 30.0), 0.5, 1e-10);
  // The Eigen evaluation agrees with the closed form at other frequencies.
  const auto s = adrc::sim::iwp_speed_loop(q);
  for (double w : {0.01, 1.0, 17.0, 30.0, 100.0, 1e4})
    EXPECT_NEAR(std::norm(adrc::sim::iwp_speed_loop_response(s, w)) / closed_form_gain2(q, w), 1.0, 1e-12)
        << w;
  // 30 rad/s is the FIRST -3 dB crossing: |T| stays above 1/sqrt(2) below it
  // (it peaks at 1.00054 near 0.11 rad/s, the slow pole-zero doublet), and below it above.
  for (double w = 1e-3; w < 30.0 * (1 - 1e-6); w *= 1.001) ASSERT_GT(closed_form_gain2(q, w), 0.5) << w;
  for (double w = 30.0 * (1 + 1e-6); w < 1e5; w *= 1.001) ASSERT_LT(closed_form_gain2(q, w), 0.5) << w;

  // The calibration is computed, not looked up: other inertia, other target.
  IwpPlantParameters r = defaults;
  r.I_w *= 2;
  r.C_w *= 0.5;
  r.k_t = adrc::sim::iwp_calibrated_torque_constant(r, 20.0);
  EXPECT_NEAR(adrc::sim::iwp_speed_loop_bandwidth(r) / 20.0, 1.0, 1e-9);
  EXPECT_NEAR(closed_form_gain2(r, 20.0), 0.5, 1e-9);
  EXPECT_NEAR(adrc::sim::with_calibrated_motor(r, 20.0).k_t, r.k_t, 0.0);
}

TEST(IwpPlant, SpeedStepAndRampAreTrackedWithZeroSteadyStateError) {
  // Body locked, omega_ref stepped to 10 rad/s at t = 0 (u = 0). The loop
  // (plant without an integrator, PI^2 with two) is type 2, so the step and
  // ramp errors vanish; but k_ii is small and the slow closed-loop pole sits at
  // -0.0159 rad/s, nearly cancelled by the PI^2 zero at -0.0159: a 5e-4 tail
  // that takes minutes to go. Reference at 10 s: scipy.linalg.expm of the
  // speed loop, once: e(10) = -4.807436344318461e-04 per unit step.
  // RK4 at h = 1e-3 (|lambda h| <= 0.043): 1e-10 relative to the step.
  const IwpPlant P = make(IwpActuator::pi2_motor, true);
  VecN x = VecN::Zero();
  x(3) = 10.0;
  rk4(constant_input(P, 0.0), x, 1e-3, 10000);
  EXPECT_NEAR((x(3) - x(2)) / 10.0, -4.807436344318461e-04, 1e-10);
  // Then 790 s more at h = 0.025 (the fast modes have decayed; |lambda h| <= 1.1
  // keeps RK4 stable, and on the slow pole it is exact to 1e-14): the tail is
  // down by e^(-0.0159 790) = 3e-6, so |e| < 1e-8 relative to the step.
  // Zero steady-state error.
  rk4(constant_input(P, 0.0), x, 0.025, 31600);
  EXPECT_LT(std::abs(x(3) - x(2)) / 10.0, 1e-8);
  // The steady state holds the friction torque in z1: k_t k_i z1 + k_t k_ii z2 = C_w omega.
  EXPECT_NEAR(P.p.k_t * (P.p.k_i * x(4) + P.p.k_ii * x(5)), P.p.C_w * x(2), 1e-8 * P.p.C_w * 10);

  // Ramp: u = 1 rad/s^2 is what the ADRC commands (a constant wheel acceleration).
  // expm, once: omega_ref - omega = 3.014521196905662e-02 at 10 s.
  x = VecN::Zero();
  rk4(constant_input(P, 1.0), x, 1e-3, 10000);
  EXPECT_NEAR(x(3), 10.0, 1e-9);
  EXPECT_NEAR(x(3) - x(2), 3.014521196905662e-02, 1e-9);
  // The ramp error also goes to 0, on the same slow pole: e^(-0.0159 1190) = 6e-9.
  rk4(constant_input(P, 1.0), x, 0.025, 47600);
  EXPECT_LT(std::abs(x(3) - x(2)), 1e-8);
}

TEST(IwpPlant, Pi2IsEquation24InTheTimeDomain) {
  // Hold the speed error constant, e = omega_ref - omega = 2 rad/s, by commanding
  // u = omega' (the plant's own wheel acceleration; u does not enter omega' in the
  // PI^2 mode). Then z1 = e t, z2 = e t^2/2 and the controller output is
  //   i*(t) = k_p e + k_i e t + k_ii e t^2 / 2    (inverse Laplace of G_c(s) e/s).
  // RK4 integrates polynomials of degree <= 4 exactly, so only rounding remains:
  // 1e-12 relative over 2000 steps.
  const IwpPlant P = make(IwpActuator::pi2_motor, true);
  const double e = 2.0, h = 1e-3;
  VecN x = VecN::Zero();
  x(3) = e;
  auto closed = [&P](const VecN& s, VecN& dx) {
    const VecN d0 = f(P, s, 0.0, 0.0);
    dx = f(P, s, d0(2), 0.0);
  };
  const auto& q = P.p;
  for (int k = 1; k <= 4; ++k) {
    rk4(closed, x, h, 500);
    const double t = 0.5 * k;
    const double expected = q.k_p * e + q.k_i * e * t + q.k_ii * e * t * t / 2;
    EXPECT_NEAR(x(3) - x(2), e, 1e-12 * e);
    const double xa[N] = {x(0), x(1), x(2), x(3), x(4), x(5)};
    EXPECT_NEAR(P.current_command(xa) / expected, 1.0, 1e-12) << t;
  }
}

TEST(IwpPlant, ParametersAreValidated) {
  IwpPlantParameters q;
  EXPECT_NO_THROW(adrc::sim::validate(q));
  q.I_w = 0;
  EXPECT_THROW(adrc::sim::validate(q), std::invalid_argument);
  q = {};
  q.k_t = -1;
  EXPECT_THROW(adrc::sim::iwp_speed_loop(q), std::invalid_argument);
  q = {};
  q.k_ii = std::nan("");
  EXPECT_THROW(adrc::sim::iwp_calibrated_torque_constant(q), std::invalid_argument);
  // A non-asymptotically-stable speed loop has no bandwidth: no integral and no
  // friction leaves a pole at 0.
  q = {};
  q.C_w = 0;
  q.k_i = q.k_ii = 0;
  EXPECT_THROW(adrc::sim::iwp_speed_loop_bandwidth(q), std::domain_error);
}

TEST(IwpPlant, OutputAndMeasuredState) {
  const IwpPlant P;
  const double x[N] = {0.1, -0.2, 3, 4, 5, 6};
  double y[1], xm[2];
  P.output(x, y);
  P.measured_state(x, xm);
  EXPECT_EQ(y[0], 0.1);
  EXPECT_EQ(xm[0], 0.1);
  EXPECT_EQ(xm[1], -0.2);
  // Defaults are the paper's: Table 2 via IwpParameters, eq. (24) gains, PI^2 actuator.
  EXPECT_EQ(P.p.k_p, 1.797);
  EXPECT_EQ(P.p.k_i, 31.399);
  EXPECT_EQ(P.p.k_ii, 0.5);
  EXPECT_EQ(P.p.I_w, adrc::design::IwpParameters{}.I_w);
  EXPECT_EQ(P.p.actuator, IwpActuator::pi2_motor);
  EXPECT_FALSE(P.p.body_locked);
}

}  // namespace

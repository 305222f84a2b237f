#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "adrc/design/error.hpp"
#include "adrc/design/eso_c2d.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"

namespace {

using namespace adrc::design;
using adrc::core::EsoForm;

// A scalar "ESO" a, b, c = 1, gain l: closed forms for each discretization.
AugmentedModel scalar_model(double a, double b) {
  AugmentedModel m;
  m.A = Matrix::Constant(1, 1, a);
  m.Bu = Matrix::Constant(1, 1, b);
  m.C = Matrix::Constant(1, 1, 1.0);
  m.Bh = Matrix::Zero(1, 1);
  return m;
}

// Characteristic polynomial z^3 + c2 z^2 + c1 z + c0 of a 3x3 (Faddeev-LeVerrier):
// well conditioned where a triple eigenvalue is not (an eps perturbation moves
// a triple root by ~eps^(1/3)).
Eigen::Vector3d char_poly3(const Matrix& M) {
  const double t1 = M.trace(), t2 = (M * M).trace();
  return {-t1, 0.5 * (t1 * t1 - t2), -M.determinant()};
}

// (z - p)^3 = z^3 - 3p z^2 + 3p^2 z - p^3.
void expect_triple_root(const Matrix& M, double p) {
  const Eigen::Vector3d c = char_poly3(M);
  // Relative 1e-9: the entries of Phi - Ld C~ reach 6.4e4 (L3 Ts) and cancel to O(1).
  EXPECT_NEAR(c(0), -3 * p, 1e-9);
  EXPECT_NEAR(c(1), 3 * p * p, 1e-9);
  EXPECT_NEAR(c(2), -p * p * p, 1e-9);
}

Matrix observer_matrix(const DiscreteEso& e) { return e.Phi - e.Phi * e.M * e.Ct - e.Lp * e.Ct; }

TEST(EsoC2d, EulerIsForwardEuler) {
  const auto e = discretize_eso(scalar_model(-2, 3), Matrix::Constant(1, 1, 5), 0.1,
                                EsoDiscretization::euler, EsoForm::predictor);
  EXPECT_DOUBLE_EQ(e.Phi(0, 0), 1 - 0.2);
  EXPECT_DOUBLE_EQ(e.Gam(0, 0), 0.3);
  EXPECT_DOUBLE_EQ(e.Lp(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(e.M(0, 0), 0.0);
}

TEST(EsoC2d, ZohOfTheWholeObserverClosedForm) {
  // e' = (a - l) e + b u + l y under ZOH: Ao = exp((a-l)T),
  // [Gam, Ld] = (exp((a-l)T) - 1)/(a - l) [b, l]; Phi = Ao + Ld.
  const double a = -2, b = 3, l = 5, T = 0.1, s = a - l;
  const auto e = discretize_eso(scalar_model(a, b), Matrix::Constant(1, 1, l), T,
                                EsoDiscretization::zoh, EsoForm::predictor);
  const double Ao = std::exp(s * T), g = (Ao - 1) / s;
  EXPECT_NEAR(e.Gam(0, 0), g * b, 1e-14);
  EXPECT_NEAR(e.Lp(0, 0), g * l, 1e-14);
  EXPECT_NEAR(e.Phi(0, 0) - e.Lp(0, 0), Ao, 1e-14);
}

TEST(EsoC2d, MatchedPlacesTheMappedPoles) {
  // Observer poles of the case study at -400 map to exp(-0.4) at Ts = 1 ms.
  const AugmentedModel a = augment(case_study_model());
  const Matrix L = observer_gain(a, bandwidth_poles(400, 3));
  for (EsoForm form : {EsoForm::predictor, EsoForm::current}) {
    const auto e = discretize_eso(a, L, 1e-3, EsoDiscretization::matched, form);
    expect_triple_root(observer_matrix(e), std::exp(-0.4));
    EXPECT_EQ(discrete_observer_poles(e).size(), 3);
  }
}

TEST(EsoC2d, CurrentFormKeepsThePredictorsObserverPoles) {
  // M = Phi^{-1} Ld gives eig(Phi - Phi M C) = eig(Phi - Ld C). Euler at Ts:
  // eig = 1 + Ts * (-400) = 0.6, triple.
  const AugmentedModel a = augment(case_study_model());
  const Matrix L = observer_gain(a, bandwidth_poles(400, 3));
  const auto p = discretize_eso(a, L, 1e-3, EsoDiscretization::euler, EsoForm::predictor);
  const auto c = discretize_eso(a, L, 1e-3, EsoDiscretization::euler, EsoForm::current);
  EXPECT_TRUE(c.Lp.isZero());
  EXPECT_LT((c.Phi * c.M - p.Lp).norm(), 1e-9 * p.Lp.norm());
  for (const auto& e : {p, c}) expect_triple_root(observer_matrix(e), 0.6);
}

TEST(EsoC2d, RejectsBadTs) {
  const AugmentedModel a = augment(case_study_model());
  const Matrix L = Matrix::Ones(3, 1);
  EXPECT_THROW(discretize_eso(a, L, 0.0, EsoDiscretization::euler, EsoForm::predictor), DesignError);
  EXPECT_THROW(discretize_eso(a, L, -1e-3, EsoDiscretization::zoh, EsoForm::predictor), DesignError);
  EXPECT_THROW(discretize_eso(a, L, std::nan(""), EsoDiscretization::zoh, EsoForm::predictor), DesignError);
  EXPECT_THROW(discretize_eso(a, Matrix::Ones(2, 1), 1e-3, EsoDiscretization::zoh, EsoForm::predictor), DesignError);
}

}  // namespace

// The runtime core, fed the design's gains, against the design's own
// sampled closed-loop matrix: two separate derivations of the same loop (the
// core's step-by-step update, and the block matrix of closed_loop.cpp). A
// disagreement means one of them has the equations wrong.
#include <gtest/gtest.h>

#include "adrc/core/controller.hpp"
#include "adrc/design/c2d.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/design/to_gains.hpp"

namespace {

using namespace adrc::design;
using adrc::core::EsoForm;

struct Case {
  EsoDiscretization method;
  EsoForm form;
  bool measured;
};

class CoreVsDesign : public ::testing::TestWithParam<Case> {};

TEST_P(CoreVsDesign, TrajectoriesAgree) {
  const Case k = GetParam();
  DesignSpec s;
  s.plant = k.measured ? iwp_model() : case_study_model();
  s.Q = k.measured ? Matrix::Identity(2, 2) : (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, k.measured ? 30 : 100);
  if (k.measured)
    s.observer.gain = (Matrix(3, 1) << 60, 1100, 6000).finished();
  else
    s.observer.poles = bandwidth_poles(400, 3);
  s.Gamma = (Matrix(2, 2) << 1, 0, 1, 10).finished();
  s.gamma_acts_on = k.measured ? ActsOn::measured : ActsOn::estimate;
  s.Ts = 1e-3;
  s.discretization = k.method;
  s.form = k.form;
  const Design d = design(s);
  const auto gains = to_gains<double, 2, 1, 1, 1>(d);
  adrc::core::Controller<double, 2, 1, 1, 1> ctl(gains);

  const Discretized plant = c2d(s.plant.A, s.plant.Bu, *s.Ts, C2dMethod::zoh);
  const Matrix Acl = sampled_closed_loop_matrix(s.plant, *d.eso, d.F, d.G);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(5);
  Eigen::VectorXd x(2);  // initial plant error; e_hat(0) = 0
  x << 0.05, -0.1;
  z(0) = x(0);
  z(1) = x(1);
  double max_dev = 0, scale = 0;
  for (int k2 = 0; k2 < 500; ++k2) {
    const double y[1] = {x(0)};
    const double xm[2] = {x(0), x(1)};
    double u[1];
    const auto st = k.measured ? ctl.step(y, xm, u) : ctl.step(y, u);
    ASSERT_FALSE(adrc::core::is_fault(st));
    x = plant.Ad * x + plant.Bd * u[0];
    z = Acl * z;
    for (int i = 0; i < 2; ++i) max_dev = std::max(max_dev, std::abs(x(i) - z(i)));
    for (int i = 0; i < 3; ++i) max_dev = std::max(max_dev, std::abs(ctl.state()[i] - z(2 + i)));
    scale = std::max(scale, z.cwiseAbs().maxCoeff());
  }
  // Both paths do the same arithmetic in a different order: agreement to
  // ~1e3 ulps of the largest state over 500 steps.
  EXPECT_LT(max_dev, 1e-12 * std::max(scale, 1.0)) << "scale " << scale;
}

INSTANTIATE_TEST_SUITE_P(
    AllForms, CoreVsDesign,
    ::testing::Values(Case{EsoDiscretization::euler, EsoForm::predictor, false},
                      Case{EsoDiscretization::euler, EsoForm::current, false},
                      Case{EsoDiscretization::zoh, EsoForm::predictor, false},
                      Case{EsoDiscretization::matched, EsoForm::current, false},
                      Case{EsoDiscretization::euler, EsoForm::predictor, true},
                      Case{EsoDiscretization::matched, EsoForm::current, true}));

}  // namespace

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <algorithm>

#include "adrc/design/error.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"

namespace {

using namespace adrc::design;
using ::testing::HasSubstr;

TEST(Observer, CaseStudyGainMatchesTheClosedForm) {
  // det(sI - (A~ - L C~)) = s^3 + (l1 - a2) s^2 + (l2 - a1 - a2 l1) s + l3 for
  // A~ = [[0,1,0],[a1,a2,1],[0,0,0]], C~ = [1,0,0]. Matching (s + 400)^3:
  // l1 = 1200 + a2, l2 = 480000 + a1 + a2 l1, l3 = 64e6. The paper prints
  // [1200, 480030, 64e6]. Tolerance: relative 1e-9, Ackermann's formula on a
  // 3x3 with entries up to 64e6 loses about 7 digits of 16.
  const double a = 1.0 / 40;
  const double l1 = 1200 + a, l2 = 480000 + a + a * l1, l3 = 64e6;
  const Matrix L = observer_gain(augment(case_study_model()), bandwidth_poles(400, 3));
  ASSERT_EQ(L.rows(), 3);
  ASSERT_EQ(L.cols(), 1);
  EXPECT_NEAR(L(0, 0), l1, 1e-9 * l1);
  EXPECT_NEAR(L(1, 0), l2, 1e-9 * l2);
  EXPECT_NEAR(L(2, 0), l3, 1e-9 * l3);
}

TEST(Observer, BandwidthOnAnIntegratorChainIsGao2003) {
  // A = [[0,1],[0,0]] extended in channel 2: L = [3w, 3w^2, w^3] exactly.
  PlantModel p;
  p.A = (Matrix(2, 2) << 0, 1, 0, 0).finished();
  p.Bu = (Matrix(2, 1) << 0, 1).finished();
  p.Bf = (Matrix(2, 1) << 0, 1).finished();
  p.C = (Matrix(1, 2) << 1, 0).finished();
  const double w = 50;
  const Matrix L = observer_gain(augment(p), bandwidth_poles(w, 3));
  EXPECT_NEAR(L(0, 0), 3 * w, 1e-10 * 3 * w);
  EXPECT_NEAR(L(1, 0), 3 * w * w, 1e-10 * 3 * w * w);
  EXPECT_NEAR(L(2, 0), w * w * w, 1e-10 * w * w * w);
}

TEST(Observer, IwpPaperGainPolesAndTheMisprint) {
  // numpy.linalg.eigvals of A~ - L C~ for L = [60, 1100, 6000]:
  // -35.78227056, -12.32356178 +- 3.97625852j (computed once with numpy 1.24.2, g = 9.81).
  const AugmentedModel a = augment(iwp_model());
  const Matrix L = (Matrix(3, 1) << 60, 1100, 6000).finished();
  ComplexVector ev = observer_poles(a, L);
  std::sort(ev.data(), ev.data() + 3, [](auto x, auto y) { return x.real() < y.real() || (x.real() == y.real() && x.imag() < y.imag()); });
  EXPECT_NEAR(ev(0).real(), -35.78227056, 1e-7);
  EXPECT_NEAR(ev(1).real(), -12.32356178, 1e-7);
  EXPECT_NEAR(std::abs(ev(1).imag()), 3.97625852, 1e-7);
  // The printed 6 000 000 gives a pair at 70.84 +- 157.06j: not Hurwitz.
  const Matrix Lbad = (Matrix(3, 1) << 60, 1100, 6e6).finished();
  EXPECT_GT(observer_poles(a, Lbad).real().maxCoeff(), 70.0);
}

TEST(Observer, RejectsUnstablePoles) {
  const AugmentedModel a = augment(case_study_model());
  ComplexVector p(3);
  p << -400, -400, 1.0;
  try {
    observer_gain(a, p);
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stable"));
    EXPECT_THAT(e.what(), HasSubstr("1]"));
  }
  EXPECT_THROW(observer_gain(a, bandwidth_poles(400, 2)), DesignError);  // wrong count
  EXPECT_THROW(bandwidth_poles(-1, 3), DesignError);
  EXPECT_THROW(bandwidth_poles(std::numeric_limits<double>::infinity(), 3), DesignError);
}

TEST(Observer, RejectsUnobservable) {
  // y = x2 of a double integrator: x1 never reaches y, (A~, C~) unobservable.
  PlantModel p;
  p.A = (Matrix(2, 2) << 0, 1, 0, 0).finished();
  p.Bu = (Matrix(2, 1) << 0, 1).finished();
  p.Bf = (Matrix(2, 1) << 0, 1).finished();
  p.C = (Matrix(1, 2) << 0, 1).finished();
  try {
    observer_gain(augment(p), bandwidth_poles(10, 3));
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("observable"));
    EXPECT_THAT(e.what(), HasSubstr("rank 2 < 3"));
  }
}

}  // namespace

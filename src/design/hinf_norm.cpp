// The H-infinity norm without SLICOT: the level-set iteration of N. A.
// Bruinsma & M. Steinbuch, "A fast algorithm to compute the H-infinity norm
// of a transfer function matrix", Systems & Control Letters 14(4), 1990
// (after S. Boyd & V. Balakrishnan, Systems & Control Letters 15, 1990).
// gamma is a singular value of G(jw) iff jw is an eigenvalue of
//   H(gamma) = [A - B R^{-1} D'C,   -gamma B R^{-1} B';
//               gamma C' S^{-1} C,  -A' + C'D R^{-1} B'],
// R = D'D - gamma^2 I, S = DD' - gamma^2 I (gamma > ||D||). From a lower
// bound gamma_lb (the seed, w = 0, w = infinity and the poles' frequencies),
// gamma = (1 + 2 tol) gamma_lb; the midpoints of consecutive imaginary
// eigenvalues bracket the frequencies where sigma_max(G) > gamma; the largest
// gain there is the next gamma_lb (quadratic convergence). No imaginary
// eigenvalue: the norm lies in [gamma_lb, gamma]. The peak is then polished
// by Brent's method. A discrete system is mapped by the bilinear transform
// z = (1 + s)/(1 - s), which keeps the norm (w_s = tan(theta/2)); its gains
// are evaluated on the original system.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "solvers_internal.hpp"

namespace adrc::design::detail {
namespace {

constexpr double kTol = 1e-10;       // relative gap of the level above the bound (AB13DD's TOL in norms.cpp)
constexpr double kAxisRtol = 1e-7;   // |Re| <= this * |lambda| counts as imaginary (a near-double pair splits by ~sqrt(eps))
constexpr int kMaxIterations = 30;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

PeakGain hinf_levelset(const StateSpace& sys, const PeakGain& seed) {
  const Eigen::Index n = sys.order(), m = sys.inputs(), p = sys.outputs();
  const bool discrete = sys.discrete();
  const double Ts = sys.Ts, pi = std::acos(-1.0);
  // The continuous system the iteration works on.
  Matrix A = sys.A, B = sys.B, C = sys.C, D = sys.D;
  if (discrete) {
    const Eigen::PartialPivLU<Matrix> lu(sys.A + Matrix::Identity(n, n));  // |eig| < 1: nonsingular
    const Matrix MiB = lu.solve(sys.B), CMi = sys.C * lu.inverse();
    A = lu.solve(sys.A - Matrix::Identity(n, n));
    B = std::sqrt(2.0) * MiB;
    C = std::sqrt(2.0) * CMi;
    D = sys.D - sys.C * MiB;
  }
  // Frequencies: w of the continuous variable <-> rad/s of sys.
  const auto to_sys = [&](double w) { return discrete ? (std::isinf(w) ? pi : 2 * std::atan(w)) / Ts : w; };
  const auto from_sys = [&](double w) {
    if (!discrete) return w;
    const double th = w * Ts;
    return th >= pi ? kInf : std::tan(th / 2);
  };
  const FrequencyResponse fr(sys);
  const auto gain = [&](double w) { return gain_at(fr, to_sys(w)); };  // w: continuous variable

  PeakGain best{-1, 0};  // frequency in the continuous variable
  const auto consider = [&](double w) {
    const double g = gain(w);
    if (g > best.value) best = {g, w};
  };
  if (std::isfinite(seed.value) && seed.value >= 0) best = {seed.value, from_sys(seed.frequency)};
  consider(0);
  consider(kInf);
  const ComplexVector lambda = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    consider(std::abs(lambda(i)));
    if (lambda(i).imag() != 0) consider(std::abs(lambda(i).imag()));
  }
  if (!(best.value > 0)) return {0, 0};

  const Matrix DtC = D.transpose() * C;
  for (int it = 0; it < kMaxIterations; ++it) {
    const double g = (1 + 2 * kTol) * best.value, g2 = g * g;
    const Matrix R = D.transpose() * D - g2 * Matrix::Identity(m, m);
    const Matrix S = D * D.transpose() - g2 * Matrix::Identity(p, p);
    const Eigen::PartialPivLU<Matrix> rlu(R), slu(S);
    const Matrix RiDtC = rlu.solve(DtC), RiBt = rlu.solve(B.transpose());
    Matrix H(2 * n, 2 * n);
    H.topLeftCorner(n, n) = A - B * RiDtC;
    H.topRightCorner(n, n) = -g * B * RiBt;
    H.bottomLeftCorner(n, n) = g * C.transpose() * slu.solve(C);
    H.bottomRightCorner(n, n) = -A.transpose() + DtC.transpose() * RiBt;
    const Eigen::EigenSolver<Matrix> eig(H, false);
    if (eig.info() != Eigen::Success) break;
    std::vector<double> w;
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
      const std::complex<double> z = eig.eigenvalues()(i);
      if (std::abs(z.real()) <= kAxisRtol * std::abs(z) && z.imag() >= 0) w.push_back(z.imag());
    }
    if (w.empty()) break;  // no crossing: the norm is in [best, g]
    std::sort(w.begin(), w.end());
    const double before = best.value;
    if (w.size() == 1) consider(w[0]);
    for (std::size_t k = 0; k + 1 < w.size(); ++k) consider(0.5 * (w[k] + w[k + 1]));
    if (!(best.value > before)) break;  // rounding: crossings that no longer raise the bound
  }
  // Polish the peak (the bound is a sampled value; the gain is flat there).
  if (best.frequency > 0 && std::isfinite(best.frequency)) {
    std::uintmax_t iters = 100;
    const double w0 = best.frequency;
    const auto r = boost::math::tools::brent_find_minima([&](double w) { return -gain(w); }, 0.99 * w0, 1.01 * w0,
                                                         52, iters);
    if (-r.second > best.value) best = {-r.second, r.first};
  }
  return {best.value, to_sys(best.frequency)};
}

}  // namespace adrc::design::detail

// System norms (norms.hpp).
#include "adrc/design/norms.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cstdint>
#include <functional>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/design/margins.hpp"
#include "adrc/design/portable.hpp"
#include "solvers_internal.hpp"
#if ADRC_WITH_SLICOT
#include "slicot.hpp"
#endif

// The H-infinity kernel is AB13DD with SLICOT, else the level-set iteration
// of hinf_norm.cpp; the H2 norm's gramian comes from SB03MD or from
// Bartels-Stewart in Eigen (lyapunov.cpp). portable.hpp's hinfnorm and
// h2norm always use the Eigen ones; seeding and bounds are shared.
namespace adrc::design {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

namespace detail {

double gain_at(const FrequencyResponse& fr, double w) {
  if (std::isinf(w)) return Eigen::JacobiSVD<Matrix>(fr.system().D).singularValues()(0);
  if (fr.system().inputs() == 1 && fr.system().outputs() == 1) {
    const std::complex<double> g = fr.scalar(w);
    return std::isfinite(g.real()) && std::isfinite(g.imag()) ? std::abs(g) : kInf;
  }
  return max_singular_value(fr(w));
}

}  // namespace detail

namespace {

using PeakKernel = PeakGain (*)(const StateSpace& sys, const PeakGain& seed);

#if ADRC_WITH_SLICOT
using fortran::Int;

// A frequency from AB13DD: rad/s for a continuous system, rad/sample for a
// discrete one (converted to rad/s).
double decode(const double v[2], double Ts) {
  if (v[1] == 0) return kInf;
  const double w = v[0] / v[1];
  return Ts > 0 ? w / Ts : w;
}

// AB13DD on a validated, stable sys with n, m, p > 0, from FPEAK = the seed.
PeakGain ab13dd(const StateSpace& sys, const PeakGain& seed) {
  const Int n = static_cast<Int>(sys.order()), m = static_cast<Int>(sys.inputs()),
            p = static_cast<Int>(sys.outputs());
  const Int mn = std::min(p, m), lda = std::max<Int>(1, n), ldc = std::max<Int>(1, p), lde = 1;
  const Int upper = 15 * n * n + p * p + m * m + (6 * n + 3) * (p + m) + 4 * p * m + n * m + 22 * n + 7 * mn;
  const Int discrete_branch = n * (n + p + m) + 6 * n + (2 * n + p + m) * (2 * n + p + m) +
                              std::max(2 * (n + p + m), 8 * n * n + 16 * n) + 6 * mn + p * m;
  const Int ldwork = std::max<Int>(1, std::max(upper, discrete_branch)) + 64;
  const Int lcwork = std::max<Int>(1, (n + m) * (n + p) + 2 * mn + std::max(p, m)) + 64;
  const Matrix A = sys.A, B = sys.B, C = sys.C, D = sys.D;
  std::vector<Int> iwork(static_cast<std::size_t>(n) + 1);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<std::complex<double>> cwork(static_cast<std::size_t>(lcwork));
  double fpeak[2] = {std::isinf(seed.frequency) ? 1.0 : seed.frequency * (sys.discrete() ? sys.Ts : 1.0),
                     std::isinf(seed.frequency) ? 0.0 : 1.0};
  double gpeak[2] = {0, 1}, e = 0;
  const double tol = 1e-10;
  Int info = 0;
  const char dico = sys.discrete() ? 'D' : 'C';
  ab13dd_(&dico, "I", "S", "D", &n, &m, &p, fpeak, A.data(), &lda, &e, &lde, B.data(), &lda, C.data(), &ldc,
          D.data(), &ldc, gpeak, &tol, iwork.data(), dwork.data(), &ldwork, cwork.data(), &lcwork, &info, 1, 1,
          1, 1);
  if (info == 4) return seed;  // AB13DD's iteration did not converge: the grid's refined peak
  if (info != 0) throw DesignError("hinfnorm: SLICOT AB13DD failed, INFO = " + std::to_string(info));
  return {gpeak[1] == 0 ? kInf : gpeak[0] / gpeak[1], decode(fpeak, sys.Ts)};
}
constexpr PeakKernel kPeakKernel = &ab13dd;
const detail::LyapunovKernel& kLyapunov = detail::kLyapunovSlicot;
#else
constexpr PeakKernel kPeakKernel = &detail::hinf_levelset;
const detail::LyapunovKernel& kLyapunov = detail::kLyapunovEigen;
#endif

// The kernel can stall at a local peak or at the lower bound ||D|| (as other
// BBBS implementations have been seen to). So a known point of the response
// seeds it and bounds its answer from below.
PeakGain hinfnorm_with(PeakKernel kernel, const StateSpace& sys, const PeakGain& seed, const ComplexVector& poles) {
  validate(sys);
  if (!is_stable(poles, sys.discrete())) return {kInf, std::numeric_limits<double>::quiet_NaN()};
  if (sys.inputs() == 0 || sys.outputs() == 0) return {0, 0};
  if (sys.order() == 0) return {Eigen::JacobiSVD<Matrix>(sys.D).singularValues()(0), 0};
  const PeakGain k = kernel(sys, seed);
  return k.value >= seed.value ? k : seed;
}

// The seed: the peak on the pole-shaped grid of margins.hpp refined by
// Brent's method, and w -> infinity for a continuous system.
PeakGain hinfnorm_seeded(PeakKernel kernel, const StateSpace& sys) {
  validate(sys);
  const ComplexVector p = poles(sys);
  if (!is_stable(p, sys.discrete())) return {kInf, std::numeric_limits<double>::quiet_NaN()};
  if (sys.inputs() == 0 || sys.outputs() == 0) return {0, 0};
  if (sys.order() == 0) return {Eigen::JacobiSVD<Matrix>(sys.D).singularValues()(0), 0};
  const FrequencyResponse fr(sys);
  const std::vector<double> grid = frequency_grid(frequency_features(sys, p), sys.Ts);
  std::vector<double> values(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) values[k] = detail::gain_at(fr, grid[k]);
  PeakGain seed = grid_peak([&](double w) { return detail::gain_at(fr, w); }, grid, values);
  if (!sys.discrete() && detail::gain_at(fr, kInf) > seed.value) seed = {detail::gain_at(fr, kInf), kInf};
  return hinfnorm_with(kernel, sys, seed, p);
}

// H2 from the observability gramian, A' W + W A + C'C = 0 (continuous) or
// A' W A - W + C'C = 0 (discrete), by Bartels-Stewart (SB03MD, or Eigen):
// ||G||_2^2 = trace(B' W B) (+ trace(D'D) discrete). (SLICOT's own AB13BD
// hands SB03OU one workspace as two arrays with different leading
// dimensions, an overlapping copy that AddressSanitizer reports.)
double h2norm_with(const detail::LyapunovKernel& lyap, const StateSpace& sys) {
  validate(sys);
  if (!is_stable(sys)) return kInf;
  if (!sys.discrete() && sys.D.cwiseAbs().maxCoeff() > 0) return kInf;
  if (sys.inputs() == 0 || sys.outputs() == 0) return 0;
  const double dd = sys.discrete() ? sys.D.squaredNorm() : 0.0;
  if (sys.order() == 0) return std::sqrt(dd);
  Matrix A = sys.A, W = -(sys.C.transpose() * sys.C);
  if (const int info = lyap.solve(sys.discrete(), A, W); info != 0)
    throw DesignError(std::string("h2norm: the gramian's ") + (sys.discrete() ? "Stein" : "Lyapunov") +
                      " equation failed (" + lyap.name + ", INFO = " + std::to_string(info) + ")");
  // W is positive semidefinite; its trace form can round to a tiny negative.
  const double t = (sys.B.transpose() * (0.5 * (W + W.transpose())) * sys.B).trace() + dd;
  return std::sqrt(std::max(t, 0.0));
}

}  // namespace

double max_singular_value(const ComplexMatrix& G) {
  if (G.size() == 0) return 0;
  if (!G.allFinite()) return kInf;
  if (G.size() == 1) return std::abs(G(0, 0));
  return Eigen::JacobiSVD<ComplexMatrix>(G).singularValues()(0);
}

PeakGain grid_peak(const std::function<double(double)>& gain, const std::vector<double>& grid,
                   const std::vector<double>& values) {
  PeakGain best{gain(0.0), 0.0};
  std::size_t kbest = 0;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (values[k] > best.value) best = {values[k], grid[k]}, kbest = k;
  if (best.frequency > 0 && kbest + 1 < grid.size()) {
    std::uintmax_t iters = 100;
    const double lo = kbest > 0 ? grid[kbest - 1] : 0.0;
    const auto r =
        boost::math::tools::brent_find_minima([&](double w) { return -gain(w); }, lo, grid[kbest + 1], 52, iters);
    if (-r.second > best.value) best = {-r.second, r.first};
  }
  return best;
}

PeakGain hinfnorm(const StateSpace& sys) { return hinfnorm_seeded(kPeakKernel, sys); }

PeakGain hinfnorm(const StateSpace& sys, const PeakGain& seed) {
  validate(sys);
  return hinfnorm_with(kPeakKernel, sys, seed, poles(sys));
}

PeakGain hinfnorm(const StateSpace& sys, const PeakGain& seed, const ComplexVector& poles) {
  return hinfnorm_with(kPeakKernel, sys, seed, poles);
}

double h2norm(const StateSpace& sys) { return h2norm_with(kLyapunov, sys); }

namespace portable {

PeakGain hinfnorm(const StateSpace& sys) { return hinfnorm_seeded(&detail::hinf_levelset, sys); }

PeakGain hinfnorm(const StateSpace& sys, const PeakGain& seed) {
  validate(sys);
  return hinfnorm_with(&detail::hinf_levelset, sys, seed, poles(sys));
}

double h2norm(const StateSpace& sys) { return h2norm_with(detail::kLyapunovEigen, sys); }

}  // namespace portable
}  // namespace adrc::design

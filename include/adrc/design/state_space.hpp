// A linear system in state space, continuous (Ts = 0) or discrete (Ts > 0),
//   x' = A x + B u  (or x+ = A x + B u),   y = C x + D u,
// as python-control's StateSpace and MATLAB's ss. The loop analysis
// (loop_analysis.hpp) builds the paper's closed loop of eqs. (1), (4), (7)
// as one of these and takes sub-blocks of it.
#pragma once

#include <Eigen/LU>
#include <complex>
#include <vector>

#include "adrc/design/types.hpp"

namespace adrc::design {

using ComplexMatrix = Eigen::MatrixXcd;

struct StateSpace {
  Matrix A, B, C, D;
  double Ts = 0;  // 0: continuous; > 0: discrete with this sample time [s]

  Eigen::Index order() const { return A.rows(); }
  Eigen::Index inputs() const { return D.cols(); }
  Eigen::Index outputs() const { return D.rows(); }
  bool discrete() const { return Ts > 0; }
};

// Checks the shapes (A square, B n x m, C p x n, D p x m) and that every
// entry is finite; throws DesignError naming the matrix otherwise.
void validate(const StateSpace& sys);

// Outputs `rows` and inputs `cols` of sys (indices into y and u).
StateSpace subsystem(const StateSpace& sys, const std::vector<Eigen::Index>& rows,
                     const std::vector<Eigen::Index>& cols);
// I - sys, for a square sys (T = I - S from S).
StateSpace complement(const StateSpace& sys);
// sys + c I, for a square sys (S - I/2 for the disk margin).
StateSpace shifted(const StateSpace& sys, double c);

// Poles: eig(A). Stable: all Re < -1e-10 max(1, |p|) (continuous) or all
// |z| < 1 - 1e-10 (discrete): a pole closer to the boundary is a computed
// integrator, marginal.
ComplexVector poles(const StateSpace& sys);
bool is_stable(const StateSpace& sys);
// The same test on poles already computed.
bool is_stable(const ComplexVector& poles, bool discrete);
// The s-plane equivalent of a pole: itself (continuous) or ln(z)/Ts.
std::complex<double> s_equivalent(std::complex<double> pole, double Ts);
// The s-plane equivalents of the poles that shape the frequency response, for
// a frequency grid: a numerically zero one (|s| <= 1e3 eps ||A||, e.g. an
// integrator computed as 2e-10) is left out, or the grid would reach down
// to 1e-12 rad/s for nothing.
std::vector<std::complex<double>> frequency_features(const StateSpace& sys);
// The same from sys's poles, already computed.
std::vector<std::complex<double>> frequency_features(const StateSpace& sys, const ComplexVector& poles);

// The frequency response G(jw) (continuous) or G(e^{jwTs}) (discrete) at
// w [rad/s], as MATLAB's freqresp: an LU solve of (sI - A) X = B with partial
// pivoting (by |Re| + |Im|, as LAPACK's zgetf2) on the matrix as given, in
// plain loops: for the loop's n ~ 5, Eigen's blocked kernels cost several
// times the arithmetic. (A Hessenberg reduction first would cost
// O(n^2) per frequency instead of O(n^3), but its orthogonal similarity
// spreads an error ~eps ||A|| over every entry: on the case study's loop,
// whose entries run from 1/40 to 6.4e7 and whose controller has an exact
// integrator, that was 5e-7 relative below 1 rad/s.) At a pole the entries
// are infinite. An object holds its own workspace: use one per thread (the
// analysis builds its own; nothing shares them).
class FrequencyResponse {
 public:
  explicit FrequencyResponse(const StateSpace& sys);
  ComplexMatrix operator()(double w) const;
  // The same into G, which allocates only the first time (G takes D's size).
  void evaluate(double w, ComplexMatrix& G) const;
  // G(w) of a 1 x 1 system, without allocating (throws DesignError otherwise).
  std::complex<double> scalar(double w) const;
  // The complex variable at w: jw, or e^{jwTs}.
  std::complex<double> variable(double w) const;
  const StateSpace& system() const { return sys_; }

 private:
  template <class Out>
  void eval(double w, Out& G) const;  // G += C (sI - A)^{-1} B

  StateSpace sys_;
  ComplexMatrix Ac_, Bc_, Cc_, Dc_;
  // The solve's workspace, sized once: no heap per frequency.
  mutable ComplexMatrix M_, X_;
  mutable ComplexVector inv_pivot_;
};

}  // namespace adrc::design

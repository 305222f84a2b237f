// A linear system in state space, continuous (Ts = 0) or discrete (Ts > 0),
//   x' = A x + B u  (or x+ = A x + B u),   y = C x + D u,
// as python-control's StateSpace and MATLAB's ss. The loop analysis
// (loop_analysis.hpp) builds the paper's closed loop of eqs. (1), (4), (7)
// as one of these and takes sub-blocks of it.
#pragma once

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

// Poles: eig(A). Stable: all Re < 0 (continuous) or all |z| < 1 (discrete).
ComplexVector poles(const StateSpace& sys);
bool is_stable(const StateSpace& sys);
// The s-plane equivalent of a pole: itself (continuous) or ln(z)/Ts.
std::complex<double> s_equivalent(std::complex<double> pole, double Ts);

// The frequency response G(jw) (continuous) or G(e^{jwTs}) (discrete) at
// w [rad/s], as MATLAB's freqresp. A is reduced to Hessenberg form once,
// A = Q H Q', so each frequency costs O(n^2 (m + p)): G = (C Q)(sI - H)^{-1}(Q'B) + D.
// At a pole the entries are infinite.
class FrequencyResponse {
 public:
  explicit FrequencyResponse(const StateSpace& sys);
  ComplexMatrix operator()(double w) const;
  // The complex variable at w: jw, or e^{jwTs}.
  std::complex<double> variable(double w) const;
  const StateSpace& system() const { return sys_; }

 private:
  StateSpace sys_;
  Matrix H_;    // Hessenberg form of A
  Matrix QtB_;  // Q'B
  Matrix CQ_;   // C Q
};

}  // namespace adrc::design

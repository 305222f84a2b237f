// The plain gains struct the design layer produces and the runtime core
// consumes: matrices as arrays, nothing from Eigen, aggregate-initializable
// from a generated C header.
//
// Dimensions: NX plant states (n), NQ extended states (the columns of B_f,
// eq. 3 reduced form), NU inputs (m), NY outputs (r); the ESO has NE = NX + NQ
// states. The discrete ESO of eq. (4) is written in one template that covers
// both forms (Franklin, Powell & Workman, Digital Control, sec. 8.2):
//
//   nu    = y - Ct e           innovation, y the measured output error y - C r
//   e_c   = e + M nu           current form; predictor: M = 0
//   u     = sat(-F e_c - G x)  eqs. (5)-(7) as one map; G acts on a measured
//                              state error x (eq. 23), zero if none
//   e+    = Phi e_c + Gam u + Lp nu   predictor: Lp; current: Lp = 0
#pragma once

namespace adrc {
namespace core {

enum class EsoForm : unsigned char { predictor = 0, current = 1 };

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
struct Gains {
  typedef T Scalar;
  static constexpr unsigned kNX = NX, kNQ = NQ, kNU = NU, kNY = NY, kNE = NX + NQ;

  EsoForm form;
  T Ts;                 // sample period [s], informational for the core
  T Phi[NX + NQ][NX + NQ];
  T Gam[NX + NQ][NU];
  T Lp[NX + NQ][NY];    // predictor-form injection gain
  T M[NX + NQ][NY];     // current-form correction gain
  T Ct[NY][NX + NQ];    // C~ = [C 0] of eq. (3)
  T F[NU][NX + NQ];     // feedback on the estimate, F = [K_LQ + Pi Gamma, Pi B_f]
  T G[NU][NX];          // feedback on a measured state error (Pi Gamma of eq. 23)
  bool use_measured_state;
  T u_min[NU], u_max[NU];  // input limits, per input
  T y_min[NY], y_max[NY];  // valid measurement range; outside it is a fault
  T x_min[NX], x_max[NX];  // valid range of the measured state error
};

}  // namespace core
}  // namespace adrc

// Bumpless transfer (issue 27): the correction of the ESO's extended state
// that makes the control law reproduce a given u, used by engage() (manual ->
// ADRC) and by a gain switch (Controller::switch_gains).
//
// The law is u = -F e_c - G x with F = [F_x, F_q], F_q = Pi B_f the block
// acting on the extended state (eq. 7: u_D = (B'B)^-1 B'(-Gamma e - e_{n+1})).
// With s = -F e_c - G x on the current estimate and u* the target, the
// extended estimate q is moved by the minimum-norm dq solving F_q dq = s - u*,
//   dq = F_q' (F_q F_q')^-1 (s - u*),
// so that -F (e_c + [0; dq]) - G x = u* in exact arithmetic: the mismatch
// u* - u(e) is taken as disturbance, which the ESO then corrects through its
// own error dynamics (no jump in u, only the observer's transient).
//
// Bound (NU = 1; for NU > 1, A0 and |u*| their maxima over the inputs, and
// the whole times cond_2(F_q F_q'): the solve couples the inputs). With eps the unit roundoff
// of T (half its machine epsilon), n = NE + NX and
//   A0 = sum_j |F_j| |e_j| + sum_j |G_j| |x_j|
// on the estimate e before the correction (e_c in the current form), the
// law's value on the corrected estimate differs from u* by at most
//   (2 n + 6) eps (3 A0 + 2 |u*|):
// each of the two sums of n products errs by at most n eps times its absolute
// sum (Higham, Accuracy and Stability, eq. 3.5, to first order), the residual,
// the division and the update of q add one rounding each, and after the
// correction the absolute sum is at most A0 + |F_q dq| <= 2 A0 + |u*|.
// Requires F_q F_q' nonsingular (F_q of full row rank) over the inputs it
// reaches; else no correction.
#pragma once

#include "adrc/core/scalar.hpp"
#include "adrc/core/unroll.hpp"

namespace adrc {
namespace core {
namespace detail {

template <typename T>
ADRC_CORE_INLINE T abs_value(T v) {
  return less(v, T(0)) ? -v : v;
}

// Solves A z = b in place (b becomes z) by Gaussian elimination with partial
// pivoting; false if a pivot is zero or a value non-finite. N is NU: tiny.
template <typename T, unsigned N>
inline bool solve_small(T (&A)[N][N], T (&b)[N]) {
  for (unsigned k = 0; k < N; ++k) {
    unsigned p = k;
    for (unsigned i = k + 1; i < N; ++i)
      if (less(abs_value(A[p][k]), abs_value(A[i][k]))) p = i;
    if (!is_finite(A[p][k]) || is_zero(A[p][k])) return false;
    if (p != k) {
      for (unsigned j = 0; j < N; ++j) {
        const T t = A[k][j];
        A[k][j] = A[p][j];
        A[p][j] = t;
      }
      const T t = b[k];
      b[k] = b[p];
      b[p] = t;
    }
    for (unsigned i = k + 1; i < N; ++i) {
      const T f = A[i][k] / A[k][k];
      for (unsigned j = k; j < N; ++j) A[i][j] -= f * A[k][j];
      b[i] -= f * b[k];
    }
  }
  for (unsigned k = N; k-- > 0;) {
    T s = b[k];
    for (unsigned j = k + 1; j < N; ++j) s -= A[k][j] * b[j];
    b[k] = s / A[k][k];
    if (!is_finite(b[k])) return false;
  }
  return true;
}

// Moves the extended part ec[NX..NE) so that -F ec - G x = u_target (see
// above). x is the measured state error or null. False (ec untouched) if F_q
// F_q' is singular or a value would be non-finite.
template <typename T, unsigned NX, unsigned NQ, unsigned NU>
inline bool absorb(const T (&F)[NU][NX + NQ], const T (&G)[NU][NX], T (&ec)[NX + NQ], const T* x,
                   const T* u_target) {
  constexpr unsigned NE = NX + NQ;
  T r[NU];        // s - u*, s the law's unsaturated value
  T W[NU][NU];    // F_q F_q'
  for (unsigned i = 0; i < NU; ++i) {
    T acc = T(0);
    for (unsigned j = 0; j < NE; ++j) acc += F[i][j] * ec[j];
    if (x != nullptr)
      for (unsigned j = 0; j < NX; ++j) acc += G[i][j] * x[j];
    r[i] = -acc - u_target[i];
    for (unsigned k = 0; k < NU; ++k) {
      T w = T(0);
      for (unsigned j = 0; j < NQ; ++j) w += F[i][NX + j] * F[k][NX + j];
      W[i][k] = w;
    }
  }
  // An input the extended state does not reach (a zero row of F_q, e.g. the
  // zero padding of a larger instantiation) must already match; it is left out.
  for (unsigned i = 0; i < NU; ++i)
    if (is_zero(W[i][i])) {
      if (!is_zero(r[i])) return false;
      W[i][i] = T(1);
    }
  if (!solve_small<T, NU>(W, r)) return false;
  T q[NQ];
  for (unsigned j = 0; j < NQ; ++j) {
    T d = T(0);
    for (unsigned i = 0; i < NU; ++i) d += F[i][NX + j] * r[i];
    q[j] = ec[NX + j] + d;
    if (!is_finite(q[j])) return false;
  }
  for (unsigned j = 0; j < NQ; ++j) ec[NX + j] = q[j];
  return true;
}

}  // namespace detail
}  // namespace core
}  // namespace adrc

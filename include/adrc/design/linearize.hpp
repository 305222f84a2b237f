// Numerical linearization of dx = f(x, u, d), y = h(x) at an operating point
// (x*, u*, d*): the Jacobians A = df/dx, B_u = df/du, B_d = df/dd, C = dh/dx,
// with an estimate of their error.
//
// Step rule, per variable z_j (a component of x, u or d):
//   h_j = c * max(1, |z_j|),  c = DBL_EPSILON^(1/3) ~ 6.06e-6,
// rounded so that z_j + h_j is exact (h_j = (z_j + h_j) - z_j). The central
// differences D(s) = (f(z + s e_j) - f(z - s e_j)) / (2 s) at s = h_j and
// h_j / 2 (each step taken as the exact difference of its evaluation points)
// are combined by one Richardson step, J = (4 D(h/2) - D(h)) / 3, whose
// truncation error is O(h^4). Per entry, the error is estimated as
//   |J - D(h/2)|                     (truncation of D(h/2), bounds J's)
//   + 3 eps max|f_i| / h_j           (rounding of the four values of f_i,
//                                     amplified by J's weights)
// and error_estimate is the largest over A, B_u, B_d and C. The first term
// alone would not bound the error: at this step the rounding term dominates
// for most smooth f.
//
// Cost: 4 (n + m + p) + 1 calls of f and 4 n + 1 of h.
#pragma once

#include <functional>

#include "adrc/design/types.hpp"

namespace adrc::design {

struct Linearization {
  Matrix A, Bu, Bd, C;        // n x n, n x m, n x p, r x n
  Vector f0;                  // f(x*, u*, d*); nonzero when the point is not an equilibrium
  double error_estimate = 0;  // the largest estimated absolute error of an entry of A, Bu, Bd, C
  double step_rule_c = 0;     // c of the step rule, DBL_EPSILON^(1/3)
};

// f(x, u, d, out): out = dx (size n); h(x, y): y (size r). Sizes m, p may be
// 0 (the pointers are then null or unused).
using VectorFunction = std::function<void(const double* x, const double* u, const double* d, double* out)>;
using OutputFunction = std::function<void(const double* x, double* y)>;

// Throws DesignError on an empty f or h, n = 0, r = 0, a non-finite operating
// point, or a non-finite (or unwritten) value of f or h at any evaluation
// point, naming the point and the Jacobian; an exception f or h throws
// propagates.
Linearization linearize(const VectorFunction& f, const OutputFunction& h, const Vector& x, const Vector& u,
                        const Vector& d, unsigned r);

}  // namespace adrc::design

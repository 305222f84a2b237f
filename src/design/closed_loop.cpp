#include "adrc/design/closed_loop.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "adrc/design/c2d.hpp"
#include "check.hpp"

namespace adrc::design {
namespace {

Matrix measured_gain(const Matrix& G, Eigen::Index m, Eigen::Index n) {
  return G.size() ? G : Matrix::Zero(m, n);
}

ComplexVector eig(const Matrix& M) { return Eigen::EigenSolver<Matrix>(M, false).eigenvalues(); }

}  // namespace

// x' = A x + B_u u,  e' = A~ e + B~u u + L (C x - C~ e),  u = -F e - G x.
Matrix closed_loop_matrix(const PlantModel& p, const AugmentedModel& a, const Matrix& L,
                          const Matrix& F, const Matrix& G) {
  const auto n = p.A.rows(), ne = a.A.rows();
  const Matrix Gx = measured_gain(G, F.rows(), n);
  Matrix Acl(n + ne, n + ne);
  Acl << p.A - p.Bu * Gx, -p.Bu * F, L * p.C - a.Bu * Gx, a.A - a.Bu * F - L * a.C;
  return Acl;
}

LoopPoles closed_loop_poles(const PlantModel& p, const AugmentedModel& a, const Matrix& L,
                            const Matrix& F, const Matrix& G) {
  LoopPoles out;
  out.poles = eig(closed_loop_matrix(p, a, L, F, G));
  out.slowest_rate = out.poles.real().maxCoeff();
  return out;
}

// Plant under ZOH; controller as in core/gains.hpp:
//   e_c = (I - M C~) e + M C x,  u = -F e_c - G x,  e+ = Phi e_c + Gam u + Lp (C x - C~ e).
Matrix sampled_closed_loop_matrix(const PlantModel& p, const DiscreteEso& e, const Matrix& F,
                                  const Matrix& G) {
  const auto n = p.A.rows(), ne = e.Phi.rows();
  const Discretized d = c2d(p.A, p.Bu, e.Ts, C2dMethod::zoh);
  const Matrix Gx = measured_gain(G, F.rows(), n);
  const Matrix Ec_e = Matrix::Identity(ne, ne) - e.M * e.Ct;  // e_c from e
  const Matrix Ec_x = e.M * p.C;                              // e_c from x
  const Matrix U_e = -F * Ec_e, U_x = -F * Ec_x - Gx;         // u from e, x
  Matrix Acl(n + ne, n + ne);
  Acl << d.Ad + d.Bd * U_x, d.Bd * U_e,
         e.Phi * Ec_x + e.Gam * U_x + e.Lp * p.C, e.Phi * Ec_e + e.Gam * U_e - e.Lp * e.Ct;
  return Acl;
}

LoopPoles sampled_closed_loop_poles(const PlantModel& p, const DiscreteEso& e, const Matrix& F,
                                    const Matrix& G) {
  LoopPoles out;
  out.poles = eig(sampled_closed_loop_matrix(p, e, F, G));
  out.spectral_radius = out.poles.cwiseAbs().maxCoeff();
  out.slowest_rate = std::log(out.spectral_radius) / e.Ts;
  return out;
}

}  // namespace adrc::design

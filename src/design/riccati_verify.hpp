// Internal: the verification every Riccati solution passes before it is
// returned (care.hpp), shared by the SLICOT solver (care.cpp) and the
// Eigen-only ones (care_sign.cpp, dare_sda.cpp): input checks, the relative
// residual, the symmetry check, Newton refinement (Kleinman / Hewer), the
// closed-loop stability check and, for an indefinite Q, the boundary test.
#pragma once

#include <string>

#include "adrc/design/care.hpp"
#include "adrc/design/types.hpp"
#include "solvers_internal.hpp"

namespace adrc::design::detail {

// What produced an X, for the messages: " (SB02OD rcond 1e-3)".
struct SolverTag {
  const char* text = "";
  double value = 0;
  std::string str() const;
};

class RiccatiVerifier {
 public:
  // Validates A, B, Q, R as care.hpp requires (any symmetric Q, R > 0);
  // throws DesignError prefixed by `who`. Keeps references to the inputs.
  RiccatiVerifier(const char* who, bool discrete, const Matrix& A, const Matrix& B, const Matrix& Q,
                  const Matrix& R);

  const char* who() const { return who_; }
  bool discrete() const { return discrete_; }

  // Relative residual (care.hpp) of a symmetric X; keeps its gain and
  // residual matrix. +inf if the DARE's R + B'XB is singular.
  double evaluate(const Matrix& X);
  // eig(A - B G) of the last evaluate() into poles(); whether they are stable.
  bool closed_loop_stable();
  // ||B R^{-1} B'||_F, if a solver knows it already (else computed on demand).
  void set_g_norm(double g) { g_norm_ = g; }

  // Throws if (A, B) is not stabilizable (PBH). Called when a solver or a
  // check failed: a verified solution proves stabilizability.
  void require_stabilizable() const;
  // "; the Hamiltonian's eigenvalue closest to the imaginary axis is ..."
  // (or the symplectic pencil's, closest to the unit circle), or "".
  std::string boundary_eigenvalue() const;
  // require_stabilizable(), then a DesignError "who: what" (+ the boundary
  // eigenvalue if `boundary`).
  [[noreturn]] void fail_solver(const std::string& what, bool boundary) const;

  // Newton's method (Kleinman / Hewer) from a symmetric X whose `residual`
  // evaluate() has just computed: at most max_steps steps while the residual
  // exceeds stop_below, each kept only if it lowers the residual. Updates X;
  // returns its residual (gain and residual matrix belong to it).
  double newton(Matrix& X, double residual, const LyapunovKernel& lyap, double stop_below, int max_steps);

  // The checks of care.hpp on a solver's X as computed: symmetric to
  // kRiccatiResidualTol, then symmetrized; refined by up to four Newton
  // steps with `lyap` while its residual exceeds refine_above (each step
  // kept only if it lowers the residual); residual <= kRiccatiResidualTol;
  // A - BG stable; the boundary test. Returns the verified solution or throws.
  RiccatiSolution accept(Matrix X, const SolverTag& tag, const LyapunovKernel& lyap, double refine_above);
  // The same for an X that evaluate() and closed_loop_stable() have just
  // passed with `residual` (no refinement).
  RiccatiSolution accept_evaluated(const Matrix& X, double residual, const SolverTag& tag);

 private:
  RiccatiSolution finish(const Matrix& X, double residual, bool stable_known, const SolverTag& tag);

  const char* who_;
  bool discrete_;
  const Matrix &A_, &B_, &Q_, &R_;
  double g_norm_ = -1;
  ComplexVector poles_;
};

}  // namespace adrc::design::detail

namespace adrc::design::detail {

// The portable solvers' X as computed (unverified; riccati_portable.cpp
// verifies it), from G = B R^{-1} B'. Each fails through v.fail_solver when
// its iteration breaks down (no stabilizing solution); `iterations` counts.
Matrix care_sign(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q, int& iterations);
// Laub's Schur method on Eigen's complex Schur form, reordered by Givens
// swaps (care_schur.cpp): the CARE's fallback when the sign function's X is
// not symmetric to kRiccatiResidualTol.
Matrix care_schur(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q);
// The Hamiltonian [A, -sG; -Q/s, -A'] with SB02MD's scaling s (care_sign.cpp).
Matrix scaled_hamiltonian(const Matrix& A, const Matrix& G, const Matrix& Q, double& s);
Matrix dare_sda(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q, int& iterations);

}  // namespace adrc::design::detail

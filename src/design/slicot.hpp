// Internal: prototypes of the Fortran routines the design layer calls.
// Debian's libslicot-dev ships no header. Fortran passes every argument by
// reference; gfortran (>= 8) appends one hidden `size_t` length per CHARACTER
// argument, in order, after the visible arguments. INTEGER and LOGICAL are
// the default 4-byte kinds (LP64 builds of SLICOT and LAPACK).
//
// The workspace sizes below are the documented minima; they were checked
// against SLICOT 5.0 (Debian's libslicot0 5.0+20101122) with guard values
// after every array, for SB02OD with n <= 40, m <= 21 and both DICO values,
// SB01BD with n <= 30 and SB03MD with n <= 40: nothing is written beyond.
#pragma once

#include <complex>
#include <cstddef>

namespace adrc::design::fortran {

using Int = int;
using Logical = int;

}  // namespace adrc::design::fortran

extern "C" {

// SLICOT SB02OD: continuous or discrete algebraic Riccati equation by the
// generalized Schur method on the extended (2N+M) pencil. With JOBB = 'B' the
// pencil is built from B and R directly (R is never inverted), FACT = 'N'
// takes Q and R as given, JOBL = 'Z' sets the cross term L to zero, and
// SORT = 'S' puts the stable eigenvalues first. Workspace sizes (JOBB = 'B'):
// S and T: (2N+M)-by-(2N+M), U: 2N-by-2N, IWORK: max(1, M, 2N), BWORK: 2N,
// LDWORK >= max(7(2N+1)+16, 16N, 2N+M, 3M). No workspace query (LDWORK = -1
// is rejected as an illegal value).
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl,
             const char* sort, const adrc::design::fortran::Int* n, const adrc::design::fortran::Int* m,
             const adrc::design::fortran::Int* p, double* a, const adrc::design::fortran::Int* lda, double* b,
             const adrc::design::fortran::Int* ldb, double* q, const adrc::design::fortran::Int* ldq, double* r,
             const adrc::design::fortran::Int* ldr, double* l, const adrc::design::fortran::Int* ldl,
             double* rcond, double* x, const adrc::design::fortran::Int* ldx, double* alfar, double* alfai,
             double* beta, double* s, const adrc::design::fortran::Int* lds, double* t,
             const adrc::design::fortran::Int* ldt, double* u, const adrc::design::fortran::Int* ldu,
             const double* tol, adrc::design::fortran::Int* iwork, double* dwork,
             const adrc::design::fortran::Int* ldwork, adrc::design::fortran::Logical* bwork,
             adrc::design::fortran::Int* info, std::size_t dico_len, std::size_t jobb_len, std::size_t fact_len,
             std::size_t uplo_len, std::size_t jobl_len, std::size_t sort_len);

// LAPACK DGEES: real Schur form S = U' H U with the eigenvalues that SELECT
// accepts ordered first (SORT = 'S'; SDIM counts them) and the Schur vectors
// in U (JOBVS = 'V'). SELECT is called as SELECT(WR, WI). LWORK >= max(1, 3N),
// BWORK: N.
typedef adrc::design::fortran::Logical (*dgees_select2)(const double* wr, const double* wi);
void dgees_(const char* jobvs, const char* sort, dgees_select2 select, const adrc::design::fortran::Int* n,
            double* a, const adrc::design::fortran::Int* lda, adrc::design::fortran::Int* sdim, double* wr,
            double* wi, double* vs, const adrc::design::fortran::Int* ldvs, double* work,
            const adrc::design::fortran::Int* lwork, adrc::design::fortran::Logical* bwork,
            adrc::design::fortran::Int* info, std::size_t jobvs_len, std::size_t sort_len);

// SLICOT SB02MV: the ordering SB02MD uses for a continuous-time Hamiltonian,
// true for an eigenvalue with a negative real part (REIG < 0).
adrc::design::fortran::Logical sb02mv_(const double* reig, const double* ieig);

// SLICOT SB01BD: pole assignment by state feedback (Varga's Schur method).
// Computes F with eig(A + B F) = the given poles for the eigenvalues of A that
// are not kept fixed; with DICO = 'C' those with Re < ALPHA are fixed. On exit
// A holds Z'(A + B F)Z in real Schur form, WR/WI are reordered (assigned
// first), NFP/NAP/NUP count fixed, assigned and uncontrollable eigenvalues.
// Complex poles must come as consecutive conjugate pairs in WR/WI.
// LDWORK >= max(1, 5M, 5N, 2N + 4M).
void sb01bd_(const char* dico, const adrc::design::fortran::Int* n, const adrc::design::fortran::Int* m,
             const adrc::design::fortran::Int* np, const double* alpha, double* a,
             const adrc::design::fortran::Int* lda, double* b, const adrc::design::fortran::Int* ldb, double* wr,
             double* wi, adrc::design::fortran::Int* nfp, adrc::design::fortran::Int* nap,
             adrc::design::fortran::Int* nup, double* f, const adrc::design::fortran::Int* ldf, double* z,
             const adrc::design::fortran::Int* ldz, const double* tol, double* dwork,
             const adrc::design::fortran::Int* ldwork, adrc::design::fortran::Int* iwarn,
             adrc::design::fortran::Int* info, std::size_t dico_len);

// SLICOT SB03MD: Lyapunov (DICO = 'C': A'X + XA = scale C) or Stein
// (DICO = 'D': A'XA - X = scale C) equation, TRANA = 'N', by the
// Bartels-Stewart method. JOB = 'X' computes X only, FACT = 'N' computes the
// Schur form of A (A is overwritten, U receives the Schur vectors). C is
// overwritten by X; IWORK is not referenced for JOB = 'X'.
// LDWORK >= max(N*N, 3N) (checked for both DICO values).
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana,
             const adrc::design::fortran::Int* n, double* a, const adrc::design::fortran::Int* lda, double* u,
             const adrc::design::fortran::Int* ldu, double* c, const adrc::design::fortran::Int* ldc,
             double* scale, double* sep, double* ferr, double* wr, double* wi, adrc::design::fortran::Int* iwork,
             double* dwork, const adrc::design::fortran::Int* ldwork, adrc::design::fortran::Int* info,
             std::size_t dico_len, std::size_t job_len, std::size_t fact_len, std::size_t trana_len);

// SLICOT AB13DD: the L-infinity norm of C (lambda E - A)^{-1} B + D by the
// Bruinsma-Steinbuch iteration (DICO = 'C' or 'D', JOBE = 'I': E = I,
// EQUIL = 'S' scales first, JOBD = 'D': D present). FPEAK and GPEAK hold a
// value as (v, 1) or infinity as (1, 0); FPEAK is an estimate on entry and the
// peak frequency (rad/s for 'C', rad/sample for 'D') on exit. A, B, C, D are
// input only. LDWORK >= max(1, 15N^2 + P^2 + M^2 + (6N+3)(P+M) + 4PM + NM +
// 22N + 7 min(P,M)) (the routine's documented upper bound; its discrete branch
// also needs N(N+P+M) + 6N + (2N+P+M)^2 + max(2(N+P+M), 8N^2 + 16N)),
// LCWORK >= max(1, (N+M)(N+P) + 2 min(P,M) + max(P,M)), IWORK: N.
void ab13dd_(const char* dico, const char* jobe, const char* equil, const char* jobd,
             const adrc::design::fortran::Int* n, const adrc::design::fortran::Int* m,
             const adrc::design::fortran::Int* p, double* fpeak, const double* a,
             const adrc::design::fortran::Int* lda, const double* e, const adrc::design::fortran::Int* lde,
             const double* b, const adrc::design::fortran::Int* ldb, const double* c,
             const adrc::design::fortran::Int* ldc, const double* d, const adrc::design::fortran::Int* ldd,
             double* gpeak, const double* tol, adrc::design::fortran::Int* iwork, double* dwork,
             const adrc::design::fortran::Int* ldwork, std::complex<double>* cwork,
             const adrc::design::fortran::Int* lcwork, adrc::design::fortran::Int* info, std::size_t dico_len,
             std::size_t jobe_len, std::size_t equil_len, std::size_t jobd_len);

}  // extern "C"

/* The hand-written C baseline of the case-study closed loop that
 * bench_sim.cpp times adrc's simulator against: continuous GESO + LQ + Gamma
 * compensator, |u| <= umax, classic RK4, IAE, d = 2 sin t. Plain C, doubles. */
#ifndef ADRC_BENCH_BASELINE_CASE_STUDY_H
#define ADRC_BENCH_BASELINE_CASE_STUDY_H

#ifdef __cplusplus
extern "C" {
#endif

struct cs_params {
  double F[3];     /* u = -F e_hat: [K_LQ + Pi Gamma, Pi B_f] */
  double L[3];     /* observer gain */
  double a21, a22; /* the design model's 1/40 terms */
  double b0;       /* the design model's input gain (10) */
  double b;        /* the true input gain (10.5) */
  double umax;     /* |u| <= umax */
};

/* Integrates from x = e_hat = 0 for `steps` steps of h; returns the IAE. */
double baseline_case_study(const struct cs_params* p, double h, long steps);

#ifdef __cplusplus
}
#endif

#endif

/* The case study of Kang, Paek & Rim (2022), eq. (15), under the continuous
 * GESO of eq. (4) and u = sat(-F e_hat), written out by hand: the reference
 * point for adrc's simulator (bench_sim.cpp). State z = [x1, x2, e1, e2, e3, IAE]. */
#include "baseline_case_study.h"

#include <math.h>

static inline void rhs(const struct cs_params* p, double t, const double* z, double* dz) {
  double u = -(p->F[0] * z[2] + p->F[1] * z[3] + p->F[2] * z[4]);
  if (u > p->umax) u = p->umax;
  if (u < -p->umax) u = -p->umax;
  const double d = 2.0 * sin(t);
  const double nu = z[0] - z[2];
  dz[0] = z[1];
  dz[1] = (z[0] + z[1] + sin(z[0]) + sin(z[1])) / 40.0 + d + p->b * u;
  dz[2] = z[3] + p->L[0] * nu;
  dz[3] = p->a21 * z[2] + p->a22 * z[3] + z[4] + p->b0 * u + p->L[1] * nu;
  dz[4] = p->L[2] * nu;
  dz[5] = fabs(z[0]);
}

double baseline_case_study(const struct cs_params* p, double h, long steps) {
  double z[6] = {0, 0, 0, 0, 0, 0};
  double k1[6], k2[6], k3[6], k4[6], w[6];
  for (long k = 0; k < steps; ++k) {
    const double t = (double)k * h;
    int i;
    rhs(p, t, z, k1);
    for (i = 0; i < 6; ++i) w[i] = z[i] + 0.5 * h * k1[i];
    rhs(p, t + 0.5 * h, w, k2);
    for (i = 0; i < 6; ++i) w[i] = z[i] + 0.5 * h * k2[i];
    rhs(p, t + 0.5 * h, w, k3);
    for (i = 0; i < 6; ++i) w[i] = z[i] + h * k3[i];
    rhs(p, t + h, w, k4);
    for (i = 0; i < 6; ++i) z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return z[5];
}

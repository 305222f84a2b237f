#include "baseline_step.h"

float cs_baseline_step(struct cs_baseline* s, float y) {
  const float e0 = s->e0, e1 = s->e1, e2 = s->e2;
  const float nu = y - e0;
  float u = -(s->f0 * e0 + s->f1 * e1 + s->f2 * e2);
  if (u < s->u_min) u = s->u_min;
  if (u > s->u_max) u = s->u_max;
  s->e0 = e0 + s->phi01 * e1 + s->l0 * nu;
  s->e1 = s->phi10 * e0 + s->phi11 * e1 + s->phi12 * e2 + s->gam1 * u + s->l1 * nu;
  s->e2 = e2 + s->l2 * nu;
  return u;
}

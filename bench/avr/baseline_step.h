/* The hand-written float baseline of one case-study controller step on the
 * ATmega328P (issue 4's "careful" baseline, about 3300 cycles): the 3-state
 * forward-Euler ESO in predictor form, u = sat(-F e), written out with the
 * case study's structure (A~ = [0 1 0; a21 a22 1; 0 0 0], B~u = [0; b0; 0],
 * C~ = [1 0 0]) so that no multiplication by a structural 0 or 1 is done:
 * 11 multiplications. Plain C, float. */
#ifndef ADRC_BENCH_AVR_BASELINE_STEP_H
#define ADRC_BENCH_AVR_BASELINE_STEP_H

#ifdef __cplusplus
extern "C" {
#endif

struct cs_baseline {
  /* Phi = I + A~ Ts: the entries that are not structural 0 or 1 */
  float phi01, phi10, phi11, phi12;
  float gam1;          /* b0 Ts */
  float l0, l1, l2;    /* Lp = L Ts */
  float f0, f1, f2;    /* F */
  float u_min, u_max;
  float e0, e1, e2;    /* the estimate */
};

/* One sample: y is the measured output error; returns the saturated u. */
float cs_baseline_step(struct cs_baseline* s, float y);

#ifdef __cplusplus
}
#endif

#endif

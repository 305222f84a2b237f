// Cycle benchmark firmware for the ATmega328P (run by avr_cycles in simavr):
// one controller step at a time between two writes of GPIOR0, whose cycle
// stamps the host takes from simavr's cycle counter.
//
//   markers 1/2   case study, adrc core step (generated gains, 3-state ESO)
//   markers 3/4   IWP, adrc core step with the measured-state G term
//   markers 5/6   IWP PI^2 wheel-speed loop step (arduino/adrc/src/adrc_pi2.h)
//   markers 7/8   case study, hand-written C baseline step (baseline_step.c)
//   0xF0/0xF1     an empty pair: the marker overhead, subtracted by the host
//   0xFF          done
//
// Inputs vary from step to step (float routines take data-dependent time):
// a decaying oscillation with the amplitudes of the closed-loop runs.
#include <avr/io.h>
#include <stdint.h>

#include "adrc_pi2.h"
#include "baseline_step.h"
#include "case_study_gains.h"
#include "iwp_gains.h"

namespace cs = embedded_case_study_diag_1_10;
namespace iw = embedded_iwp_1_20;

volatile float sink;
volatile float amplitude = 0.02f;  // volatile: not folded

int main() {
  const int kSteps = 500;
  GPIOR0 = 0xF0;
  GPIOR0 = 0xF1;

  float a = amplitude, c = 1.0f, s = 0.0f;  // rotating phasor, decaying
  const float rc = 0.9950042f, rs = 0.0998334f, decay = 0.995f;

  cs::ControllerType ccs(cs::gains);
  iw::ControllerType ciw(iw::gains);
  adrc::iwp::Pi2SpeedLoop pi2(adrc::iwp::paper_pi2_gains(iw::gains.Ts, 1.0f));
  cs_baseline base;
  base.phi01 = cs::gains.Phi[0][1];
  base.phi10 = cs::gains.Phi[1][0];
  base.phi11 = cs::gains.Phi[1][1];
  base.phi12 = cs::gains.Phi[1][2];
  base.gam1 = cs::gains.Gam[1][0];
  base.l0 = cs::gains.Lp[0][0];
  base.l1 = cs::gains.Lp[1][0];
  base.l2 = cs::gains.Lp[2][0];
  base.f0 = cs::gains.F[0][0];
  base.f1 = cs::gains.F[0][1];
  base.f2 = cs::gains.F[0][2];
  base.u_min = cs::gains.u_min[0];
  base.u_max = cs::gains.u_max[0];
  base.e0 = base.e1 = base.e2 = 0.0f;

  for (int k = 0; k < kSteps; ++k) {
    const float y = a * c, v = a * s;
    const float nc = c * rc - s * rs;
    s = s * rc + c * rs;
    c = nc;
    a *= decay;

    float yv[1] = {y}, xv[2] = {y, 10.0f * v}, u[1];
    GPIOR0 = 1;
    adrc::core::Status st = ccs.step(yv, u);
    GPIOR0 = 2;
    sink = u[0] + float(st);

    GPIOR0 = 3;
    st = ciw.step(yv, xv, u);
    GPIOR0 = 4;
    sink = u[0] + float(st);

    GPIOR0 = 5;
    const float i = pi2.step(u[0], 50.0f * v);
    GPIOR0 = 6;
    sink = i;

    GPIOR0 = 7;
    const float ub = cs_baseline_step(&base, y);
    GPIOR0 = 8;
    sink = ub;
  }
  GPIOR0 = 0xFF;
  for (;;) {
  }
}

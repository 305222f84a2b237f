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
// Inputs vary from step to step (bench_inputs.h: DecayingPhasor).
#include <avr/io.h>
#include <stdint.h>

#include "adrc_pi2.h"
#include "bench_inputs.h"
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

  DecayingPhasor in(amplitude);

  cs::ControllerType ccs(cs::gains);
  iw::ControllerType ciw(iw::gains);
  adrc::iwp::Pi2SpeedLoop pi2(adrc::iwp::paper_pi2_gains(iw::gains.Ts, 1.0f));
  cs_baseline base = make_cs_baseline(cs::gains);

  for (int k = 0; k < kSteps; ++k) {
    float y, v;
    in.next(y, v);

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

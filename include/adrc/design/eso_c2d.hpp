// Discretization of the GESO (eq. 4) for a controller sampled at Ts, in the
// runtime core's form (core/gains.hpp):
//
//   euler:   Phi = I + A~ Ts, Gam = B~u Ts, Ld = L Ts (forward Euler).
//   zoh:     the continuous observer e' = (A~ - L C~) e + B~u u + L y under a
//            zero-order hold: [Ao | Gam Ld] from one matrix exponential, and
//            Phi = Ao + Ld C~ so that Phi - Ld C~ = Ao.
//   matched: Phi, Gam = ZOH of (A~, B~u); Ld places eig(Phi - Ld C~) at
//            exp(lambda_i Ts), the continuous observer poles mapped.
//
// Predictor form uses Lp = Ld, M = 0 (u from the estimate of the previous
// sample); current form uses M = Phi^{-1} Ld, Lp = 0, which has the same
// observer error poles and uses y(k) in u(k).
//
// The choice matters: for the case study at Ts = 1 ms the zoh predictor form
// makes the Gamma = 0 loop unstable (spectral radius 1.0011), forward Euler
// keeps it stable (0.9984); the design reports the sampled spectral radius.
#pragma once

#include "adrc/core/gains.hpp"
#include "adrc/design/augment.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

enum class EsoDiscretization { euler, zoh, matched };

struct DiscreteEso {
  EsoDiscretization method = EsoDiscretization::euler;  // how Phi, Gam, Lp were obtained
  core::EsoForm form = core::EsoForm::predictor;
  double Ts = 0;
  Matrix Phi, Gam, Lp, M, Ct;
};

DiscreteEso discretize_eso(const AugmentedModel& aug, const Matrix& L, double Ts,
                           EsoDiscretization method, core::EsoForm form);

// Observer error poles of the discrete ESO: eig(Phi - Phi M C~ - Lp C~).
ComplexVector discrete_observer_poles(const DiscreteEso& eso);

}  // namespace adrc::design

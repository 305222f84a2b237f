// The whole ADRC design of the paper, from a model and a spec to verified
// gains: LQ feedback from the CARE (eq. 8), GESO gain (eq. 4), the
// compensator of eq. (7), the total feedback F, optional discretization, and
// the closed-loop analysis. Each assumption is checked (Assumptions 1-2,
// Q >= 0, R > 0, Gamma >= 0, stable observer) and a failure throws
// DesignError naming the field, the value and what was expected.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "adrc/design/augment.hpp"
#include "adrc/design/closed_loop.hpp"
#include "adrc/design/eso_c2d.hpp"
#include "adrc/design/lqr.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

// Where a feedback term takes its state: the ESO estimate (eq. 7), or a
// measured state error (eq. 23 applies Gamma to the measured x).
enum class ActsOn { estimate, measured };

struct ObserverSpec {
  // Exactly one of the three.
  std::optional<ComplexVector> poles;
  std::optional<double> bandwidth;  // omega_o: all poles at -omega_o
  std::optional<Matrix> gain;       // L given directly, (n+q) x r
};

struct DesignSpec {
  PlantModel plant;
  Matrix Q, R;
  ObserverSpec observer;
  Matrix Gamma;                       // n x n, Gamma >= 0; empty means 0
  ActsOn gamma_acts_on = ActsOn::estimate;
  Vector u_min, u_max;                // m each; empty means unbounded
  std::optional<double> Ts;           // sampled controller if set
  EsoDiscretization discretization = EsoDiscretization::euler;
  core::EsoForm form = core::EsoForm::predictor;
};

struct Design {
  AugmentedModel aug;
  LqrResult lq;                 // K_LQ, P, eig(A - B_u K_LQ)
  Matrix L;                     // observer gain
  ComplexVector observer_poles; // eig(A~ - L C~)
  Matrix Pi;                    // (B_u'B_u)^{-1}B_u'
  Matrix Gamma;                 // as given (n x n)
  Matrix Gamma_effective;       // B_u Pi Gamma, the part that acts
  Matrix F;                     // m x (n+q), on the estimate
  Matrix G;                     // m x n on the measured state error, or empty
  Vector u_min, u_max;
  LoopPoles continuous;         // linearized continuous closed loop
  std::optional<DiscreteEso> eso;   // set when sampled
  std::optional<LoopPoles> sampled; // set when sampled
  std::vector<std::string> checks;   // the checks that passed, with figures
  std::vector<std::string> warnings; // e.g. sampled loop not stable
};

Design design(const DesignSpec& spec);

}  // namespace adrc::design

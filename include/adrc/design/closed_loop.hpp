// Eigenvalues of the linearized closed loop: plant (A, B_u, C), GESO and the
// control law u = -F e_hat - G x, continuous or sampled with a zero-order
// hold. State order [x; e_hat].
//
// The slowest mode is what the IAE of Table 1 hides: a larger Gamma lowers
// the IAE, yet for the case study it moves the slowest pole towards zero
// (Gamma = diag(1,10): -0.349 against -1.58 for Gamma = 0), because Pi Gamma
// adds damping to the LQ loop, A - B_u (K_LQ + Pi Gamma).
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/design/eso_c2d.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

struct LoopPoles {
  ComplexVector poles;
  // Continuous: max Re(lambda). Sampled: ln(spectral radius) / Ts, the same
  // decay rate in 1/s, comparable with the continuous figure.
  double slowest_rate = 0;
  double spectral_radius = 0;  // sampled only
};

// G may be empty (no measured-state term).
Matrix closed_loop_matrix(const PlantModel& plant, const AugmentedModel& aug, const Matrix& L,
                          const Matrix& F, const Matrix& G);
LoopPoles closed_loop_poles(const PlantModel& plant, const AugmentedModel& aug, const Matrix& L,
                            const Matrix& F, const Matrix& G);

Matrix sampled_closed_loop_matrix(const PlantModel& plant, const DiscreteEso& eso, const Matrix& F,
                                  const Matrix& G);
LoopPoles sampled_closed_loop_poles(const PlantModel& plant, const DiscreteEso& eso,
                                    const Matrix& F, const Matrix& G);

}  // namespace adrc::design

// The plant model of eq. (1) and the augmented (extended-state) model of
// eq. (3). B_f chooses which channels carry a total disturbance: B_f = I_n is
// the paper's full form (2n ESO states); the paper's examples extend only the
// channel the input enters, B_f = [0; 1], which gives an (n+1)-state ESO.
//
//   A~ = [A B_f; 0 0],  B~u = [B_u; 0],  C~ = [C 0],  B~h = [0; I_q]
#pragma once

#include "adrc/design/types.hpp"

namespace adrc::design {

struct PlantModel {
  Matrix A;   // n x n
  Matrix Bu;  // n x m
  Matrix Bf;  // n x q, the extended channels
  Matrix C;   // r x n
  // The measured state x_m = Cm x (n_m x n) that a G term feeds back, for a
  // plant of another order than the design model's (the linearized truth
  // of a plant with actuator states: the IWP's); empty: x itself.
  Matrix Cm;
};

struct AugmentedModel {
  Matrix A;   // (n+q) x (n+q)
  Matrix Bu;  // (n+q) x m
  Matrix C;   // r x (n+q)
  Matrix Bh;  // (n+q) x q
};

// Throws DesignError on wrong dimensions or non-finite entries.
void validate(const PlantModel& plant);

AugmentedModel augment(const PlantModel& plant);

}  // namespace adrc::design

// The linear design models of the paper's two examples.
#pragma once

#include "adrc/design/augment.hpp"

namespace adrc::design {

// Case study, eq. (16)-(17): the design model with the nominal input gain 10
// and the 1/40 linear terms; the true plant (eq. 15) has 10.5.
PlantModel case_study_model();

// Inertia wheel pendulum, Table 2. Inertias in kg m^2 (the paper's "/s" is a
// typo), friction coefficients in kg m^2/s, g in m/s^2.
struct IwpParameters {
  double m_b = 0.19, m_w = 0.04, l_b = 0.080, l = 0.081;
  double C_b = 1.02e-3, C_w = 4.92e-3, I_b = 1.89e-3, I_w = 2.23e-4;
  double g = 9.81;
  // J = I_b + I_w + m_w l^2, the inertia about the pivot.
  double J() const { return I_b + I_w + m_w * l * l; }
};

// Eq. (20) with the friction sign corrected: A = [[0, 1], [(m_b l_b + m_w l) g / J, -C_b / J]]
// (the paper prints +C_b/J), B_u = [0; -I_w/J], B_f = [0; 1], C = [1, 0];
// u is the wheel's acceleration.
PlantModel iwp_model(const IwpParameters& p = {});

}  // namespace adrc::design

// Design by linearization: a plant's design model (A, B_u, B_f, C) from the
// Jacobians of its dynamics at an operating point (x*, u*, d*)
// (design/linearize.hpp for the step rule and the error estimate).
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/design/linearize.hpp"
#include "adrc/sim/plant_registry.hpp"

namespace adrc::sim {

// The Jacobians of plant's f and h at (x, u, d) (sizes n, m, p), at t = 0.
design::Linearization linearize_plant(const PlantSpec& plant, const design::Vector& x, const design::Vector& u,
                                      const design::Vector& d);

// B_f on the input's channels: a unit column for every row where B_u is nonzero.
design::Matrix input_channels(const design::Matrix& Bu);

// (A, B_u, B_f, C) from a linearization; B_f = input_channels(B_u) if Bf has no columns.
design::PlantModel linearized_model(const design::Linearization& lin, const design::Matrix& Bf = design::Matrix());

}  // namespace adrc::sim

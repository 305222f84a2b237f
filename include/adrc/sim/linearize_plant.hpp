// Design by linearization: a plant's design model (A, B_u, B_f, C) from the
// Jacobians of its dynamics at an operating point (x*, u*, d*)
// (design/linearize.hpp for the step rule and the error estimate).
#pragma once

#include <string>

#include "adrc/design/augment.hpp"
#include "adrc/design/linearize.hpp"
#include "adrc/sim/plant_registry.hpp"

namespace adrc::sim {

// The Jacobians of plant's f and h at (x, u, d) (sizes n, m, p), at t = 0.
design::Linearization linearize_plant(const PlantSpec& plant, const design::Vector& x, const design::Vector& u,
                                      const design::Vector& d);

// The same with the measured state x_m = measured_state(x) for h (its C is
// the map Cm); throws std::invalid_argument if the plant has none.
design::Linearization linearize_measured(const PlantSpec& plant, const design::Vector& x, const design::Vector& u,
                                         const design::Vector& d);

// The largest accepted estimated error of a linearization, relative to its
// largest Jacobian entry (or 1): smooth dynamics give ~1e-10, a kink at the
// point (sign, abs or min of a zero) one of the order of the entries.
inline constexpr double kLinearizationTolerance = 1e-6;

// "" if lin is reliable by that rule, else why not (for an error message
// about `what`, e.g. "builtin \"dc_motor\"").
std::string linearization_refusal(const design::Linearization& lin, const std::string& what);

// B_f on the input's channels: a unit column for every row where B_u is nonzero.
design::Matrix input_channels(const design::Matrix& Bu);

// (A, B_u, B_f, C) from a linearization; B_f = input_channels(B_u) if Bf has no columns.
design::PlantModel linearized_model(const design::Linearization& lin, const design::Matrix& Bf = design::Matrix());

}  // namespace adrc::sim

#include "adrc/sim/linearize_plant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace adrc::sim {

design::Linearization linearize_plant(const PlantSpec& plant, const design::Vector& x, const design::Vector& u,
                                      const design::Vector& d) {
  const PlantInfo& info = plant.plant();
  const ParameterValues& v = plant.values;
  return design::linearize(
      [&](const double* xx, const double* uu, const double* dd, double* dx) { info.f(v, 0.0, xx, uu, dd, dx); },
      [&](const double* xx, double* y) { info.h(v, xx, y); }, x, u, d, info.r());
}

design::Linearization linearize_measured(const PlantSpec& plant, const design::Vector& x, const design::Vector& u,
                                         const design::Vector& d) {
  const PlantInfo& info = plant.plant();
  if (!info.measured_state)
    throw std::invalid_argument("plant \"" + info.name + "\" declares no measured-state map");
  const ParameterValues& v = plant.values;
  return design::linearize(
      [&](const double* xx, const double* uu, const double* dd, double* dx) { info.f(v, 0.0, xx, uu, dd, dx); },
      [&](const double* xx, double* xm) { info.measured_state(v, xx, xm); }, x, u, d, info.nm());
}

std::string linearization_refusal(const design::Linearization& lin, const std::string& what) {
  double largest = 0;
  for (const design::Matrix* J : {&lin.A, &lin.Bu, &lin.Bd, &lin.C})
    if (J->size() > 0) largest = std::max(largest, J->cwiseAbs().maxCoeff());
  if (lin.error_estimate <= kLinearizationTolerance * std::max(1.0, largest)) return "";
  return fmt::format("the linearization of {} is unreliable here: the Jacobians' estimated error {} is more than {} "
                     "of their largest entry {} (the dynamics are not differentiable at this point, e.g. sign() or "
                     "abs() of a zero); move the operating point or smooth the term",
                     what, lin.error_estimate, kLinearizationTolerance, largest);
}

design::Matrix input_channels(const design::Matrix& Bu) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < Bu.rows(); ++i)
    if (Bu.row(i).cwiseAbs().maxCoeff() > 0) rows.push_back(i);
  design::Matrix Bf = design::Matrix::Zero(Bu.rows(), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) Bf(rows[k], static_cast<Eigen::Index>(k)) = 1.0;
  return Bf;
}

design::PlantModel linearized_model(const design::Linearization& lin, const design::Matrix& Bf) {
  return {lin.A, lin.Bu, Bf.cols() > 0 ? Bf : input_channels(lin.Bu), lin.C, design::Matrix()};
}

}  // namespace adrc::sim

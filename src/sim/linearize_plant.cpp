#include "adrc/sim/linearize_plant.hpp"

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

design::Matrix input_channels(const design::Matrix& Bu) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < Bu.rows(); ++i)
    if (Bu.row(i).cwiseAbs().maxCoeff() > 0) rows.push_back(i);
  design::Matrix Bf = design::Matrix::Zero(Bu.rows(), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) Bf(rows[k], static_cast<Eigen::Index>(k)) = 1.0;
  return Bf;
}

design::PlantModel linearized_model(const design::Linearization& lin, const design::Matrix& Bf) {
  return {lin.A, lin.Bu, Bf.cols() > 0 ? Bf : input_channels(lin.Bu), lin.C};
}

}  // namespace adrc::sim

#include <string>

#include "adrc/sim/plants/lti.hpp"

namespace adrc::sim {
namespace plants {

LtiModel::LtiModel(const design::PlantModel& model, const design::Matrix& Bd_)
    : A(model.A), Bu(model.Bu), Bd(Bd_.cols() > 0 ? Bd_ : model.Bf), C(model.C) {
  const auto dims = [](const design::Matrix& M) {
    return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
  };
  const Eigen::Index k = A.rows();
  if (k < 1 || A.cols() != k || Bu.rows() != k || Bu.cols() < 1 || C.cols() != k || C.rows() < 1 ||
      (Bd.size() > 0 && Bd.rows() != k))
    throw SimError("lti plant: A " + dims(A) + ", B_u " + dims(Bu) + ", C " + dims(C) + ", B_d " + dims(Bd) +
                   " do not fit together (A n x n, B_u n x m, C r x n, B_d n x p)");
  if (!A.allFinite() || !Bu.allFinite() || !Bd.allFinite() || !C.allFinite())
    throw SimError("lti plant: A, B_u, B_d and C must be finite");
  n = static_cast<unsigned>(k);
  m = static_cast<unsigned>(Bu.cols());
  r = static_cast<unsigned>(C.rows());
  p = static_cast<unsigned>(Bd.cols());
}

void LtiModel::f(double /*t*/, const double* x, const double* u, const double* d, double* dx) const {
  for (unsigned i = 0; i < n; ++i) {
    double s = 0;
    for (unsigned j = 0; j < n; ++j) s += A(i, j) * x[j];
    for (unsigned j = 0; j < m; ++j) s += Bu(i, j) * u[j];
    for (unsigned j = 0; j < p; ++j) s += Bd(i, j) * d[j];
    dx[i] = s;
  }
}

void LtiModel::h(const double* x, double* y) const {
  for (unsigned i = 0; i < r; ++i) {
    double s = 0;
    for (unsigned j = 0; j < n; ++j) s += C(i, j) * x[j];
    y[i] = s;
  }
}

}  // namespace plants

PlantSpec lti_plant(const design::PlantModel& truth, const design::Matrix& Bd) {
  auto model = std::make_shared<const plants::LtiModel>(truth, Bd);
  auto info = std::make_shared<PlantInfo>(
      dynamic_plant_info(model, "lti", "x' = A x + B_u u + B_d d, y = C x, given by its matrices"));
  info->design_model = [truth](const ParameterValues&) { return truth; };
  return PlantSpec(std::move(info));
}

}  // namespace adrc::sim

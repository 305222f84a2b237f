#include "adrc/design/paper_plants.hpp"

#include <cmath>
#include <string>

#include "check.hpp"

namespace adrc::design {

PlantModel case_study_model() {
  PlantModel p;
  p.A = (Matrix(2, 2) << 0.0, 1.0, 1.0 / 40, 1.0 / 40).finished();
  p.Bu = (Matrix(2, 1) << 0.0, 10.0).finished();
  p.Bf = (Matrix(2, 1) << 0.0, 1.0).finished();
  p.C = (Matrix(1, 2) << 1.0, 0.0).finished();
  return p;
}

PlantModel iwp_model(const IwpParameters& q) {
  const std::pair<const char*, double> fields[] = {{"m_b", q.m_b}, {"m_w", q.m_w}, {"l_b", q.l_b},
                                                   {"l", q.l},     {"C_b", q.C_b}, {"C_w", q.C_w},
                                                   {"I_b", q.I_b}, {"I_w", q.I_w}, {"g", q.g}};
  for (const auto& [name, v] : fields)
    if (!std::isfinite(v) || v < 0)
      detail::fail("plant.parameters", std::string(name) + " must be finite and >= 0, got " + std::to_string(v));
  if (!(q.I_w > 0) || !(q.J() > 0))
    detail::fail("plant.parameters", "I_w and J = I_b + I_w + m_w l^2 must be > 0, got I_w = " +
                                         std::to_string(q.I_w) + ", J = " + std::to_string(q.J()));
  const double J = q.J();
  PlantModel p;
  p.A = (Matrix(2, 2) << 0.0, 1.0, (q.m_b * q.l_b + q.m_w * q.l) * q.g / J, -q.C_b / J).finished();
  p.Bu = (Matrix(2, 1) << 0.0, -q.I_w / J).finished();
  p.Bf = (Matrix(2, 1) << 0.0, 1.0).finished();
  p.C = (Matrix(1, 2) << 1.0, 0.0).finished();
  return p;
}

}  // namespace adrc::design

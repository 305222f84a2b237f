#include "adrc/sim/simulate.hpp"

#include <string>

#include "adrc/sim/plants/case_study.hpp"
#include "lti_dispatch.hpp"

namespace adrc::sim {

Result simulate_case_study(const design::Design& d, const SimOptions& o, double b) {
  if (!std::isfinite(b)) throw SimError("simulation: case_study b must be finite");
  plants::CaseStudy p;
  p.b = b;
  return simulate_plant<2, 1>(p, d, o);
}

Result simulate_lti(const design::PlantModel& truth, const design::Design& d, const SimOptions& o,
                    const design::Matrix& Bd) {
  const auto n = static_cast<unsigned>(d.lq.K.cols()), m = static_cast<unsigned>(d.lq.K.rows()),
             r = static_cast<unsigned>(d.aug.C.rows());
  const auto q = static_cast<unsigned>(d.aug.A.rows()) - n;
  const design::Matrix& D = Bd.cols() > 0 ? Bd : truth.Bf;
  if (D.cols() > static_cast<Eigen::Index>(detail::kLtiMaxNd))
    throw SimError("simulation: " + std::to_string(D.cols()) +
                   " disturbance inputs not supported (at most 4)");
  const detail::LtiCall c{truth, D, d, o, q, m, r};
  switch (n) {
    case 1: return detail::lti_n1(c);
    case 2: return detail::lti_n2(c);
    case 3: return detail::lti_n3(c);
    case 4: return detail::lti_n4(c);
    default: break;
  }
  throw SimError("simulation: n = " + std::to_string(n) + " plant states not supported (1 to 4)");
}

Result simulate(const PlantSpec& plant, const design::Design& d, const SimOptions& o) {
  switch (plant.kind) {
    case PlantKind::case_study: return simulate_case_study(d, o, plant.case_study_b);
    case PlantKind::lti: return simulate_lti(plant.lti, d, o, plant.lti_Bd);
    case PlantKind::iwp: return simulate_plant<2, 1>(IwpPlant{plant.iwp}, d, o);
  }
  throw SimError("simulation: unknown plant kind");
}

}  // namespace adrc::sim

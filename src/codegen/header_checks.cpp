#include "header_checks.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "adrc/scenario/option_names.hpp"

namespace adrc::codegen::detail {

bool is_identifier(const std::string& n) {
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) return false;
  for (char ch : n)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

std::string comment_safe(std::string t) {
  for (std::size_t p; (p = t.find("*/")) != std::string::npos;) t.replace(p, 2, "* /");
  for (char& ch : t)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return t;
}


std::string emit_refusal(const design::Design& d, const std::string& name) {
  if (!is_identifier(name))
    return "name \"" + name + "\" is not a C++ identifier; expected letters, digits and '_', not starting with a "
           "digit";
  if (!d.eso || !d.sampled)
    return "the design is continuous (no [sampling] Ts in the scenario); expected a sampled design, the runtime "
           "core steps at a fixed Ts";
  const double rho = d.sampled->spectral_radius;
  if (!(rho < 1))
    return fmt::format("the sampled closed loop is not stable: spectral radius {} at Ts = {} s ({} ESO); expected "
                       "< 1 (try another discretization or a shorter Ts)",
                       rho, d.eso->Ts, scenario::option_of(scenario::kEsoDiscretizations, d.eso->method).description);
  const auto NU = d.lq.K.rows();
  if (d.u_min.size() != NU || d.u_max.size() != NU)
    return "limits.u_min / limits.u_max are not set; expected finite input limits (" + std::to_string(NU) +
           " each) for the firmware";
  for (Eigen::Index i = 0; i < NU; ++i)
    if (!std::isfinite(d.u_min(i)) || !std::isfinite(d.u_max(i)))
      return fmt::format("limits.u_min[{}] = {}, limits.u_max[{}] = {}: expected finite input limits", i,
                         d.u_min(i), i, d.u_max(i));
  return {};
}

}  // namespace adrc::codegen::detail

#include "adrc/report/design_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/scenario/option_names.hpp"

namespace adrc::report {
namespace {

using design::ComplexVector;
using design::Matrix;
using json = nlohmann::ordered_json;

json matrix_json(const Matrix& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

json poles_json(const ComplexVector& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(json::array({v(i).real(), v(i).imag()}));
  return out;
}

void check_counts(const scenario::Scenario& s, const std::vector<design::Design>& designs) {
  if (designs.size() != s.cases.size())
    throw std::invalid_argument("design report: " + std::to_string(designs.size()) + " designs for " +
                                std::to_string(s.cases.size()) + " Gamma cases");
}

// One "  label = value" line, labels aligned.
void line(std::string& out, const std::string& label, const std::string& value) {
  out += fmt::format("  {:<25} = {}\n", label, value);
}

// One "  label: value" line of the header.
void field(std::string& out, const std::string& label, const std::string& value) {
  out += fmt::format("  {:<14}{}\n", label.empty() ? "" : label + ":", value);
}

}  // namespace

std::string render_text(const scenario::Scenario& s, const std::vector<design::Design>& designs) {
  check_counts(s, designs);
  const design::DesignSpec& sp = s.spec;
  const bool measured = sp.gamma_acts_on == design::ActsOn::measured;
  std::string out;
  out += fmt::format("Scenario {} ({})\n", s.name, s.source);
  if (!s.description.empty()) out += fmt::format("  {}\n", s.description);
  const auto& p = sp.plant;
  const std::string kind = !s.builtin.empty() ? "builtin \"" + s.builtin + "\""
                           : (s.plant.info && s.plant.plant().name == "equations" ? std::string("equations")
                                                                                  : std::string("matrices"));
  field(out, "plant", fmt::format("{}: n = {}, m = {}, q = {}, r = {}", kind, p.A.rows(), p.Bu.cols(), p.Bf.cols(),
                                 p.C.rows()));
  if (s.model.kind == scenario::ModelOrigin::Kind::analytic) field(out, "design model", "analytic");
  if (s.model.kind == scenario::ModelOrigin::Kind::linearized)
    field(out, "design model",
          fmt::format("linearized at x* = {}, u* = {}, d* = {}: f(x*, u*, d*) = {}, estimated Jacobian error {}",
                      text::format_matrix(s.model.x.transpose()), text::format_matrix(s.model.u.transpose()),
                      s.model.d.size() ? text::format_matrix(s.model.d.transpose()) : std::string("[]"),
                      text::format_matrix(s.model.f0.transpose()), text::format_number(s.model.error_estimate)));
  field(out, "controller",
       sp.Ts ? fmt::format("sampled, Ts = {} s, ESO {} discretization, {} form", text::format_number(*sp.Ts),
                           scenario::option_name(scenario::kEsoDiscretizations, sp.discretization), scenario::option_name(scenario::kEsoForms, sp.form))
             : std::string("continuous"));
  field(out, "control law",
       measured ? "u = -F e^ - G x, F = [K_LQ, Pi B_f], G = Pi Gamma on the measured x (eq. 23)"
                : "u = -F e^, F = [K_LQ + Pi Gamma, Pi B_f] on the ESO estimate (eqs. 5-7)");
  field(out, "", "Pi = (B_u'B_u)^-1 B_u', Gamma_effective = B_u Pi Gamma (the part of Gamma that acts)");
  field(out, "input limits",
       sp.u_min.size() ? "u_min = " + text::format_matrix(sp.u_min.transpose()) + ", u_max = " +
                             text::format_matrix(sp.u_max.transpose())
                       : std::string("none"));
  field(out, "Gamma cases", std::to_string(s.cases.size()));

  std::size_t warnings = 0;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const design::Design& d = designs[i];
    out += fmt::format("\nGamma case {}/{} \"{}\"\n", i + 1, designs.size(), s.cases[i].name);
    line(out, "Gamma", text::format_matrix(d.Gamma));
    line(out, "Gamma_effective", text::format_matrix(d.Gamma_effective));
    line(out, "K_LQ", text::format_matrix(d.lq.K));
    line(out, "L", text::format_matrix(d.L));
    line(out, "F", text::format_matrix(d.F));
    if (d.G.size()) line(out, "G", text::format_matrix(d.G));
    line(out, "observer poles", text::format_poles(text::sorted_continuous_poles(d.observer_poles)));
    line(out, "closed-loop poles", text::format_poles(text::sorted_continuous_poles(d.continuous.poles)));
    line(out, "slowest mode rate", text::format_number(d.continuous.slowest_rate) + " 1/s (max Re)");
    if (d.sampled) {
      line(out, "sampled closed-loop poles", text::format_poles(text::sorted_sampled_poles(d.sampled->poles)));
      line(out, "spectral radius", text::format_number(d.sampled->spectral_radius));
      line(out, "sampled slowest mode rate",
           text::format_number(d.sampled->slowest_rate) + " 1/s (ln(spectral radius) / Ts)");
    }
    out += "  checks passed:\n";
    for (const std::string& c : d.checks) out += "    ok: " + c + "\n";
    for (const std::string& w : d.warnings) out += "  WARNING: " + w + "\n";
    warnings += d.warnings.size();
  }
  out += fmt::format("\n{} Gamma case{} designed, ", designs.size(), designs.size() == 1 ? "" : "s");
  out += warnings ? fmt::format("WARNING: {} warning{} (see above)\n", warnings, warnings == 1 ? "" : "s")
                  : std::string("no warnings\n");
  return out;
}

json report_json(const scenario::Scenario& s, const std::vector<design::Design>& designs) {
  check_counts(s, designs);
  const bool sampled = s.spec.Ts.has_value();
  json j;
  j["adrc_version"] = ADRC_VERSION;
  j["scenario"] = s.name;
  j["source"] = s.source;
  j["sampled"] = sampled;
  j["Ts"] = sampled ? json(*s.spec.Ts) : json(nullptr);
  {
    const design::PlantModel& p = s.spec.plant;
    json m = {{"A", matrix_json(p.A)}, {"B_u", matrix_json(p.Bu)}, {"B_f", matrix_json(p.Bf)}, {"C", matrix_json(p.C)}};
    if (s.model.kind == scenario::ModelOrigin::Kind::linearized) {
      m["origin"] = "linearized";
      m["operating_point"] = {{"x", std::vector<double>(s.model.x.data(), s.model.x.data() + s.model.x.size())},
                              {"u", std::vector<double>(s.model.u.data(), s.model.u.data() + s.model.u.size())},
                              {"d", std::vector<double>(s.model.d.data(), s.model.d.data() + s.model.d.size())}};
      m["f0"] = std::vector<double>(s.model.f0.data(), s.model.f0.data() + s.model.f0.size());
      m["error_estimate"] = s.model.error_estimate;
    } else {
      m["origin"] = s.model.kind == scenario::ModelOrigin::Kind::analytic ? "analytic" : "matrices";
    }
    j["model"] = std::move(m);
  }
  j["K_lq"] = designs.empty() ? json(nullptr) : matrix_json(designs[0].lq.K);
  j["L"] = designs.empty() ? json(nullptr) : matrix_json(designs[0].L);
  j["observer_poles"] =
      designs.empty() ? json(nullptr) : poles_json(text::sorted_continuous_poles(designs[0].observer_poles));
  json list = json::array();
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const design::Design& d = designs[i];
    json e;
    e["name"] = s.cases[i].name;
    e["Gamma"] = matrix_json(d.Gamma);
    e["Gamma_effective"] = matrix_json(d.Gamma_effective);
    e["K_lq"] = matrix_json(d.lq.K);
    e["L"] = matrix_json(d.L);
    e["F"] = matrix_json(d.F);
    e["G"] = d.G.size() ? matrix_json(d.G) : json(nullptr);
    e["observer_poles"] = poles_json(text::sorted_continuous_poles(d.observer_poles));
    e["closed_loop_poles"] = poles_json(text::sorted_continuous_poles(d.continuous.poles));
    e["slowest_rate"] = d.continuous.slowest_rate;
    if (d.sampled) {
      e["sampled_closed_loop_poles"] = poles_json(text::sorted_sampled_poles(d.sampled->poles));
      e["spectral_radius"] = d.sampled->spectral_radius;
      e["sampled_slowest_rate"] = d.sampled->slowest_rate;
    }
    e["checks"] = d.checks;
    e["warnings"] = d.warnings;
    list.push_back(std::move(e));
  }
  j["designs"] = std::move(list);
  return j;
}

std::string render_json(const scenario::Scenario& s, const std::vector<design::Design>& designs) {
  return report_json(s, designs).dump(2);
}

}  // namespace adrc::report

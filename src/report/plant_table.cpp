#include "adrc/report/plant_table.hpp"

#include <fmt/format.h>

#include "adrc/sim/plant_registry.hpp"

namespace adrc::report {

namespace {

std::string value_text(const sim::Parameter& p, double v) {
  if (p.is_choice()) return "\"" + p.choices.at(static_cast<std::size_t>(v)) + "\"";
  return fmt::format("{}", v);
}

std::string channel_list(const std::vector<sim::Channel>& cs) {
  std::string s;
  for (const sim::Channel& c : cs) s += (s.empty() ? "" : ", ") + ("`" + c.name + "`") + (c.unit.empty() ? "" : " [" + c.unit + "]");
  return s.empty() ? "none" : s;
}

nlohmann::json channels_json(const std::vector<sim::Channel>& cs) {
  nlohmann::json a = nlohmann::json::array();
  for (const sim::Channel& c : cs) a.push_back({{"name", c.name}, {"unit", c.unit}, {"description", c.description}});
  return a;
}

}  // namespace

std::string plants_markdown() {
  std::string out;
  for (const auto& ptr : sim::plant_registry()) {
    const sim::PlantInfo& p = *ptr;
    const sim::ParameterValues v = p.defaults();
    out += fmt::format("### `{}`\n\n{}. Source: {}.\n\n", p.name, p.description, p.reference);
    out += fmt::format("- states ({}): {}\n", p.n(), channel_list(p.states));
    out += fmt::format("- inputs ({}): {}\n", p.m(), channel_list(p.inputs));
    out += fmt::format("- outputs ({}): {}\n", p.r(), channel_list(p.outputs));
    out += fmt::format("- disturbances ({}): {}\n", p.p(), channel_list(p.disturbances));
    out += fmt::format("- measured state ({}): {}\n", p.nm(), channel_list(p.measured));
    out += fmt::format("- design model: {}\n\n", p.design_model ? "analytic, or linearized on request"
                                                               : "linearized at [plant.operating_point]");
    if (p.parameters.empty()) {
      out += "No parameters.\n\n";
      continue;
    }
    out += "| parameter | unit | default | range | meaning |\n| :--- | :--- | ---: | :--- | :--- |\n";
    for (const sim::Parameter& q : p.parameters)
      out += fmt::format("| `{}` | {} | {} | {} | {} |\n", q.name, q.unit, value_text(q, v[q.name]), q.range_text(),
                         q.description);
    out += "\n";
  }
  return out;
}

nlohmann::json plants_json() {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& ptr : sim::plant_registry()) {
    const sim::PlantInfo& p = *ptr;
    const sim::ParameterValues v = p.defaults();
    nlohmann::json params = nlohmann::json::array();
    for (const sim::Parameter& q : p.parameters) {
      nlohmann::json e = {{"name", q.name}, {"unit", q.unit}, {"description", q.description},
                          {"range", q.range_text()}, {"derived", q.derived}};
      if (q.is_choice())
        e["default"] = q.choices.at(static_cast<std::size_t>(v[q.name])), e["choices"] = q.choices;
      else
        e["default"] = v[q.name];
      params.push_back(e);
    }
    all.push_back({{"name", p.name},
                   {"description", p.description},
                   {"reference", p.reference},
                   {"parameters", params},
                   {"states", channels_json(p.states)},
                   {"inputs", channels_json(p.inputs)},
                   {"outputs", channels_json(p.outputs)},
                   {"disturbances", channels_json(p.disturbances)},
                   {"measured", channels_json(p.measured)},
                   {"analytic_model", static_cast<bool>(p.design_model)}});
  }
  return all;
}

}  // namespace adrc::report

#include "adrc/report/tune_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "adrc/studies/constraints.hpp"

namespace adrc::report {
namespace {

using json = nlohmann::ordered_json;

json number(double v) { return studies::json_number(v); }

}  // namespace

const char* tune_local_method(const studies::TuneOptions& o) { return o.constraints.empty() ? "BOBYQA" : "COBYLA"; }

json tune_json(const studies::TuneOptions& o, const studies::TuneResult& r, const std::string& wrote) {
  json j;
  j["adrc_version"] = ADRC_VERSION;
  j["scenario"] = r.history.meta.value("scenario", "");
  j["objective"] = r.objective_column;
  j["sense"] = o.maximize ? "maximize" : "minimize";
  j["subject_to"] = o.constraints;
  j["feasible"] = r.feasible;
  json vars = json::array();
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    const studies::TuneVariable& v = o.variables[i];
    vars.push_back({{"key", v.key}, {"lo", v.lo}, {"hi", v.hi}, {"log", v.log},
                    {"value", r.x.empty() ? json(nullptr) : json(r.x[i])}});
  }
  j["variables"] = vars;
  j["value"] = r.x.empty() ? json(nullptr) : number(r.objective);
  json row = json::object();
  if (r.row.rows() == 1)
    for (const studies::Column& col : r.row.all()) row[col.name] = col.kind == studies::Column::Kind::text ? json(col.texts[0]) : number(col.numbers[0]);
  j["row"] = row;
  j["evaluations"] = {{"total", r.evaluations}, {"global", r.global_evaluations}, {"local", r.local_evaluations},
                      {"failed", r.failed_evaluations}, {"infeasible", r.infeasible_evaluations}};
  j["stop"] = {{"global", "DIRECT-L: " + r.global_stop}, {"local", std::string(tune_local_method(o)) + ": " + r.local_stop}};
  if (!wrote.empty()) j["wrote"] = wrote;
  return j;
}

std::string tune_text(const studies::TuneOptions& o, const studies::TuneResult& r, const std::string& source,
                      const std::string& tuned, const std::string& history) {
  const std::string method = tune_local_method(o);
  std::string out;
  out += fmt::format("{}: {} {} over {} parameter{}{}\n", r.history.meta.value("scenario", source),
                     o.maximize ? "maximize" : "minimize", r.objective_column, o.variables.size(),
                     o.variables.size() == 1 ? "" : "s",
                     o.constraints.empty() ? "" : ", subject to " + o.constraints);
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    const studies::TuneVariable& v = o.variables[i];
    out += fmt::format("  {} = {} in [{:g}, {:g}]{}\n", v.key, r.x.empty() ? "-" : fmt::format("{:.8g}", r.x[i]),
                       v.lo, v.hi, v.log ? " (log)" : "");
  }
  if (r.feasible) {
    out += fmt::format("  {} = {:.6g}\n", r.objective_column, r.objective);
    if (!o.constraints.empty()) {
      studies::Constraints cs = studies::parse_constraints(o.constraints, "--subject-to");
      studies::check_columns(cs, r.row);
      for (const studies::Comparison& cmp : cs.items)
        for (const studies::Operand* op : {&cmp.lhs, &cmp.rhs})
          if (op->kind == studies::Operand::Kind::column)
            out += fmt::format("  {} = {:.6g}  ({})\n", op->text, r.row.at(op->text).numbers[0], cmp.source);
    }
  }
  out += fmt::format("evaluations: {} (global DIRECT-L {}: {}; local {} {}: {}); {} failed, {} infeasible\n",
                     r.evaluations, r.global_evaluations, r.global_stop, method, r.local_evaluations, r.local_stop,
                     r.failed_evaluations, r.infeasible_evaluations);
  if (r.feasible && !tuned.empty()) out += "wrote " + tuned + "\n";
  if (!history.empty()) out += "wrote " + history + "\n";
  return out;
}

}  // namespace adrc::report

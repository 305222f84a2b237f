#include "adrc/report/tune_report.hpp"

#include <cmath>

namespace adrc::report {
namespace {

using json = nlohmann::ordered_json;

json number(double v) { return studies::json_number(v); }

}  // namespace

const char* tune_local_method(const studies::TuneOptions& o) { return o.constraints.empty() ? "BOBYQA" : "COBYLA"; }

json tune_json(const studies::TuneOptions& o, const studies::TuneResult& r, const std::string& wrote) {
  json j;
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

}  // namespace adrc::report

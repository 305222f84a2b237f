#include "adrc/report/pareto_report.hpp"

#include <utility>

namespace adrc::report {

nlohmann::ordered_json pareto_json(const studies::ResultTable& t, const studies::ParetoResult& r, const std::string& source,
                                   const std::string& figure) {
  using json = nlohmann::ordered_json;
  json j;
  j["adrc_version"] = ADRC_VERSION;
  j["source"] = source;
  if (t.meta.contains("scenario")) j["scenario"] = t.meta["scenario"];
  json objectives = json::array();
  for (const auto& o : r.objectives)
    objectives.push_back({{"column", o.column}, {"sense", o.maximize ? "maximize" : "minimize"}});
  j["objectives"] = objectives;
  j["where"] = r.where.empty() ? json(nullptr) : json(r.where.expr);
  j["subject_to"] = r.subject_to.empty() ? json(nullptr) : json(r.subject_to.expr);
  j["rows"] = r.rows;
  j["candidates"] = r.candidates.size();
  j["dominated"] = r.dominated.size();
  json rejected = {{"total", r.rejected.size()},
                   {"not_ok", r.count(studies::Rejection::status)},
                   {"where", r.count(studies::Rejection::where)},
                   {"subject_to", r.count(studies::Rejection::subject_to)},
                   {"objective_missing", r.count(studies::Rejection::objective)}};
  for (const auto& [why, key] : {std::pair{studies::Rejection::where, "where_by_comparison"},
                                 std::pair{studies::Rejection::subject_to, "subject_to_by_comparison"}}) {
    const auto& cs = why == studies::Rejection::where ? r.where : r.subject_to;
    const auto by = r.count_by_comparison(why);
    json list = json::array();
    for (std::size_t k = 0; k < by.size(); ++k) list.push_back({{"comparison", cs.items[k].source}, {"rows", by[k]}});
    rejected[key] = list;
  }
  j["rejected"] = rejected;
  j["knee"] = r.knee;
  j["front_rows"] = r.front;
  j["front"] = to_json(t.select(r.front))["rows"];
  if (!figure.empty()) j["figure"] = figure;
  return j;
}

}  // namespace adrc::report

// The report of a sweep (docs/sweeps.md): its points and rows, how many
// failed, by status, with the first reason of each.
#include <fmt/format.h>

#include "adrc/report/study_kinds.hpp"
#include "adrc/studies/points.hpp"

namespace adrc::report {

StudyReport sweep_report(const studies::ResultTable& t, const studies::StudyArgs&) {
  const auto fails = studies::failures(t);
  std::size_t failed = 0;
  for (const auto& f : fails) failed += f.rows;
  const std::size_t points = t.meta["last"].get<std::size_t>() - t.meta["first"].get<std::size_t>();
  StudyReport r;
  r.text = fmt::format("{}: {} points, {} rows: {} ok, {} failed\n", t.meta["scenario"].get<std::string>(), points,
                       t.rows(), t.rows() - failed, failed);
  r.json = {{"adrc_version", ADRC_VERSION}, {"scenario", t.meta["scenario"]}, {"points", points}, {"rows", t.rows()}, {"ok", t.rows() - failed},
            {"failed", failed}, {"failures", nlohmann::ordered_json::array()}};
  for (const auto& f : fails) {
    r.text += fmt::format("  {}: {} rows, e.g. {}\n", f.status, f.rows, f.first_reason);
    r.json["failures"].push_back({{"status", f.status}, {"rows", f.rows}, {"first_reason", f.first_reason}});
  }
  return r;
}

}  // namespace adrc::report

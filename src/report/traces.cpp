#include "adrc/report/traces.hpp"

#include <fmt/format.h>

#include <cctype>

namespace adrc::report {

std::string trace_csv(const sim::Trace& tr) {
  fmt::memory_buffer b;
  const auto idx = [](const char* base, std::size_t i, std::size_t n) {
    return n == 1 ? std::string(base) : fmt::format("{}{}", base, i + 1);
  };
  fmt::format_to(std::back_inserter(b), "t");
  const bool tracking = !tr.v.empty();  // the reference's columns only when there is one
  for (std::size_t i = 0; i < tr.ny; ++i) fmt::format_to(std::back_inserter(b), ",{}", idx("y", i, tr.ny));
  if (tracking)
    for (std::size_t i = 0; i < tr.ny; ++i) fmt::format_to(std::back_inserter(b), ",{}", idx("v", i, tr.ny));
  for (std::size_t i = 0; i < tr.ny; ++i) fmt::format_to(std::back_inserter(b), ",{}", idx("e", i, tr.ny));
  for (std::size_t i = 0; i < tr.ne; ++i) fmt::format_to(std::back_inserter(b), ",ehat{}", i + 1);
  for (std::size_t i = 0; i < tr.nu; ++i) fmt::format_to(std::back_inserter(b), ",{}", idx("u", i, tr.nu));
  for (std::size_t i = 0; i < tr.nd; ++i) fmt::format_to(std::back_inserter(b), ",{}", idx("d", i, tr.nd));
  fmt::format_to(std::back_inserter(b), ",saturated\n");
  for (std::size_t k = 0; k < tr.size(); ++k) {
    fmt::format_to(std::back_inserter(b), "{:.9g}", tr.t[k]);
    for (std::size_t i = 0; i < tr.ny; ++i) fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.y_at(k, i));
    if (tracking)
      for (std::size_t i = 0; i < tr.ny; ++i) fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.v_at(k, i));
    for (std::size_t i = 0; i < tr.ny; ++i)
      fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.y_at(k, i) - tr.v_at(k, i));
    for (std::size_t i = 0; i < tr.ne; ++i) fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.ehat_at(k, i));
    for (std::size_t i = 0; i < tr.nu; ++i) fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.u_at(k, i));
    for (std::size_t i = 0; i < tr.nd; ++i) fmt::format_to(std::back_inserter(b), ",{:.9g}", tr.d_at(k, i));
    fmt::format_to(std::back_inserter(b), ",{}\n", tr.saturated[k] ? 1 : 0);
  }
  return fmt::to_string(b);
}

std::string slug(const std::string& name) {
  std::string s;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.')
      s += c;
    else if (!s.empty() && s.back() != '_')
      s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s.empty() ? "case" : s;
}

std::string trace_path(const studies::ScenarioRun& run, const studies::Cell& c) {
  return "traces/" + slug(run.scenario.name) + "/" + slug(run.scenario.cases[c.gamma].name) + "__" +
         slug(run.scenario.simulation->disturbances[c.disturbance].name) + ".csv";
}

}  // namespace adrc::report

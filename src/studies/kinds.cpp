#include "adrc/studies/kinds.hpp"

#include <stdexcept>

#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/sweep.hpp"

namespace adrc::studies {
namespace {

std::size_t sweep_points(std::string_view text, const std::string& source) {
  return scenario::point_count(scenario::parse_sweep_table(text, source));
}
ResultTable sweep_run(std::string_view text, const std::string& source, const StudyOptions& o) {
  return run_sweep(text, source, scenario::parse_sweep_table(text, source), o);
}
std::size_t robust_points_of(std::string_view text, const std::string& source) {
  return robust_spec(text, source, {}).samples;
}
ResultTable robust_run(std::string_view text, const std::string& source, const StudyOptions& o) {
  return run_robust(text, source, robust_spec(text, source, {}), o);
}

}  // namespace

const std::vector<StudyKind>& study_kinds() {
  static const std::vector<StudyKind> all = {
      {"sweep", "point", "points", "[sweep]", &sweep_points, &sweep_run},
      {"robust", "sample", "samples", "[uncertainty]", &robust_points_of, &robust_run},
  };
  return all;
}

const StudyKind& study_kind(std::string_view name) {
  std::string known;
  for (const StudyKind& k : study_kinds()) {
    if (k.name == name) return k;
    known += (known.empty() ? "" : ", ") + std::string(k.name);
  }
  throw std::invalid_argument("unknown study kind \"" + std::string(name) + "\"; the kinds are " + known);
}

std::string_view study_unit(std::string_view index) {
  for (const StudyKind& k : study_kinds())
    if (k.index == index) return k.unit;
  return "points";
}

}  // namespace adrc::studies

// The sweep kernel: the points of a [sweep] table or of --vary axes
// (scenario/sweep_spec.hpp), each the scenario with the point's numbers set.
#include "adrc/studies/sweep.hpp"

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/studies/kernel.hpp"
#include "adrc/studies/points.hpp"

namespace adrc::studies {
namespace {

// The parameters' spec: the --vary axes (combined as --combine says), or the file's [sweep] table.
scenario::SweepSpec spec_of(std::string_view text, const std::string& source, const StudyArgs& args) {
  const std::string combine = args.text("combine", "product");
  if (combine != "product" && combine != "zip")
    throw scenario::ScenarioError("sweep: combine \"" + combine + "\": expected \"product\" or \"zip\"");
  if (!args.given("vary")) return scenario::parse_sweep_table(text, source);
  scenario::SweepSpec spec;
  for (const std::string& v : args.texts("vary")) spec.axes.push_back(scenario::parse_vary(v));
  spec.combine = combine == "zip" ? scenario::SweepSpec::Combine::zip : scenario::SweepSpec::Combine::product;
  return spec;
}

std::size_t points(std::string_view text, const std::string& source, const StudyArgs& args) {
  return scenario::point_count(spec_of(text, source, args));
}

ResultTable run(std::string_view text, const std::string& source, const StudyArgs& args, const StudyOptions& o) {
  return run_sweep(text, source, spec_of(text, source, args), o);
}

}  // namespace

ResultTable run_sweep(std::string_view text, const std::string& source, const scenario::SweepSpec& spec,
                      const StudyOptions& o) {
  const scenario::Scenario base = scenario::parse_scenario(text, source);
  PointSet ps;
  ps.count = scenario::point_count(spec);
  scenario::check_keys(spec, text, source);
  for (const scenario::SweepAxis& a : spec.axes) ps.keys.push_back(a.key);
  ps.at = [&spec](std::size_t i) { return scenario::sweep_point(spec, i); };
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const scenario::SweepAxis& a : spec.axes)
    axes.push_back({{"key", a.key}, {"spec", a.spec}, {"values", a.values.size()}});
  ps.meta["axes"] = axes;
  ps.meta["combine"] = spec.combine == scenario::SweepSpec::Combine::zip ? "zip" : "product";
  return run_points(text, source, base, ps, o);
}

const StudyKernel& sweep_kernel() {
  using T = StudyParameter::Type;
  static const StudyKernel k{
      "sweep", "point", "points", "[sweep]", "sweep",
      "Run the scenario at every point of a parameter sweep (--vary, or its [sweep] table): design, loop analysis "
      "and simulation of each point, one row per point, Gamma case and disturbance case (docs/sweeps.md)",
      {{"vary", T::texts,
        "KEY=SPEC: a numeric path of the file and its values, LO..HI:N[:log] or v1,v2,... (repeatable; replaces the "
        "file's [sweep] table)"},
       {"combine", T::text, "how the --vary axes combine: product or zip", "product"}},
      {},
      &points,
      &run};
  return k;
}

}  // namespace adrc::studies

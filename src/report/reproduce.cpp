#include "adrc/report/reproduce.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "adrc/report/figures.hpp"
#include "adrc/report/paper_scenarios.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/report/tables.hpp"
#include "adrc/report/traces.hpp"

namespace adrc::report {
namespace {

scenario::Scenario load(const ReproduceOptions& o, const std::string& name) {
  if (!o.scenario_dir.empty())
    return scenario::load_scenario((std::filesystem::path(o.scenario_dir) / (name + ".toml")).string());
  for (const EmbeddedScenario& e : paper_scenarios())
    if (e.name == name) return scenario::parse_scenario(e.text, "scenarios/" + name + ".toml");
  throw scenario::ScenarioError("the compiled-in scenario " + name + " is missing (build error)");
}

// Table 3 is keyed by row name only (one disturbance case); the peak tilt of
// Fig. 5 goes with each row.
nlohmann::json table3(const studies::ScenarioRun& iwp) {
  nlohmann::json j = nlohmann::json::object();
  const nlohmann::json iae = comparison_json(iwp, "iae"), peak = comparison_json(iwp, "peak_abs_e");
  for (const auto& [dist, rows] : iae.items())
    for (const auto& [gamma, v] : rows.items()) {
      j[gamma] = v;
      if (peak.contains(dist) && peak[dist].contains(gamma)) j[gamma]["peak_tilt"] = peak[dist][gamma];
    }
  return j;
}

std::string section(const std::string& title, const std::string& body) { return title + "\n" + body + "\n"; }

}  // namespace

Reproduction reproduce(const ReproduceOptions& o) {
  const scenario::Scenario cs = load(o, "paper_case_study"), iwp = load(o, "paper_iwp");
  const std::size_t total = studies::simulation_count(cs) + studies::simulation_count(iwp);
  std::size_t done = 0;
  const auto step = [&](std::size_t, std::size_t, const std::string& what) {
    if (o.progress) o.progress(done, total, what);
    ++done;
  };
  const bool record = !o.out.empty();
  // The output folder is checked (and its staging folder made) before the runs.
  std::optional<StagedDir> dir;
  if (record) dir.emplace(o.out);
  Reproduction r;
  r.case_study = studies::run_scenario(cs, record, step);
  r.iwp = studies::run_scenario(iwp, record, step);
  if (o.progress) o.progress(done, total, "done");

  r.json["adrc_version"] = ADRC_VERSION;
  r.json["table1"] = comparison_json(r.case_study, "iae");
  r.json["table3"] = table3(r.iwp);

  const std::string t1 = "Table 1: IAE of the case study (" + cs.source + "), paper vs ours";
  const std::string t3 = "Table 3: IAE of the inertia wheel pendulum (" + iwp.source + "), paper vs ours";
  const std::string pk = "Fig. 5: peak |tilt| [rad] (paper: read off the figure, approximate)";
  const std::string r2 = "Remark 2: convergence (slowest closed-loop mode) against IAE and control effort";
  r.text = section(t1, comparison_text(r.case_study, "iae", "")) + section(t3, comparison_text(r.iwp, "iae", "")) +
           section(pk, comparison_text(r.iwp, "peak_abs_e", "")) +
           section(r2 + ", case study", tradeoff_text(r.case_study)) +
           section(r2 + ", IWP", tradeoff_text(r.iwp)) +
           "diff = 100 (ours - paper) / paper; ratio = value / the conventional row's. Every choice and every\n"
           "difference is explained in docs/reproduction.md.\n";
  r.markdown = "# adrc reproduce: Kang, Paek & Rim (2022)\n\n"
               "Every modelling choice and every difference from the paper is explained in the project's\n"
               "`docs/reproduction.md`. Traces: `traces/`. Figures: `fig1.png` (case study, pulse), `fig2.png`\n"
               "(case study, 2 sin t), `fig5.png` (IWP, torque pulse); `gnuplot figures.gp` re-renders them.\n\n" +
               comparison_markdown(r.case_study, "iae", t1) + "\n" + comparison_markdown(r.iwp, "iae", t3) + "\n" +
               comparison_markdown(r.iwp, "peak_abs_e", pk) + "\n### " + r2 + ", case study\n\n" +
               tradeoff_markdown(r.case_study) + "\n### " + r2 + ", IWP\n\n" + tradeoff_markdown(r.iwp) +
               "\n![Fig. 1](fig1.png)\n\n![Fig. 2](fig2.png)\n\n![Fig. 5](fig5.png)\n";

  if (!dir) return r;
  dir->write("README.md", r.markdown);
  dir->write("tables.json", r.json.dump(2) + "\n");
  for (const studies::ScenarioRun* run : {&r.case_study, &r.iwp})
    for (const studies::Cell& c : run->cells) dir->write(trace_path(*run, c), trace_csv(c.result.trace));
  if (o.figures) {
    const double cs_T = cs.simulation->options.T;
    render_figures(*dir, {{"fig1.png", "Fig. 1: case study, d(t) = 1 for 0.1 <= t < 0.5", &r.case_study, "pulse",
                          std::min(cs_T, 3.0), "y = e_1", "u"},
                         {"fig2.png", "Fig. 2: case study, d(t) = 2 sin t", &r.case_study, "sin", cs_T, "y = e_1", "u"},
                         {"fig5.png", "Fig. 5: inertia wheel pendulum, torque pulse on the body", &r.iwp, "pulse",
                          0.0, "tilt {/Symbol q} [rad]", "u = wheel acceleration command [rad/s^2]"}});
  }
  dir->commit();
  return r;
}

}  // namespace adrc::report

// adrc: the command-line tool. Thin: parse the arguments, call the library,
// print. The whole output is built in memory and printed at the end, so an
// error never leaves a partial report (or partial JSON) on stdout.
//
// Exit codes: 0 success; 2 bad input (scenario or design error, missing file,
// usage error); 3 every row of a sweep failed; 130 interrupted (SIGINT or
// SIGTERM during a sweep); 1 anything unexpected.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "adrc/design/error.hpp"
#include "adrc/report/design_report.hpp"
#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/report/plant_table.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/report/reproduce.hpp"
#include "adrc/report/figures.hpp"
#include "adrc/report/loop_figures.hpp"
#include "adrc/studies/run.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/report/tables.hpp"
#include "adrc/report/traces.hpp"
#include "adrc/studies/shard.hpp"
#include "adrc/studies/sweep.hpp"
#include "cli_common.hpp"
#include "pareto_command.hpp"
#include "robust_command.hpp"
#include "tune_command.hpp"

// The project version (CMakeLists.txt project(VERSION)); a CLI test checks
// that the two agree.
// ADRC_VERSION comes from the project version (apps/adrc/CMakeLists.txt).

namespace {

using cli::error;
using cli::kAllFailed;
using cli::kBadInput;
using cli::kInterrupted;
using cli::kUnexpected;
using cli::write_table;

// `design --emit-header OUT.h [--case NAME]`: one Gamma case as a C++14 header for the core.
struct EmitArgs {
  std::string out, case_name;
  bool use_double = false;
  bool fixed_point = false;  // the fixed-point core (emit_fixed_header.hpp)
  adrc::codegen::HeaderOptions opt;
};

int run_emit_header(const std::string& file, EmitArgs& a) {
  const adrc::scenario::Scenario s = adrc::scenario::load_scenario(file);
  const adrc::scenario::GammaCase& c = adrc::scenario::find_case(s, a.case_name);
  const adrc::design::Design d = adrc::scenario::design_case(s, c);
  a.opt.scalar = a.use_double ? adrc::codegen::HeaderScalar::float64 : adrc::codegen::HeaderScalar::float32;
  a.opt.generator = std::string("adrc ") + ADRC_VERSION;
  adrc::scenario::write_text_file(a.out, a.fixed_point ? adrc::codegen::emit_fixed_header(s, c, d, a.opt)
                                                 : adrc::codegen::emit_header(s, c, d, a.opt));
  std::cout << "wrote " << a.out << ": Gamma case \"" << c.name << "\", Ts = " << d.eso->Ts
            << " s, sampled spectral radius " << d.sampled->spectral_radius << "\n"
            << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

int run_design(const std::string& file, bool json) {
  const adrc::scenario::Scenario s = adrc::scenario::load_scenario(file);
  const auto designs = adrc::scenario::design_all(s);
  const std::string out =
      json ? adrc::report::render_json(s, designs) + "\n" : adrc::report::render_text(s, designs);
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

// Progress on stderr, one line per simulation (stdout stays the report).
void progress(std::size_t done, std::size_t total, const std::string& what) {
  if (what == "done")
    std::cerr << "adrc: " << total << " simulations done\n";
  else
    std::cerr << "adrc: [" << done + 1 << "/" << total << "] " << what << "\n";
}

// `run FILE [--csv DIR] [--out DIR] [--json]`: every Gamma case under every
// disturbance case. --out writes the traces and one figure per disturbance
// case (output 0 and input 0, one curve per Gamma case).
int run_run(const std::string& file, const std::string& csv_dir, const std::string& out_dir, bool json) {
  adrc::scenario::Scenario s = adrc::scenario::load_scenario(file);
  const bool record = !csv_dir.empty() || !out_dir.empty();
  if (record && s.simulation && s.simulation->options.record_every == 0) s.simulation->options.record_every = 1;
  std::optional<adrc::report::StagedDir> csv, out;  // checked before the runs
  if (!csv_dir.empty()) csv.emplace(csv_dir);
  if (!out_dir.empty()) out.emplace(out_dir);
  const adrc::studies::ScenarioRun run = adrc::studies::run_scenario(s, record, progress);
  for (auto* dir : {csv ? &*csv : nullptr, out ? &*out : nullptr})
    if (dir)
      for (const auto& c : run.cells) dir->write(adrc::report::trace_path(run, c), adrc::report::trace_csv(c.result.trace));
  if (out) {
    const adrc::sim::PlantInfo& truth = s.simulation->plant.plant();
    const auto label = [](const adrc::sim::Channel& c, const char* what) {
      return std::string(what) + " " + adrc::report::plain_text(c.name + (c.unit.empty() ? "" : " [" + c.unit + "]"));
    };
    std::vector<adrc::report::FigureSpec> figs;
    for (const auto& d : s.simulation->disturbances)
      figs.push_back({adrc::report::slug(d.name) + ".png", adrc::report::plain_text(s.name + ": d = " + d.name), &run,
                      d.name, 0,
                      label(truth.outputs.at(0), "y ="), label(truth.inputs.at(0), "u =")});
    adrc::report::render_figures(*out, figs);
  }
  if (csv) csv->commit();
  if (out) out->commit();
  const std::string text = json ? adrc::report::metrics_json(run).dump(2) + "\n" : adrc::report::metrics_text(run);
  std::cout << text << std::flush;
  if (csv && !json) std::cout << "traces written to " << csv_dir << "\n" << std::flush;
  if (out && !json) std::cout << "traces and figures written to " << out_dir << "\n" << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

// `reproduce [--json] [--out DIR] [--no-figures] [--scenarios DIR]`.
int run_reproduce(const adrc::report::ReproduceOptions& o, bool json) {
  const adrc::report::Reproduction r = adrc::report::reproduce(o);
  std::string out = json ? r.json.dump(2) + "\n" : r.text;
  if (!json && !o.out.empty()) out += "Report written to " + o.out + "/ (README.md, tables.json, traces/, " +
                                      (o.figures ? "fig1.png, fig2.png, fig5.png)\n" : "no figures)\n");
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

// `analyze FILE [--case NAME] [--json] [--out DIR]`: margins, sensitivity
// peaks, noise and disturbance gains of each Gamma case's linear loop; --out
// writes the frequency responses (CSV) and the Bode, Nyquist and sensitivity
// figures into DIR, atomically (report/loop_figures.hpp).
int run_analyze(const std::string& file, const std::string& case_name, bool json, const std::string& out_dir) {
  const adrc::scenario::Scenario s = adrc::scenario::load_scenario(file);
  std::optional<adrc::report::StagedDir> dir;  // checked before the analysis
  if (!out_dir.empty()) dir.emplace(out_dir);
  const auto cases = adrc::studies::analyze_scenario(s, case_name);
  if (dir) {
    adrc::report::write_loop_figures(*dir, s, cases);
    dir->commit();
  }
  std::string out =
      json ? adrc::report::analysis_json(s, cases).dump(2) + "\n" : adrc::report::analysis_text(s, cases);
  if (dir && !json) out += "figures and data written to " + out_dir + "\n";
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

// `sweep FILE [--vary KEY=SPEC ...] [--combine zip] [--case C] [--disturbance D]
// [--no-analysis] [--no-simulation] [--jobs N] [--csv F] [--json F] [--quiet]`:
// the scenario at every point of --vary (or of its [sweep] table); the result
// table goes to F atomically ("-": stdout). SIGINT/SIGTERM stop the sweep and
// nothing is written.
struct SweepArgs {
  std::vector<std::string> vary;
  std::string combine = "product", csv, json, shard;
  bool no_analysis = false, no_simulation = false, quiet = false;
  adrc::studies::SweepOptions opt;
};


int run_sweep(const std::string& file, SweepArgs& a) {
  const std::string text = adrc::scenario::read_text_file(file);
  adrc::scenario::SweepSpec spec;
  if (a.vary.empty()) {
    spec = adrc::scenario::parse_sweep_table(text, file);
  } else {
    for (const std::string& v : a.vary) spec.axes.push_back(adrc::scenario::parse_vary(v));
  }
  if (a.combine != "product" && a.combine != "zip")
    return error("--combine \"" + a.combine + "\": expected \"product\" or \"zip\"", kBadInput);
  if (!a.vary.empty()) spec.combine = a.combine == "zip" ? adrc::scenario::SweepSpec::Combine::zip
                                                          : adrc::scenario::SweepSpec::Combine::product;
  adrc::studies::ResultTable t;
  int code = 0;
  const cli::StudyRun how{"sweep", "points", a.shard, !a.no_analysis, !a.no_simulation, a.quiet};
  if (!cli::run_study(how, adrc::scenario::point_count(spec), a.opt,
                      [&](const adrc::studies::SweepOptions& o) { return adrc::studies::run_sweep(text, file, spec, o); },
                      t, code))
    return code;
  std::string out = write_table(t, a.csv, a.json);
  const auto fails = adrc::studies::failures(t);
  std::size_t failed = 0;
  for (const auto& f : fails) failed += f.rows;
  std::string summary = t.meta["scenario"].get<std::string>() + ": " + std::to_string(t.meta["last"].get<std::size_t>() -
      t.meta["first"].get<std::size_t>()) + " points, " + std::to_string(t.rows()) + " rows: " +
      std::to_string(t.rows() - failed) + " ok, " + std::to_string(failed) + " failed\n";
  for (const auto& f : fails)
    summary += "  " + f.status + ": " + std::to_string(f.rows) + " rows, e.g. " + f.first_reason + "\n";
  for (const std::string* p : {&a.csv, &a.json})
    if (!p->empty() && *p != "-") summary += "wrote " + *p + "\n";
  const bool all_failed = t.rows() > 0 && failed == t.rows();
  if (a.csv == "-" || a.json == "-")
    std::cerr << summary;  // stdout is the table
  else
    out += summary;
  std::cout << out << std::flush;
  if (!std::cout) return error("cannot write to stdout", kUnexpected);
  return all_failed ? error("every row of the sweep failed (reasons above)", kAllFailed) : 0;
}

// `merge FILES... [--csv F] [--json F] [--points N]`: the tables of a sweep's
// shards as one (studies/shard.hpp); byte for byte the unsharded table.
int run_merge(const std::vector<std::string>& files, const std::string& csv, const std::string& json_out,
              std::size_t points) {
  std::vector<adrc::studies::ResultTable> tables;
  for (const std::string& f : files) tables.push_back(adrc::studies::read_table(adrc::scenario::read_text_file(f, "result table"), f));
  const adrc::studies::ResultTable t = adrc::studies::merge_tables(tables, files, points);
  std::string out = write_table(t, csv, json_out);
  if (csv != "-" && json_out != "-") {
    out += "merged " + std::to_string(files.size()) + " tables: " + std::to_string(t.rows()) + " rows\n";
    for (const std::string* p : {&csv, &json_out})
      if (!p->empty()) out += "wrote " + *p + "\n";
  }
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

// `plants [--json]`: the builtin plants of the registry (docs/scenarios.md holds the same text).
int run_plants(bool json) {
  const std::string out = json ? adrc::report::plants_json().dump(2) + "\n" : adrc::report::plants_markdown();
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "adrc: Active Disturbance Rejection Control design, after Kang, Paek & Rim (2022),\n"
      "\"A Novel Design of Disturbance Compensator in ADRC\".",
      "adrc"};
  app.set_version_flag("--version", std::string("adrc ") + ADRC_VERSION);
  app.require_subcommand(1);

  std::string file;
  bool json = false;
  CLI::App* design = app.add_subcommand(
      "design",
      "Design every Gamma case of a scenario file: K_LQ, L, F (G), observer and closed-loop poles, checks "
      "and warnings");
  design->add_option("FILE", file, "scenario file (TOML, see docs/scenarios.md)")->required();
  design->add_flag("--json", json, "print one JSON object instead of text");
  EmitArgs emit;
  CLI::Option* emit_opt = design->add_option(
      "--emit-header", emit.out, "write one Gamma case's sampled gains as a C++14 header for the runtime core");
  emit_opt->excludes("--json");
  design->add_option("--case", emit.case_name, "the Gamma case for --emit-header (needed if there are several)")
      ->needs(emit_opt);
  design->add_flag("--double", emit.use_double, "--emit-header: double instead of float")->needs(emit_opt);
  design->add_flag("--fixed-point", emit.fixed_point,
                   "--emit-header: the int32 fixed-point core (Q formats from the limits and --y-min/--y-max; "
                   "docs/fixed_point.md)")
      ->needs(emit_opt)
      ->excludes("--double");
  design->add_option("--y-min", emit.opt.y_min, "--emit-header: valid measurement range, one per output")
      ->delimiter(',')->needs(emit_opt);
  design->add_option("--y-max", emit.opt.y_max, "--emit-header: see --y-min")->delimiter(',')->needs(emit_opt);
  design->add_option("--x-min", emit.opt.x_min, "--emit-header: valid measured-state range, one per state")
      ->delimiter(',')->needs(emit_opt);
  design->add_option("--x-max", emit.opt.x_max, "--emit-header: see --x-min")->delimiter(',')->needs(emit_opt);

  std::string csv_dir;
  bool run_json = false;
  CLI::App* run = app.add_subcommand(
      "run", "Simulate every Gamma case of a scenario under each disturbance of its [simulation] table and print "
             "the metrics (IAE, ISE, ITAE, peak |e|, settling time, int |u|, int u^2, max |u|, saturation)");
  run->add_option("FILE", file, "scenario file with a [simulation] table (docs/scenarios.md)")->required();
  run->add_option("--csv", csv_dir, "write the traces (t, y, e, ehat, u, d, saturated) as CSV files into DIR");
  std::string run_out;
  run->add_option("--out", run_out,
                  "write the traces and one PNG per disturbance case (output and input, one curve per Gamma "
                  "case; gnuplot) into DIR, atomically");
  run->add_flag("--json", run_json, "print the metrics as one JSON object");

  adrc::report::ReproduceOptions repro;
  repro.out = "adrc-report";
  repro.progress = progress;
  bool repro_json = false, no_figures = false, no_write = false;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's Tables 1 and 3 and Figs. 1, 2 and 5: print the tables (paper, ours, difference) and "
      "write a report folder");
  reproduce->add_flag("--json", repro_json,
                      "print {\"table1\": {\"sin\": ..., \"pulse\": ...}, \"table3\": ...} instead of the tables");
  reproduce->add_option("--out", repro.out, "the report folder (written atomically)")->capture_default_str();
  reproduce->add_flag("--no-figures", no_figures, "do not render the PNGs (no gnuplot needed)");
  reproduce->add_flag("--no-write", no_write, "print only; write no report folder");
  reproduce->add_option("--scenarios", repro.scenario_dir,
                        "read paper_case_study.toml and paper_iwp.toml from DIR instead of the built-in copies");

  std::string analyze_case;
  bool analyze_json = false;
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "Analyse each Gamma case's linear loop in the frequency domain, continuous and sampled: gain, phase, delay "
      "and disk margins, Ms, Mt, the noise -> u and d -> y gains, the bandwidth");
  analyze->add_option("FILE", file, "scenario file (TOML, see docs/scenarios.md)")->required();
  analyze->add_option("--case", analyze_case, "only this Gamma case");
  analyze->add_flag("--json", analyze_json, "print one JSON object instead of text");
  std::string analyze_out;
  analyze->add_option("--out", analyze_out,
                      "write the frequency responses (CSV) and the Bode, Nyquist and sensitivity figures (PNG, "
                      "gnuplot) of each loop into DIR, atomically");

  bool plants_json = false;
  CLI::App* plants = app.add_subcommand(
      "plants", "List the builtin plants ([plant] builtin = ...): channels, parameters with units, defaults and "
                "ranges (Markdown)");
  plants->add_flag("--json", plants_json, "print one JSON array instead");

  SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run the scenario at every point of a parameter sweep (--vary, or its [sweep] table): design, loop analysis "
      "and simulation of each point, one row per point, Gamma case and disturbance case (docs/sweeps.md)");
  sweep->add_option("FILE", file, "scenario file (TOML, see docs/scenarios.md)")->required();
  sweep->add_option("--vary", sweep_args.vary,
                    "KEY=SPEC: a numeric path of the file and its values, LO..HI:N[:log] or v1,v2,... "
                    "(repeatable; replaces the file's [sweep] table)");
  sweep->add_option("--combine", sweep_args.combine, "how the --vary axes combine: product or zip")
      ->capture_default_str();
  sweep->add_option("--case", sweep_args.opt.case_name, "only this Gamma case");
  sweep->add_option("--disturbance", sweep_args.opt.disturbance, "only this disturbance case");
  sweep->add_flag("--no-analysis", sweep_args.no_analysis, "skip the loop analysis (margins, peaks, noise gains)");
  sweep->add_flag("--no-simulation", sweep_args.no_simulation, "skip the simulation (time-domain metrics)");
  sweep->add_option("--jobs,-j", sweep_args.opt.jobs, "threads (default: all cores)");
  sweep->add_option("--csv", sweep_args.csv, "write the result table as CSV to this file (- for stdout)");
  sweep->add_option("--json", sweep_args.json, "write the result table as JSON to this file (- for stdout)");
  sweep->add_flag("--quiet,-q", sweep_args.quiet, "no progress on stderr");
  sweep->add_option("--cache", sweep_args.opt.cache,
                    "keep each finished point's rows in this folder, keyed by a hash of its resolved scenario; a "
                    "re-run (after a crash, or sharing points) reads them instead of computing them again");
  sweep->add_option("--shard", sweep_args.shard,
                    "K/N: run only shard K (from 0) of N, points [K P / N, (K + 1) P / N); `adrc merge` joins the "
                    "shards' tables (docs/scaling.md)");

  std::vector<std::string> merge_files;
  std::string merge_csv, merge_json;
  std::size_t merge_points = 0;
  CLI::App* merge = app.add_subcommand(
      "merge", "Join the result tables of a sweep's shards (adrc sweep --shard K/N) into the table of the whole sweep");
  merge->add_option("FILES", merge_files, "the shards' tables (CSV or JSON, any order)")->required();
  merge->add_option("--csv", merge_csv, "write the merged table as CSV to this file (- for stdout)");
  merge->add_option("--json", merge_json, "write the merged table as JSON to this file (- for stdout)");
  merge->add_option("--points", merge_points,
                    "the sweep's number of points, to check that no shard is missing (JSON tables carry it)");

  ParetoCommand& pareto = add_pareto_command(app);
  TuneCommand& tune = add_tune_command(app);
  RobustCommand& robust = add_robust_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return error(std::string(e.what()) + "\nRun with --help for more information.", kBadInput);
  }

  try {
    if (design->parsed()) return emit_opt->count() ? run_emit_header(file, emit) : run_design(file, json);
    if (run->parsed()) return run_run(file, csv_dir, run_out, run_json);
    if (plants->parsed()) return run_plants(plants_json);
    if (sweep->parsed()) return run_sweep(file, sweep_args);
    if (merge->parsed()) return run_merge(merge_files, merge_csv, merge_json, merge_points);
    if (pareto_parsed(pareto)) return run_pareto_command(pareto);
    if (tune_parsed(tune)) return run_tune_command(tune);
    if (robust_parsed(robust)) return run_robust_command(robust);
    if (analyze->parsed()) return run_analyze(file, analyze_case, analyze_json, analyze_out);
    if (reproduce->parsed()) {
      repro.figures = !no_figures;
      if (no_write) repro.out.clear();
      return run_reproduce(repro, repro_json);
    }
    return error("no subcommand given", kBadInput);
  } catch (const adrc::scenario::ScenarioError& e) {
    return error(e.what(), kBadInput);
  } catch (const adrc::design::DesignError& e) {
    return error(e.what(), kBadInput);
  } catch (const adrc::report::OutputError& e) {
    return error(e.what(), kBadInput);
  } catch (const adrc::studies::TableError& e) {
    return error(e.what(), kBadInput);
  } catch (const std::exception& e) {
    return error(std::string("unexpected: ") + e.what(), kUnexpected);
  } catch (...) {
    return error("unexpected exception", kUnexpected);
  }
}

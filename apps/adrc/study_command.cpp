#include "study_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include "adrc/scenario/text_file.hpp"
#include "cli_common.hpp"

namespace cli {
namespace {

using Type = adrc::studies::StudyParameter::Type;

std::string flag_of(std::string_view name) {
  std::string f = "--" + std::string(name);
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

// An integer (>= 1 for a count), in 64 bits: CLI11's message on anything else.
CLI::Validator integer_check(bool positive) {
  return CLI::Validator(
      [positive](std::string& v) -> std::string {
        const bool digits = !v.empty() && v.size() <= 20 && v.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || (v.size() == 20 && v > "18446744073709551615"))
          return "expected an integer >= " + std::string(positive ? "1" : "0") + ", got \"" + v + "\"";
        if (positive && v.find_first_not_of('0') == std::string::npos) return "expected an integer >= 1, got " + v;
        return "";
      },
      "");
}

}  // namespace

void StudyCommand::add_study(CLI::App& sub, const std::string& file_help) {
  sub.add_option("FILE", file_, file_help)->required();
  const auto& params = kind_.kernel.parameters;
  values_.resize(params.size());
  lists_.resize(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const adrc::studies::StudyParameter& p = params[i];
    const std::string help(p.help);
    CLI::Option* o = p.type == Type::texts ? sub.add_option(flag_of(p.name), lists_[i], help)
                                           : sub.add_option(flag_of(p.name), values_[i], help);
    if (!p.default_text.empty()) o->default_str(std::string(p.default_text));
    if (p.type == Type::count || p.type == Type::integer)
      o->check(integer_check(p.type == Type::count))->type_name(p.type == Type::count ? "N" : "UINT");
    given_.push_back(o);
  }
  sub.add_option("--case", opt_.case_name, "only this Gamma case");
  sub.add_option("--disturbance", opt_.disturbance, "only this disturbance case");
  sub.add_flag("--no-analysis", no_analysis_, "skip the loop analysis (margins, peaks, noise gains)");
  sub.add_flag("--no-simulation", no_simulation_, "skip the simulation (time-domain metrics)");
  sub.add_option("--jobs,-j", opt_.jobs, "threads (default: all cores)");
  sub.add_flag("--quiet,-q", quiet_, "no progress on stderr");
  const std::string unit(kind_.kernel.unit), one = unit.substr(0, unit.size() - 1);
  sub.add_option("--cache", opt_.cache,
                 "keep each finished " + one + "'s rows in this folder, keyed by a hash of its resolved scenario; a "
                 "re-run (after a crash, or sharing " + unit + ") reads them instead of computing them again");
  sub.add_option("--shard", shard_,
                 "K/N: run only shard K (from 0) of N of the " + unit + ", [K P / N, (K + 1) P / N); `adrc merge` "
                 "joins the shards' tables (docs/scaling.md)");
}

void StudyCommand::add(CLI::App& sub) {
  add_study(sub, "scenario file (TOML, see docs/scenarios.md); its " + std::string(kind_.kernel.table) +
                     " table specifies the " + std::string(kind_.kernel.what));
  sub.add_option("--csv", csv_, "write the result table as CSV to this file (- for stdout)");
  sub.add_option("--json", json_, "write the result table as JSON to this file (- for stdout)");
}

adrc::studies::StudyArgs StudyCommand::args() const {
  nlohmann::json a = nlohmann::json::object();
  const auto& params = kind_.kernel.parameters;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (given_[i]->count() == 0) continue;
    const std::string name(params[i].name);
    switch (params[i].type) {
      case Type::texts: a[name] = lists_[i]; break;
      case Type::text: a[name] = values_[i]; break;
      case Type::count:
      case Type::integer: a[name] = std::stoull(values_[i]); break;  // checked by CLI11
    }
  }
  adrc::studies::StudyArgs out(std::move(a));
  adrc::studies::check_args(kind_.kernel, out);
  return out;
}

adrc::studies::ResultTable StudyCommand::run_table(const std::string& text, const adrc::studies::StudyArgs& a) {
  const StudyRun how{kind_.kernel, shard_, !no_analysis_, !no_simulation_, quiet_};
  return run_study(how, kind_.kernel.points(text, file_, a), opt_,
                   [&](const adrc::studies::StudyOptions& o) { return kind_.kernel.run(text, file_, a, o); });
}

void StudyCommand::finish(std::string out, const std::string& report, bool table_on_stdout,
                          const adrc::studies::ResultTable& t) const {
  if (table_on_stdout)
    std::cerr << report;
  else
    out += report;
  print(out);
  if (const std::string why = adrc::studies::study_failed(kind_.kernel, t); !why.empty())
    throw Failure(why, kAllFailed);
}

void StudyCommand::run() {
  const std::string text = adrc::scenario::read_text_file(file_);
  const adrc::studies::StudyArgs a = args();
  const adrc::studies::ResultTable t = run_table(text, a);
  const std::string out = write_table(t, csv_, json_);
  std::string report = kind_.report(t, a).text;
  for (const std::string* p : {&csv_, &json_})
    if (!p->empty() && *p != "-") report += "wrote " + *p + "\n";
  finish(out, report, csv_ == "-" || json_ == "-", t);
}

}  // namespace cli

// `adrc <kind> FILE [kind's parameters] [--case C] [--disturbance D]
// [--no-analysis] [--no-simulation] [--jobs N] [--csv F] [--json F]
// [--quiet] [--cache DIR] [--shard K/N]`: a study of the registry
// (report/study_kinds.hpp), offered for every kind without a command of its
// own. The kind's parameters become options (--name); the result table goes
// to F atomically ("-": stdout), and the kind's report follows it (on stderr
// when the table is on stdout). SIGINT/SIGTERM stop the study and nothing is
// written; every row failed: the report, then exit 3.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/report/study_kinds.hpp"
#include "adrc/studies/options.hpp"
#include "command.hpp"

namespace cli {

class StudyCommand : public Command {
 public:
  explicit StudyCommand(const adrc::report::StudyKind& kind) : kind_(kind) {}
  void add(CLI::App& sub) override;
  void run() override;

 protected:
  // FILE, the kind's parameters and the options every study shares.
  void add_study(CLI::App& sub, const std::string& file_help);
  // The parameters given on the command line (checked against the kernel).
  adrc::studies::StudyArgs args() const;
  // The table of the scenario text's study with the parameters a (args()):
  // a shard, progress, stopped by a signal.
  adrc::studies::ResultTable run_table(const std::string& text, const adrc::studies::StudyArgs& a);
  // Prints out, or the report on stderr when the table is on stdout, then
  // throws the exit-3 Failure if every row failed.
  void finish(std::string out, const std::string& report, bool table_on_stdout,
              const adrc::studies::ResultTable& t) const;

  const adrc::report::StudyKind& kind_;
  std::string file_, shard_;
  bool no_analysis_ = false, no_simulation_ = false, quiet_ = false;
  adrc::studies::StudyOptions opt_;

 private:
  std::vector<std::string> values_;  // per parameter: its text (a texts parameter: its values, "\n"-joined)
  std::vector<std::vector<std::string>> lists_;
  std::vector<CLI::Option*> given_;
  std::string csv_, json_;
};

}  // namespace cli

// `adrc merge FILES... [--csv F] [--json F] [--points N]`: the tables of a
// sweep's or a Monte Carlo's shards as one (studies/shard.hpp); byte for byte
// the unsharded table.
#include <string>
#include <vector>

#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/result_table.hpp"
#include "adrc/studies/shard.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

class MergeCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILES", files_, "the shards' tables (CSV or JSON, any order)")->required();
    sub.add_option("--csv", csv_, "write the merged table as CSV to this file (- for stdout)");
    sub.add_option("--json", json_, "write the merged table as JSON to this file (- for stdout)");
    sub.add_option("--points", points_,
                   "the sweep's number of points, to check that no shard is missing (JSON tables carry it)");
  }

  void run() override {
    std::vector<adrc::studies::ResultTable> tables;
    for (const std::string& f : files_)
      tables.push_back(adrc::studies::read_table(adrc::scenario::read_text_file(f, "result table"), f));
    const adrc::studies::ResultTable t = adrc::studies::merge_tables(tables, files_, points_);
    std::string out = cli::write_table(t, csv_, json_);
    if (csv_ != "-" && json_ != "-") {
      out += "merged " + std::to_string(files_.size()) + " tables: " + std::to_string(t.rows()) + " rows\n";
      for (const std::string* p : {&csv_, &json_})
        if (!p->empty()) out += "wrote " + *p + "\n";
    }
    cli::print(out);
  }

 private:
  std::vector<std::string> files_;
  std::string csv_, json_;
  std::size_t points_ = 0;
};

[[maybe_unused]] const bool registered = cli::register_as<MergeCommand>(
    "merge", 70, "Join the result tables of a sweep's shards (adrc sweep --shard K/N) into the table of the whole sweep");

}  // namespace

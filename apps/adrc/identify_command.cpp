// `adrc identify DATA.csv [DATA2.csv ...] --model M [--input U] [--output Y]
// [--time T] [--validate-by experiment:K | time:A..B] [--json] [--out FILE.toml]`:
// fits a process model (procest's) or ADRC's integrator chain to measured
// data by output error (ident/identify.hpp) and reports the estimates with
// their standard errors, compare's fit and resid's tests; --out writes the
// fitted plant as a scenario with an [uncertainty] table
// (ident/scenario_text.hpp), checked by the scenario reader and written
// atomically. Bad data exit 2, naming the file, line and column.
#include <string>
#include <vector>

#include "adrc/ident/data.hpp"
#include "adrc/ident/error.hpp"
#include "adrc/ident/identify.hpp"
#include "adrc/ident/report.hpp"
#include "adrc/ident/scenario_text.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "command.hpp"

namespace {

class IdentifyCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("DATA", files_, "measured data (CSV: a header, then t, input, output; an `experiment` column "
                                   "or several files for several experiments)")
        ->required();
    sub.add_option("--model", model_,
                   "fopdt, sopdt, sopdt-underdamped, integrating (-zero), a procest code (P1D, P2DU, P1DIZ, ...), "
                   "adrc:N or adrc:N:poles")
        ->default_str("fopdt");
    sub.add_option("--input", columns_.input, "the input column (default: the first besides time)");
    sub.add_option("--output", columns_.output, "the output column (default: the last besides time)");
    sub.add_option("--time", columns_.time, "the time column")->default_str("t");
    sub.add_option("--validate-by", validate_, "experiment:K (a name or 0-based index) or time:A..B");
    sub.add_flag("--json", json_, "print one JSON object instead of text");
    sub.add_option("--out", out_, "write a scenario with the fitted plant and its [uncertainty] (TOML), atomically");
    sub.add_option("--omega-c", omega_c_, "the scenario's controller bandwidth [rad/s] (default: 1/(lags + 2 Td))");
    sub.add_option("--omega-o", omega_o_, "the scenario's observer bandwidth [rad/s] (default: 4 omega_c)");
  }

  void run() override {
    std::vector<adrc::ident::Experiment> data;
    for (const std::string& f : files_)
      for (auto& e : adrc::ident::load_data_csv(f, columns_)) data.push_back(std::move(e));
    adrc::ident::IdentifyOptions o;
    o.model = adrc::ident::parse_model(model_);
    if (!validate_.empty()) o.validation = adrc::ident::parse_validation(validate_);
    const adrc::ident::IdentifyResult r = adrc::ident::identify(data, o);
    if (!out_.empty()) {
      adrc::ident::ScenarioChoices c;
      c.name = "identified_" + adrc::ident::model_name(o.model);
      for (char& ch : c.name)
        if (ch == ':') ch = '_';
      c.data = files_;
      c.omega_c = omega_c_;
      c.omega_o = omega_o_;
      const std::string text = adrc::ident::scenario_text(r, c);
      (void)adrc::scenario::parse_scenario(text, out_);  // the reader accepts what we write
      adrc::scenario::write_text_file(out_, text);
    }
    std::string out = json_ ? adrc::ident::identify_json(r).dump(2) + "\n" : adrc::ident::identify_text(r);
    if (!out_.empty() && !json_) out += "scenario written to " + out_ + "\n";
    cli::print(out);
  }

 private:
  std::vector<std::string> files_;
  std::string model_ = "fopdt", validate_, out_;
  adrc::ident::DataColumns columns_;
  bool json_ = false;
  double omega_c_ = 0, omega_o_ = 0;
};

[[maybe_unused]] const bool registered = cli::register_as<IdentifyCommand>(
    "identify", 5,
    "Fit a process model (procest's FOPDT, SOPDT, integrating) or ADRC's integrator chain to measured data by "
    "output error: estimates with standard errors, fit, residual tests; --out writes a scenario with its "
    "uncertainty");

}  // namespace

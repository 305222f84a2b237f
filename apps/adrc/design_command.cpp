// `adrc design FILE [--json]`: every Gamma case's design (report/design_report.hpp);
// `adrc design FILE --emit-header OUT.h [--case NAME] [--double | --fixed-point]
// [--y-min ... --x-max ...]`: one case's sampled gains as a C++14 header for the
// runtime core (codegen/).
#include <sstream>
#include <string>

#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/report/design_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "command.hpp"

namespace {

namespace sc = adrc::scenario;

class DesignCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file (TOML, see docs/scenarios.md)")->required();
    sub.add_flag("--json", json_, "print one JSON object instead of text");
    emit_ = sub.add_option("--emit-header", out_,
                           "write one Gamma case's sampled gains as a C++14 header for the runtime core");
    emit_->excludes("--json");
    sub.add_option("--case", case_, "the Gamma case for --emit-header (needed if there are several)")->needs(emit_);
    sub.add_flag("--double", double_, "--emit-header: double instead of float")->needs(emit_);
    sub.add_flag("--fixed-point", fixed_,
                 "--emit-header: the int32 fixed-point core (Q formats from the limits and --y-min/--y-max; "
                 "docs/fixed_point.md)")
        ->needs(emit_)
        ->excludes("--double");
    sub.add_option("--y-min", opt_.y_min, "--emit-header: valid measurement range, one per output")
        ->delimiter(',')
        ->needs(emit_);
    sub.add_option("--y-max", opt_.y_max, "--emit-header: see --y-min")->delimiter(',')->needs(emit_);
    sub.add_option("--x-min", opt_.x_min, "--emit-header: valid measured-state range, one per state")
        ->delimiter(',')
        ->needs(emit_);
    sub.add_option("--x-max", opt_.x_max, "--emit-header: see --x-min")->delimiter(',')->needs(emit_);
  }

  void run() override {
    const sc::Scenario s = sc::load_scenario(file_);
    if (!emit_->count()) {
      const auto designs = sc::design_all(s);
      cli::print(json_ ? adrc::report::render_json(s, designs) + "\n" : adrc::report::render_text(s, designs));
      return;
    }
    const sc::GammaCase& c = sc::find_case(s, case_);
    const adrc::design::Design d = sc::design_case(s, c);
    opt_.scalar = double_ ? adrc::codegen::HeaderScalar::float64 : adrc::codegen::HeaderScalar::float32;
    opt_.generator = std::string("adrc ") + ADRC_VERSION;
    sc::write_text_file(out_, fixed_ ? adrc::codegen::emit_fixed_header(s, c, d, opt_)
                                     : adrc::codegen::emit_header(s, c, d, opt_));
    std::ostringstream o;
    o << "wrote " << out_ << ": Gamma case \"" << c.name << "\", Ts = " << d.eso->Ts << " s, sampled spectral radius "
      << d.sampled->spectral_radius << "\n";
    cli::print(o.str());
  }

 private:
  std::string file_, out_, case_;
  bool json_ = false, double_ = false, fixed_ = false;
  CLI::Option* emit_ = nullptr;
  adrc::codegen::HeaderOptions opt_;
};

[[maybe_unused]] const bool registered = cli::register_as<DesignCommand>(
    "design", 10,
    "Design every Gamma case of a scenario file: K_LQ, L, F (G), observer and closed-loop poles, checks "
    "and warnings");

}  // namespace

// Figures as PNG, rendered by gnuplot's pngcairo terminal (Debian
// gnuplot-nox) from the trace CSVs of the report folder: one curve per Gamma
// case, the output on top and the control input below, as in the paper; a
// MIMO loop gets one panel per output and then one per input, labelled
// "y_i = name [unit]" from the true plant's Channel list.
#pragma once

#include <string>
#include <vector>

#include "adrc/studies/run.hpp"
#include "adrc/report/staged_dir.hpp"

namespace adrc::report {

struct FigureSpec {
  std::string file;         // e.g. "fig1.png"
  std::string title;
  const studies::ScenarioRun* run = nullptr;
  std::string disturbance;  // the disturbance case plotted
  double t_max = 0;         // x range [0, t_max]; 0: the whole run
  std::string y_label;      // e.g. "y = e_1" (one output and one input only)
  std::string u_label;
};

// s as literal text in gnuplot's enhanced mode: _ ^ { } @ & ~ escaped, so
// that "dc_motor" is not set with a subscript. For names and units from user
// files; the labels of FigureSpec are enhanced text (e.g. "y = e_1").
std::string plain_text(const std::string& s);

// Writes figures.gp next to the traces (trace_path) in dir and runs gnuplot
// on it. Throws OutputError if gnuplot is missing or fails (with its stderr).
void render_figures(const StagedDir& dir, const std::vector<FigureSpec>& figures);

}  // namespace adrc::report

// Internal to src/report: running gnuplot (pngcairo) on scripts written into
// a report's staging folder, shared by the trace figures (figures.cpp), the
// loop-analysis figures (loop_figures.cpp), the Pareto figure
// (pareto_figure.cpp) and the robustness figures (robust_figures.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "adrc/report/staged_dir.hpp"

namespace adrc::report::gnuplot {

// A gnuplot single-quoted string: '' stands for one quote.
std::string quote(const std::string& s);

// The pngcairo terminal at a size in pixels, enhanced text, Sans 10.
std::string terminal(std::size_t width, std::size_t height);

// Whether an axis is logarithmic: when the values plotted along it, from lo
// to hi, are positive and span more than two decades (none plotted, lo = inf
// and hi = -inf: not).
bool log_axis(double lo, double hi);

// The commands of axis name ('x', 'y'): with log, a logarithmic scale with
// plain numbers ('%g') and " (log)" after the label (noenhanced).
std::string axis(char name, const std::string& label, bool log);

struct Figure {
  std::string file;      // the PNG, relative to the folder (for messages)
  std::string commands;  // what renders it, from "set output" to "set output"
};

// Runs one gnuplot per figure, all at once (they are independent), each on
// preamble + its commands in a script in the staging folder that is removed
// afterwards; then writes `kept` (e.g. "figures.gp") with header, preamble
// and every figure's commands, which re-renders them all when run in the
// folder. Throws OutputError if gnuplot is missing or fails (with its stderr).
void render(const StagedDir& dir, const std::string& preamble, const std::vector<Figure>& figures,
            const std::string& kept, const std::string& header);

}  // namespace adrc::report::gnuplot

// The figure of `adrc pareto --out FILE.png` (docs/pareto.md): a PNG rendered
// by gnuplot (pngcairo) from plain numbers, so that it does not depend on the
// studies layer.
//
// Two objectives: a scatter of the first (x) against the second (y); the
// dominated candidates grey, the infeasible ones (rows that failed the
// constraints, objectives known) light grey, the front as blue points joined
// by a line in front order, the knee ringed and labelled "knee". Front
// points are labelled (ParetoPlot::Point::label): the knee, and every k-th
// (k = ceil(n / 15)) whose label (its box estimated from its length) would
// not overlap one already placed; a label that would run past the right
// edge goes left of its point. Three objectives: the same
// scatter of the first two, the front points coloured by the third (palette,
// with a colour box), not joined. An axis is logarithmic, and labelled
// "(log)", when its plotted values are positive and span more than two
// decades. Points with an infinite coordinate are left out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace adrc::report {

struct ParetoPlot {
  struct Point {
    std::vector<double> f;  // the objectives as in the table (2 or 3)
    std::string label;      // front points: e.g. "(50, 316)"
  };
  std::string title;
  std::vector<std::string> axes;  // one label per objective
  std::string label_note;         // under the plot, e.g. "labels: (Gamma, bandwidth)"; "" none
  std::vector<Point> front;       // in front order
  std::size_t knee = 0;           // index into front
  std::vector<Point> dominated, infeasible;
};

// Writes the PNG atomically: rendered into a staging folder beside png, then
// renamed over it; if gnuplot fails nothing is left. Throws OutputError (the
// parent folder missing, png a folder, gnuplot missing or failing).
void write_pareto_figure(const std::string& png, const ParetoPlot& plot);

// The gnuplot commands that draw the figure into `file` (from "set output" on).
std::string pareto_figure_commands(const ParetoPlot& plot, const std::string& file);

}  // namespace adrc::report

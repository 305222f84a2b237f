// The figures of `adrc robust --out DIR` (a Monte Carlo over plant
// uncertainty): PNGs rendered by gnuplot (pngcairo) from plain numbers, so
// that they do not depend on the studies layer. Per figure (a metric under
// one disturbance case):
//   <stem>_ecdf.png     the empirical CDF of the metric over the samples, one
//                       step line per Gamma case: F steps from (k-1)/n to k/n
//                       at the k-th smallest of a case's n finite values;
//   <stem>_scatter.png  (with a parameter) the metric (y) against the
//                       parameter (x), one colour per Gamma case, the rank
//                       correlation in the title.
// The legend names the cases (an empty series has no entry); the colours are
// those of the other figures' Gamma cases, by position. An axis is
// logarithmic, and labelled "(log)", when its plotted values are positive
// and span more than two decades (as the Pareto figure's). NaN and +-inf
// values are left out (a scatter point when either coordinate is), and
// "k samples not shown (non-finite)" is written under the plot when k > 0.
#pragma once

#include <string>
#include <vector>

#include "adrc/report/staged_dir.hpp"
#include "adrc/studies/result_table.hpp"
#include "adrc/studies/robust.hpp"

namespace adrc::report {

struct RobustFigure {
  std::string stem;       // file stem, e.g. "iae_sin": writes <stem>_ecdf.png and, with a parameter, <stem>_scatter.png
  std::string title;      // e.g. "paper_case_study: iae, d = sin"
  std::string metric;     // the metric's label: the ECDF's x axis, the scatter's y axis
  std::string parameter;  // the scatter's x axis (a parameter path); "" draws no scatter
  double rank_correlation = 0;  // of metric and parameter (NaN: not shown)
  struct Series {
    std::string label;              // the Gamma case's name
    std::vector<double> metric;     // one per sample
    std::vector<double> parameter;  // the same samples' parameter values (same length as metric when there is a scatter; may be empty otherwise)
  };
  std::vector<Series> series;  // one per Gamma case, in the file's order
};

// Renders every figure into dir (gnuplot, all at once via gnuplot::render),
// and keeps "robust_figures.gp" there, which re-renders them when run in the folder.
// Throws OutputError (gnuplot missing or failing; mismatched lengths: name the series).
void write_robust_figures(const StagedDir& dir, const std::vector<RobustFigure>& figures);

// The figures of a robust table: one per (column, disturbance case), each Gamma
// case a series, against the parameter of the largest mean |rank correlation|
// with the column over the cases (the title shows that mean correlation).
std::vector<RobustFigure> robust_figure_set(const studies::ResultTable& t, const studies::RobustSummary& s,
                                            const std::vector<std::string>& columns);

// The gnuplot commands of one figure's ECDF / scatter (from "set output" on), for tests.
std::string robust_ecdf_commands(const RobustFigure& f, const std::string& file);
std::string robust_scatter_commands(const RobustFigure& f, const std::string& file);

}  // namespace adrc::report

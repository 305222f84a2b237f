#include "adrc/report/robust_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "adrc/report/traces.hpp"  // slug
#include "gnuplot.hpp"

namespace adrc::report {
namespace {

using gnuplot::quote;
using Series = RobustFigure::Series;

// One colour per Gamma case, by position: the loop figures' palette (gnuplot
// 5's default order with its yellow moved last), so that a case has the same
// colour in every figure of a report.
const char* const kColors[] = {"#9400d3", "#009e73", "#56b4e9", "#e69f00", "#0072b2", "#e51e10", "#000000", "#f0e442"};
std::string color(std::size_t g) { return quote(kColors[g % (sizeof kColors / sizeof kColors[0])]); }

// The least and greatest of the values plotted along an axis (inf, -inf if none).
struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool log() const { return gnuplot::log_axis(lo, hi); }
};

// The settings every figure starts from (reset clears the previous one's).
std::string start(const std::string& file, const std::string& grid) {
  return "reset\nset encoding utf8\nset datafile separator '\\t'\n" + grid +
         "set key outside top center horizontal samplen 2.5 width 1\n"
         "set output " + quote(file) + "\n";
}

// Under the plot: how many samples were left out.
std::string not_shown(std::size_t k) {
  if (k == 0) return "";
  return fmt::format("set label '{} sample{} not shown (non-finite)' at screen 0.01, screen 0.02 left font ',8'\n", k,
                     k == 1 ? "" : "s");
}

// The plot command of the layers; none: an empty plot on fixed ranges (gnuplot
// rejects a plot whose y range it cannot find), saying so.
std::string plot(const std::vector<std::string>& layers) {
  if (layers.empty())
    return "set xrange [0:1]\nset yrange [0:1]\nset label 'no finite values' at graph 0.5, graph 0.5 center\n"
           "plot NaN notitle\nset output\n";
  std::string s = "plot ";
  for (std::size_t i = 0; i < layers.size(); ++i) s += (i ? ", \\\n     " : "") + layers[i];
  return s + "\nset output\n";
}

std::string datablock_name(const char* kind, std::size_t g) { return fmt::format("${}{}", kind, g); }

std::string rows(const std::vector<std::pair<double, double>>& xy) {
  std::string s;
  s.reserve(xy.size() * 36);
  for (const auto& [x, y] : xy) s += fmt::format("{:.10g}\t{:.10g}\n", x, y);
  return s;
}

void check(const RobustFigure& f) {
  if (f.parameter.empty()) return;
  for (const Series& e : f.series)
    if (e.parameter.size() != e.metric.size())
      throw OutputError(fmt::format("robust figure {}: series '{}' has {} {} values but {} {} values", f.stem, e.label,
                                    e.metric.size(), f.metric, e.parameter.size(), f.parameter));
}

std::string rank_correlation(double r) {
  if (std::isnan(r)) return "";
  const std::string v = fmt::format("{:.2f}", r);
  return "rank corr. " + (v == "-0.00" ? std::string("0.00") : v);
}

}  // namespace

std::string robust_ecdf_commands(const RobustFigure& f, const std::string& file) {
  // Each series' finite values, sorted.
  std::vector<std::vector<double>> sorted;
  std::size_t left_out = 0;
  Range x;
  for (const Series& e : f.series) {
    std::vector<double> v;
    v.reserve(e.metric.size());
    for (const double m : e.metric) {
      if (!std::isfinite(m)) {
        ++left_out;
        continue;
      }
      v.push_back(m);
      x.add(m);
    }
    std::sort(v.begin(), v.end());
    sorted.push_back(std::move(v));
  }

  std::string s = start(file, "set grid ytics\n");
  s += "set title " + quote(f.title) + " noenhanced\n";
  s += gnuplot::axis('x', f.metric, x.log());
  // The x range a little wider than the values, so that no jump lies on the border.
  s += "set offsets graph 0.02, graph 0.02, 0, 0\n";
  s += "set ylabel 'fraction of samples ≤ x'\nset yrange [-0.02:1.02]\nset ytics 0, 0.1, 1\n";
  s += not_shown(left_out);
  // `with steps` draws from each row horizontally to the next one's x, then
  // up to its y: rows (x_(k), k/n) after a start at (x_(1), 0) make F equal
  // to (k-1)/n just left of x_(k) and k/n from it on.
  std::vector<std::string> layers;
  for (std::size_t g = 0; g < sorted.size(); ++g) {
    const std::vector<double>& v = sorted[g];
    if (v.empty()) continue;
    const double n = static_cast<double>(v.size());
    std::vector<std::pair<double, double>> xy;
    xy.reserve(v.size() + 1);
    xy.emplace_back(v.front(), 0.0);
    for (std::size_t k = 0; k < v.size(); ++k) xy.emplace_back(v[k], static_cast<double>(k + 1) / n);
    const std::string name = datablock_name("ecdf", g);
    s += name + " << EOD\n" + rows(xy) + "EOD\n";
    layers.push_back(fmt::format("{} using 1:2 with steps lw 1.5 lc rgb {} title {} noenhanced", name, color(g),
                                 quote(f.series[g].label)));
  }
  return s + plot(layers);
}

std::string robust_scatter_commands(const RobustFigure& f, const std::string& file) {
  check(f);
  std::vector<std::vector<std::pair<double, double>>> points;
  std::size_t left_out = 0;
  Range x, y;
  for (const Series& e : f.series) {
    std::vector<std::pair<double, double>> xy;
    xy.reserve(e.metric.size());
    for (std::size_t i = 0; i < e.metric.size(); ++i) {
      const double p = i < e.parameter.size() ? e.parameter[i] : std::numeric_limits<double>::quiet_NaN();
      const double m = e.metric[i];
      if (!std::isfinite(p) || !std::isfinite(m)) {
        ++left_out;
        continue;
      }
      xy.emplace_back(p, m);
      x.add(p);
      y.add(m);
    }
    points.push_back(std::move(xy));
  }

  std::string s = start(file, "set grid\n");
  const std::string corr = rank_correlation(f.rank_correlation);
  s += "set title " + quote(f.title) + (corr.empty() ? "" : ".\"\\n\"." + quote(corr)) + " noenhanced\n";
  s += gnuplot::axis('x', f.parameter, x.log());
  s += gnuplot::axis('y', f.metric, y.log());
  s += not_shown(left_out);
  std::vector<std::string> layers;
  for (std::size_t g = 0; g < points.size(); ++g) {
    if (points[g].empty()) continue;
    const std::string name = datablock_name("scatter", g);
    s += name + " << EOD\n" + rows(points[g]) + "EOD\n";
    layers.push_back(fmt::format("{} using 1:2 with points pt 7 ps 0.4 lc rgb {} title {} noenhanced", name, color(g),
                                 quote(f.series[g].label)));
  }
  return s + plot(layers);
}

void write_robust_figures(const StagedDir& dir, const std::vector<RobustFigure>& figures) {
  for (const RobustFigure& f : figures) {
    if (f.stem.empty()) throw OutputError("robust figure '" + f.title + "': no file stem");
    check(f);
  }
  std::vector<gnuplot::Figure> render;
  for (const RobustFigure& f : figures) {
    const std::string ecdf = f.stem + "_ecdf.png";
    render.push_back({ecdf, robust_ecdf_commands(f, ecdf)});
    if (!f.parameter.empty()) {
      const std::string scatter = f.stem + "_scatter.png";
      render.push_back({scatter, robust_scatter_commands(f, scatter)});
    }
  }
  gnuplot::render(dir, gnuplot::terminal(900, 640), render, "robust_figures.gp",
                  "# Generated by adrc robust --out: gnuplot robust_figures.gp in this folder re-renders the "
                  "figures.\n");
}

// One figure per (column, disturbance case): each Gamma case's samples, and
// the parameter of the largest mean |rank correlation| with the column over
// the cases (the title shows the mean correlation).
std::vector<RobustFigure> robust_figure_set(const studies::ResultTable& t, const studies::RobustSummary& s,
                                            const std::vector<std::string>& columns) {
  namespace st = studies;
  std::vector<std::string> disturbances;
  for (const st::RobustGroup& g : s.groups)
    if (std::find(disturbances.begin(), disturbances.end(), g.disturbance) == disturbances.end())
      disturbances.push_back(g.disturbance);
  const st::Column& cs = t.at("case");
  const st::Column& ds = t.at("disturbance");
  const std::string scenario = t.meta.value("scenario", std::string("?"));
  std::vector<RobustFigure> out;
  for (const std::string& d : disturbances)
    for (const std::string& col : columns) {
      RobustFigure f;
      f.stem = slug(d.empty() ? col : col + "_" + d);
      f.title = scenario + ": " + col + (d.empty() ? "" : ", d = " + d);
      f.metric = col;
      // the parameter of the largest mean |rank correlation| over the cases; its mean correlation
      std::vector<double> sum_abs(s.parameters.size(), 0), sum(s.parameters.size(), 0);
      std::size_t cases = 0;
      for (const st::RobustGroup& g : s.groups) {
        if (g.disturbance != d) continue;
        ++cases;
        for (const st::ColumnStats& c : g.columns)
          if (c.column == col)
            for (std::size_t k = 0; k < c.rank_correlation.size() && k < sum.size(); ++k)
              if (!std::isnan(c.rank_correlation[k])) {
                sum_abs[k] += std::abs(c.rank_correlation[k]);
                sum[k] += c.rank_correlation[k];
              }
      }
      f.rank_correlation = std::numeric_limits<double>::quiet_NaN();
      double best = 0;
      for (std::size_t k = 0; k < sum.size(); ++k)
        if (sum_abs[k] > best) {
          best = sum_abs[k];
          f.parameter = s.parameters[k];
          f.rank_correlation = sum[k] / static_cast<double>(cases);
        }
      const st::Column& m = t.at(col);
      const st::Column* p = f.parameter.empty() ? nullptr : &t.at(f.parameter);
      for (const st::RobustGroup& g : s.groups) {
        if (g.disturbance != d) continue;
        RobustFigure::Series series;
        series.label = g.case_name;
        for (std::size_t r = 0; r < t.rows(); ++r)
          if (cs.texts[r] == g.case_name && ds.texts[r] == d) {
            series.metric.push_back(m.numbers[r]);
            if (p) series.parameter.push_back(p->numbers[r]);
          }
        f.series.push_back(std::move(series));
      }
      out.push_back(std::move(f));
    }
  return out;
}

}  // namespace adrc::report

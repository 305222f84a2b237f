#include "adrc/report/pareto_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <tuple>
#include <utility>

#include "adrc/report/staged_dir.hpp"
#include "gnuplot.hpp"

namespace adrc::report {
namespace {

using gnuplot::quote;
using Point = ParetoPlot::Point;

constexpr std::size_t kMaxLabels = 15;

bool finite(const Point& p) {
  return std::all_of(p.f.begin(), p.f.end(), [](double v) { return std::isfinite(v); });
}

// A datablock of the points' objectives, tab-separated.
std::string datablock(const std::string& name, const std::vector<const Point*>& points) {
  std::string s = name + " << EOD\n";
  for (const Point* p : points) {
    for (std::size_t j = 0; j < p->f.size(); ++j) s += fmt::format(j ? "\t{:.17g}" : "{:.17g}", p->f[j]);
    s += "\n";
  }
  return s + "EOD\n";
}

std::vector<const Point*> plotted(const std::vector<Point>& points) {
  std::vector<const Point*> out;
  for (const Point& p : points)
    if (finite(p)) out.push_back(&p);
  return out;
}

// Where the plotted points lie along axis j: logarithmic when they are
// positive and span more than two decades; the range of x or log10 x.
struct Axis {
  bool log = false;
  double lo = 0, hi = 0;
  // x's position along the axis in [0, 1].
  double at(double x) const {
    const double v = log ? std::log10(x) : x;
    return hi > lo ? (v - lo) / (hi - lo) : 0;
  }
};

Axis axis(const std::vector<std::vector<const Point*>>& sets, std::size_t j) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& set : sets)
    for (const Point* p : set) {
      lo = std::min(lo, p->f[j]);
      hi = std::max(hi, p->f[j]);
    }
  Axis a;
  a.log = gnuplot::log_axis(lo, hi);
  a.lo = a.log ? std::log10(lo) : lo;
  a.hi = a.log ? std::log10(hi) : hi;
  return a;
}

// Where a label goes: not drawn, right of its point, or left of it (when it
// would run past the right edge).
enum class Place { none, right, left };

// A label's box in plot fractions, estimated from its length: about 0.0075
// of the width per character at 8 pt (0.009 at the knee's 10 pt), 0.035 of
// the height, above its point.
struct Box {
  double x0, x1, y0, y1;
  bool overlaps(const Box& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
};

// The labels: the knee's, then every k-th front point's (k = ceil(n / 15))
// whose box overlaps no label already placed.
std::vector<Place> place_labels(const std::vector<const Point*>& front, const Point* knee,
                                const std::function<std::string(const Point&)>& text, const Axis& x, const Axis& y) {
  std::vector<Place> out(front.size(), Place::none);
  std::vector<Box> taken;
  const auto place = [&](std::size_t i) {
    const Point& p = *front[i];
    const double px = x.at(p.f[0]), py = y.at(p.f[1]);
    const double w = 0.012 + (front[i] == knee ? 0.009 : 0.0075) * static_cast<double>(text(p).size());
    const bool left = px + w > 1 && px - w >= 0;
    const Box box = left ? Box{px - w, px, py, py + 0.035} : Box{px, px + w, py, py + 0.035};
    if (front[i] != knee && std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(box); }))
      return;
    taken.push_back(box);
    out[i] = left ? Place::left : Place::right;
  };
  for (std::size_t i = 0; i < front.size(); ++i)
    if (front[i] == knee) place(i);
  const std::size_t step = front.size() > kMaxLabels ? (front.size() + kMaxLabels - 1) / kMaxLabels : 1;
  for (std::size_t i = 0; i < front.size(); i += step)
    if (front[i] != knee && !front[i]->label.empty()) place(i);
  return out;
}

}  // namespace

std::string pareto_figure_commands(const ParetoPlot& plot, const std::string& file) {
  const bool three = plot.axes.size() == 3;
  const auto front = plotted(plot.front), dominated = plotted(plot.dominated), infeasible = plotted(plot.infeasible);
  const Point* knee = plot.knee < plot.front.size() && finite(plot.front[plot.knee]) ? &plot.front[plot.knee] : nullptr;
  std::string s = "reset\nset encoding utf8\nset datafile separator '\\t'\nset grid\n"
                  "set key outside top center horizontal samplen 1.5\n"
                  "set output " + quote(file) + "\n";
  s += "set title " + quote(plot.title) + " noenhanced\n";
  const Axis x = axis({front, dominated, infeasible}, 0), y = axis({front, dominated, infeasible}, 1);
  for (const auto& [name, a, j] : {std::tuple{'x', &x, 0}, std::tuple{'y', &y, 1}})
    s += gnuplot::axis(name, plot.axes[j], a->log);
  if (three) {
    s += "set palette rgbformulae 33,13,10\n";
    s += "set cblabel " + quote(plot.axes[2]) + " noenhanced\n";
  }
  if (!plot.label_note.empty())
    s += "set label " + quote(plot.label_note) + " at screen 0.01, screen 0.02 left font ',8' noenhanced\n";

  const auto text = [&](const Point& p) {
    return &p == knee ? (p.label.empty() ? "knee" : "knee " + p.label) : p.label;
  };
  const std::vector<Place> place = place_labels(front, knee, text, x, y);
  for (std::size_t i = 0; i < front.size(); ++i) {
    if (place[i] == Place::none) continue;
    const Point& p = *front[i];
    s += fmt::format("set label {} at first {:.17g}, first {:.17g} {} font ',{}' noenhanced front{}\n", quote(text(p)),
                     p.f[0], p.f[1], place[i] == Place::left ? "right offset -1.2,0.6" : "left offset 1.2,0.6",
                     &p == knee ? 10 : 8, &p == knee ? " textcolor rgb '#c00000'" : "");
  }

  s += datablock("$front", front) + datablock("$dominated", dominated) + datablock("$infeasible", infeasible);
  if (knee) s += datablock("$knee", {knee});
  std::vector<std::string> layers;
  if (!infeasible.empty())
    layers.push_back(fmt::format("$infeasible using 1:2 with points pt 7 ps 0.6 lc rgb '#dddddd' title 'infeasible ({})'",
                                 infeasible.size()));
  if (!dominated.empty())
    layers.push_back(fmt::format("$dominated using 1:2 with points pt 7 ps 0.6 lc rgb '#999999' title 'dominated ({})'",
                                 dominated.size()));
  if (!front.empty())
    layers.push_back(three ? fmt::format("$front using 1:2:3 with points pt 7 ps 1.2 palette title 'front ({})'",
                                         front.size())
                           : fmt::format("$front using 1:2 with linespoints pt 7 ps 1.2 lw 1.5 lc rgb '#0072b2' "
                                         "title 'front ({})'",
                                         front.size()));
  if (knee) layers.push_back("$knee using 1:2 with points pt 6 ps 3 lw 2 lc rgb '#c00000' title 'knee'");
  if (layers.empty()) layers.push_back("NaN notitle");
  s += "plot ";
  for (std::size_t i = 0; i < layers.size(); ++i) s += (i ? ", \\\n     " : "") + layers[i];
  return s + "\nset output\n";
}

void write_pareto_figure(const std::string& png, const ParetoPlot& plot) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(png).lexically_normal();
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw OutputError("figure " + png + ": is a folder, expected a .png file name");
  if (!fs::is_directory(target.parent_path(), ec))
    throw OutputError("figure " + png + ": the folder " + target.parent_path().string() + " does not exist");
  // A staging folder beside the PNG (never committed: removed when dir goes).
  StagedDir dir(target.string() + ".parts");
  const std::string name = "pareto.png";
  gnuplot::render(dir, gnuplot::terminal(900, 680), {{png, pareto_figure_commands(plot, name)}}, "pareto.gp",
                  "# the figure of adrc pareto\n");
  fs::rename(dir.staging() / name, target, ec);
  if (ec) throw OutputError("cannot write the figure " + png + ": " + ec.message());
}

}  // namespace adrc::report

#include "adrc/report/loop_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>

#include "adrc/report/design_report.hpp"
#include "adrc/report/figures.hpp"
#include "adrc/report/traces.hpp"
#include "gnuplot.hpp"

namespace adrc::report {
namespace {

using design::ComplexMatrix;
using design::FrequencyResponse;
using design::LoopAnalysis;
using design::StabilityMargins;
using gnuplot::quote;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One curve per Gamma case, in gnuplot 5's default order (as the trace
// figures of adrc run), with its yellow moved last.
const char* const kColors[] = {"#9400d3", "#009e73", "#56b4e9", "#e69f00", "#0072b2", "#e51e10", "#000000", "#f0e442"};
std::string color(std::size_t g) { return quote(kColors[g % (sizeof kColors / sizeof kColors[0])]); }

double dB(double x) { return 20 * std::log10(x); }
bool plottable(double w, const std::vector<double>& grid) {
  return std::isfinite(w) && !grid.empty() && w >= grid.front() && w <= grid.back();
}

// ---- the data -------------------------------------------------------------

// A CSV column and where a block's columns start (1-based, as gnuplot counts).
using Column = LoopColumn;

struct Block {
  std::size_t first = 0;  // |G|, or sigma_max G with sigma_min G next
  bool scalar = true;
};

struct Channel {
  std::size_t mag = 0, phase = 0, re = 0, im = 0;
};

struct Response {
  std::vector<double> w;
  std::vector<Column> cols;
  std::vector<Channel> l;  // one per plant input
  Block L, S, T, So, To, nu, dy;

  std::size_t add(std::string name) {
    cols.push_back({std::move(name), std::vector<double>(w.size(), kNaN)});
    return cols.size();
  }
  Block add_block(const std::string& name, const std::string& unit, Eigen::Index rows, Eigen::Index cols_) {
    Block b;
    b.scalar = rows == 1 && cols_ == 1;
    b.first = b.scalar ? add("|" + name + "| [" + unit + "]") : add("sigma_max " + name + " [" + unit + "]");
    if (!b.scalar) add("sigma_min " + name + " [" + unit + "]");
    return b;
  }
  void set(const Block& b, std::size_t k, const ComplexMatrix& G) {
    if (b.scalar) {
      cols[b.first - 1].v[k] = std::abs(G(0, 0));
      return;
    }
    if (!G.allFinite()) return;  // at a pole: left NaN
    const auto sv = Eigen::JacobiSVD<ComplexMatrix>(G).singularValues();
    cols[b.first - 1].v[k] = sv(0);
    cols[b.first].v[k] = sv(sv.size() - 1);
  }
  double at(std::size_t col, std::size_t k) const { return cols[col - 1].v[k]; }
  // The row of a frequency of figure_grid (it holds every marked one).
  std::size_t row(double x) const {
    const auto it = std::lower_bound(w.begin(), w.end(), x);
    if (it == w.end()) return w.size() - 1;
    if (it != w.begin() && x - *(it - 1) < *it - x) return static_cast<std::size_t>(it - w.begin() - 1);
    return static_cast<std::size_t>(it - w.begin());
  }
};

// The phase of l [deg], continued across the grid without 360-degree jumps
// and shifted by whole turns so that at row `anchor` (the gain crossover) it
// lies in (-360, 0]: the phase margin is then measured from -180.
std::vector<double> unwrapped_phase(const std::vector<std::complex<double>>& l, std::size_t anchor) {
  std::vector<double> p(l.size(), kNaN);
  if (p.empty()) return p;
  double last = kNaN;
  for (std::size_t k = 0; k < l.size(); ++k) {
    if (!std::isfinite(l[k].real()) || !std::isfinite(l[k].imag())) continue;
    const double a = std::arg(l[k]) * 180 / kPi;
    if (std::isnan(last)) {
      last = a;
    } else {
      const double d = a - last;
      last += d - 360 * std::round(d / 360);
    }
    p[k] = last;
  }
  std::size_t k = std::min(anchor, p.size() - 1);
  while (k < p.size() && std::isnan(p[k])) ++k;
  if (k == p.size()) return p;
  const double shift = -360 * std::ceil(p[k] / 360);
  for (double& x : p) x += shift;
  return p;
}

// bode: only w and the loop's columns (L and l_i), not the closed-loop blocks.
Response evaluate(const LoopAnalysis& a, FrequencyRange range, bool bode = false) {
  Response r;
  r.w = figure_grid(a, range);
  const design::LoopSystems& s = a.systems;
  const Eigen::Index m = s.m;
  // T = I - S as its own system, not 1 - S(w): no cancellation where |T| is small.
  const design::StateSpace S_i = s.input_sensitivity(), S_o = s.output_sensitivity();
  const FrequencyResponse Li(s.loop_input), Si(S_i), Ti(design::complement(S_i)), So(S_o),
      To(design::complement(S_o)), Nu(s.noise_to_u()), Dy(s.disturbance_to_y());
  r.add("w [rad/s]");
  if (m > 1) r.L = r.add_block("L", "1", m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::string l = m == 1 ? "L" : fmt::format("l_{}", i + 1);
    Channel c;
    c.mag = r.add("|" + l + "| [1]");
    c.phase = r.add("phase " + l + " [deg]");
    if (!bode) {
      c.re = r.add("Re " + l + " [1]");
      c.im = r.add("Im " + l + " [1]");
    }
    r.l.push_back(c);
  }
  if (!bode) {
    r.S = r.add_block("S", "1", m, m);
    r.T = r.add_block("T", "1", m, m);
    r.So = r.add_block("S_o", "1", s.nz, s.nz);
    r.To = r.add_block("T_o", "1", s.nz, s.nz);
    r.nu = r.add_block("noise->u", "u/y", m, s.r);
    r.dy = r.add_block("d->y", "y/d", s.r, s.q);
  }

  const std::size_t K = r.w.size();
  std::vector<std::vector<std::complex<double>>> l(static_cast<std::size_t>(m), std::vector<std::complex<double>>(K));
  for (std::size_t k = 0; k < K; ++k) {
    const double w = r.w[k];
    r.cols[0].v[k] = w;
    if (m == 1) {
      l[0][k] = Li(w)(0, 0);  // as analyze_loop: L itself for one input
      if (bode) continue;
    }
    const ComplexMatrix S = Si(w), T = Ti(w);
    if (m > 1) {
      r.set(r.L, k, Li(w));
      // l_i = 1/[S]_ii - 1 = [T]_ii/[S]_ii, the latter without cancellation where l_i is small.
      for (Eigen::Index i = 0; i < m; ++i) l[static_cast<std::size_t>(i)][k] = T(i, i) / S(i, i);
      if (bode) continue;
    }
    r.set(r.S, k, S);
    r.set(r.T, k, T);
    r.set(r.So, k, So(w));
    r.set(r.To, k, To(w));
    r.set(r.nu, k, Nu(w));
    r.set(r.dy, k, Dy(w));
  }
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Channel& c = r.l[i];
    const double wpm = a.input[i].pm_frequency;
    const std::vector<double> phase = unwrapped_phase(l[i], std::isfinite(wpm) ? r.row(wpm) : 0);
    for (std::size_t k = 0; k < K; ++k) {
      r.cols[c.mag - 1].v[k] = std::abs(l[i][k]);
      r.cols[c.phase - 1].v[k] = phase[k];
      if (bode) continue;
      r.cols[c.re - 1].v[k] = l[i][k].real();
      r.cols[c.im - 1].v[k] = l[i][k].imag();
    }
  }
  return r;
}

std::string csv(const Response& r) {
  std::string out;
  for (std::size_t j = 0; j < r.cols.size(); ++j) out += (j ? "," : "") + r.cols[j].name;
  out += "\n";
  for (std::size_t k = 0; k < r.w.size(); ++k) {
    for (std::size_t j = 0; j < r.cols.size(); ++j) out += fmt::format(j ? ",{:.10g}" : "{:.10g}", r.cols[j].v[k]);
    out += "\n";
  }
  return out;
}

// ---- the figures ----------------------------------------------------------

// One Gamma case's loop of the kind being drawn.
struct Entry {
  std::string name, csv;
  const LoopAnalysis* loop;
  Response data;
};

struct Kind {
  std::string file_suffix;  // "continuous", "sampled"
  std::string title;        // "paper\_iwp: sampled loop, T_s = 0.001 s"
  std::vector<Entry> entries;
  std::vector<std::string> inputs;  // the plant input labels (several inputs)
  const LoopAnalysis& first() const { return *entries.front().loop; }
};

std::string number(double v, const char* spec = "{:.3g}") {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format(fmt::runtime(spec), v == 0 ? 0.0 : v);
}

// The settings every figure starts from (reset clears the previous one's).
std::string start(const std::string& file, std::size_t width, std::size_t height) {
  return gnuplot::terminal(width, height) + "reset\n" +
         "set encoding utf8\n"
         "set datafile separator ','\n"
         "set grid\n"
         "set key top right opaque box samplen 2.5 spacing 1.1\n"
         "set output " + quote(file) + "\n";
}

// The x axis of a frequency plot; a sampled loop's runs on past its end, the
// Nyquist frequency, so that the line drawn there (nyquist_line) is seen.
std::string frequency_axis(const Kind& k) {
  const LoopAnalysis& a = k.first();
  const double lo = k.entries.front().data.w.front(), hi = k.entries.front().data.w.back();
  std::string s = "set logscale x\nset format x '10^{%T}'\nset xlabel 'frequency [rad/s]'\n";
  s += fmt::format("set xrange [{:.10g}:{:.10g}]\n", lo, a.sampled ? hi * 1.6 : hi);
  return s;
}
std::string nyquist_line(const Kind& k) {
  const LoopAnalysis& a = k.first();
  if (!a.sampled) return "";
  const double wn = kPi / a.Ts;
  return fmt::format("set arrow from {0:.10g}, graph 0 to {0:.10g}, graph 1 nohead dt 2 lw 1.5 lc rgb 'black'\n"
                     "set label 'π/T_s' at {0:.10g}, graph 0.5 center rotate by 90 offset 1.2,0\n", wn);
}
std::string hline(double y) {
  return fmt::format("set arrow from graph 0, first {0:.10g} to graph 1, first {0:.10g} nohead lw 1 lc rgb 'black'\n",
                     y);
}

// A margin: the vertical segment at w from y0 to y1, in case g's colour.
std::string segment(double w, double y0, double y1, std::size_t g) {
  return fmt::format(
      "set arrow from {0:.10g}, first {1:.10g} to {0:.10g}, first {2:.10g} nohead lw 3 lc rgb {3} front\n", w, y0, y1,
      color(g));
}

std::string file_of(const Entry& e) { return quote(e.csv) + " skip 1"; }

// A multiplot title of two lines: the scenario and the kind, then what is drawn.
std::string multiplot(std::size_t rows, std::size_t cols, const std::string& title, const std::string& what) {
  return fmt::format("set multiplot layout {},{} title {}.\"\\n\".{} font ',11'\n", rows, cols, quote(title),
                     quote(what));
}

std::string channel_title(const Kind& k, std::size_t i) {
  if (k.inputs.size() < 2) return "unset title\n";
  return fmt::format("set title {}\n", quote(k.inputs[i]));
}

// The Bode plot of l_i: magnitude panels (with the gain margins) in the top
// row, phase panels (with the phase margins) below, one column per input.
gnuplot::Figure bode(const Kind& k) {
  const std::size_t m = k.entries.front().data.l.size();
  const std::string file = "bode_" + k.file_suffix + ".png";
  std::string s = start(file, m == 1 ? 900 : 520 * m, 760);
  const char* what = m == 1 ? "Bode plot of L = KP, the loop broken at the plant input"
                            : "Bode plots of l_i = 1/[S]_{ii} - 1, the loop broken at input i with the others closed";
  s += multiplot(2, m, k.title, what);
  s += frequency_axis(k);
  const std::string mag_label = m == 1 ? "|L| [dB]" : "|l_{}| [dB]";
  for (std::size_t i = 0; i < m; ++i) {
    s += "unset arrow\nunset label\n" + channel_title(k, i) + nyquist_line(k) + hline(0);
    s += fmt::format("set ylabel {}\nset yrange [-150<*:*<150]\n", quote(fmt::format(fmt::runtime(mag_label), i + 1)));
    std::string plot;
    for (std::size_t g = 0; g < k.entries.size(); ++g) {
      const Entry& e = k.entries[g];
      const StabilityMargins& mg = e.loop->input[i];
      if (plottable(mg.gm_frequency, e.data.w) && std::isfinite(mg.gain_margin))
        s += segment(mg.gm_frequency, -dB(mg.gain_margin), 0, g);
      const std::string key = fmt::format("{}: GM {} dB, PM {} deg", plain_text(e.name),
                                          number(dB(mg.gain_margin), "{:.1f}"), number(mg.phase_margin, "{:.1f}"));
      plot += fmt::format("{}{} using 1:(20*log10(${})) with lines lw 1.5 lc rgb {} title {}", g ? ", " : "",
                          file_of(e), e.data.l[i].mag, color(g), quote(key));
    }
    s += "plot " + plot + "\n";
  }
  for (std::size_t i = 0; i < m; ++i) {
    s += "unset arrow\nunset label\nunset title\nunset key\n" + nyquist_line(k);
    std::string marks, plot;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t g = 0; g < k.entries.size(); ++g) {
      const Entry& e = k.entries[g];
      const StabilityMargins& mg = e.loop->input[i];
      for (const double p : e.data.cols[e.data.l[i].phase - 1].v)
        if (std::isfinite(p)) lo = std::min(lo, p), hi = std::max(hi, p);
      // The unwrapped phase is PM - 180 there (unwrapped_phase).
      if (plottable(mg.pm_frequency, e.data.w) && std::isfinite(mg.phase_margin))
        marks += segment(mg.pm_frequency, -180, e.data.at(e.data.l[i].phase, e.data.row(mg.pm_frequency)), g);
      plot += fmt::format("{}{} using 1:{} with lines lw 1.5 lc rgb {} notitle", g ? ", " : "", file_of(e),
                          e.data.l[i].phase, color(g));
    }
    s += hline(-180);
    const double span = std::isfinite(hi - lo) ? hi - lo : 360;
    s += fmt::format("set ylabel 'phase [deg]'\nset ytics {}\nset yrange [*:*]\n",
                     span <= 200 ? 30 : span <= 400 ? 45 : span <= 800 ? 90 : 180);
    s += marks + "plot " + plot + "\n";
  }
  return {file, s + "unset multiplot\nset output\n"};
}

// The Nyquist plot of l_i around -1: the unit circle, the disk each case's
// disk margin keeps l out of, the -1 point; w < 0 dashed.
gnuplot::Figure nyquist(const Kind& k) {
  const std::size_t m = k.entries.front().data.l.size();
  const std::string file = "nyquist_" + k.file_suffix + ".png";
  constexpr double half = 3;  // the view: |Re l + 1|, |Im l| <= half
  std::string s = start(file, m == 1 ? 820 : 560 * m, m == 1 ? 940 : 760);
  s += "set clip two\nset size ratio -1\nset key below\n";
  s += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", -1 - half, -1 + half, -half, half);
  s += multiplot(1, m,
                 k.title, std::string("Nyquist plot of ") + (m == 1 ? "L" : "l_i") +
                     fmt::format(", the view clipped to |Re + 1|, |Im| ≤ {} (dashed: ω < 0)", half));
  for (std::size_t i = 0; i < m; ++i) {
    const std::string l = m == 1 ? "L" : fmt::format("l_{}", i + 1);
    s += "unset object\nunset label\n" + channel_title(k, i);
    s += fmt::format("set xlabel 'Re {0}'\nset ylabel 'Im {0}'\n", l);
    s += "set object circle at 0,0 size 1 fs empty border lc rgb 'gray50' dt 2 lw 1 back\n";
    s += "set label '-1' at -1,0 point pt 1 ps 2.5 lw 2 lc rgb 'black' offset 0.8,0.8 front\n";
    std::string plot;
    for (std::size_t g = 0; g < k.entries.size(); ++g) {
      const Entry& e = k.entries[g];
      const StabilityMargins& mg = e.loop->input[i];
      const double alpha = mg.disk_margin;
      if (alpha > 0 && alpha < 2) {  // l stays out of the disk on [-(2+a)/(2-a), -(2-a)/(2+a)]
        const double gmin = (2 - alpha) / (2 + alpha), gmax = (2 + alpha) / (2 - alpha);
        s += fmt::format("set object circle at {:.10g},0 size {:.10g} fs empty border lc rgb {} dt 3 lw 1.5 back\n",
                         -(gmin + gmax) / 2, (gmax - gmin) / 2, color(g));
      }
      // Several panels side by side: the short form, to fit the key under each.
      const std::string key =
          m == 1 ? fmt::format("{}: disk margin {} (gain ×{}, phase ±{} deg)", plain_text(e.name), number(alpha),
                               number(mg.disk_gain_margin), number(mg.disk_phase_margin, "{:.1f}"))
                 : fmt::format("{}: disk margin {}", plain_text(e.name), number(alpha));
      const Channel& c = e.data.l[i];
      plot += fmt::format("{0}{1} using {2}:{3} with lines lw 1.5 lc rgb {4} title {5}, "
                          "{1} using {2}:(-${3}) with lines lw 1 dt 2 lc rgb {4} notitle",
                          g ? ", " : "", file_of(e), c.re, c.im, color(g), quote(key));
    }
    plot += ", keyentry with lines lw 1 dt 2 lc rgb 'gray50' title 'unit circle'"
            ", keyentry with lines lw 1.5 dt 3 lc rgb 'black' title 'the disk of the disk margin'";
    s += "plot " + plot + "\n";
  }
  return {file, s + "unset multiplot\nset output\n"};
}

// |S| and |T| at the plant input with the peaks Ms, Mt marked; several
// inputs: the largest singular value solid, the smallest dashed.
gnuplot::Figure sensitivity(const Kind& k) {
  const Entry& e0 = k.entries.front();
  const bool scalar = e0.data.S.scalar;
  const std::string file = "sensitivity_" + k.file_suffix + ".png";
  std::string s = start(file, 900, 760);
  s += multiplot(2, 1,
                 k.title, std::string(scalar ? "sensitivity S and complementary sensitivity T at the plant input"
                                          : "singular values of S and T at the plant input (largest solid, "
                                            "smallest dashed)"));
  s += frequency_axis(k);
  struct Panel {
    const char* name;
    Block Response::*block;
    design::PeakGain LoopAnalysis::*peak;
    const char* peak_name;
    const char* key;  // where the curves leave room: |S| is small at low frequency, |T| at high
  };
  for (const Panel& p : {Panel{"S", &Response::S, &LoopAnalysis::Ms, "M_s", "bottom right"},
                         Panel{"T", &Response::T, &LoopAnalysis::Mt, "M_t", "bottom left"}}) {
    s += fmt::format("unset arrow\nunset label\nset key {}\n", p.key) + nyquist_line(k) + hline(0);
    s += fmt::format("set ylabel {}\nset yrange [-80<*:*]\n",
                     quote(scalar ? fmt::format("|{}| [dB]", p.name) : fmt::format("σ({}) [dB]", p.name)));
    std::string plot;
    for (std::size_t g = 0; g < k.entries.size(); ++g) {
      const Entry& e = k.entries[g];
      const design::PeakGain& pk = e.loop->*(p.peak);
      const Block& b = e.data.*(p.block);
      if (plottable(pk.frequency, e.data.w) && std::isfinite(pk.value) && pk.value > 0)
        s += fmt::format("set label '' at {:.10g}, first {:.10g} point pt 7 ps 1.3 lc rgb {} front\n", pk.frequency,
                         dB(pk.value), color(g));
      const std::string key = fmt::format("{}: {} {} ({} dB) at {} rad/s", plain_text(e.name), p.peak_name,
                                          number(pk.value, "{:.2f}"), number(dB(pk.value), "{:.1f}"),
                                          number(pk.frequency));
      plot += fmt::format("{}{} using 1:(20*log10(${})) with lines lw 1.5 lc rgb {} title {}", g ? ", " : "",
                          file_of(e), b.first, color(g), quote(key));
      if (!b.scalar)
        plot += fmt::format(", {} using 1:(20*log10(${})) with lines lw 1.5 dt 2 lc rgb {} notitle", file_of(e),
                            b.first + 1, color(g));
    }
    plot += fmt::format(", keyentry with points pt 7 ps 1.3 lc rgb 'black' title 'the peak {}'", p.peak_name);
    s += "plot " + plot + "\n";
  }
  return {file, s + "unset multiplot\nset output\n"};
}

std::string kind_title(const scenario::Scenario& s, const LoopAnalysis& a) {
  std::string t = plain_text(s.name) + ": ";
  if (!a.sampled) return t + "continuous loop";
  return t + "sampled loop, T_s = " + text::format_number(a.Ts) + " s" +
         (a.one_sample_delay ? ", one sample of delay" : "") +
         (a.input_delay > 0 ? ", input delay " + text::format_number(a.input_delay) + " s" : "");
}

std::vector<std::string> input_labels(const scenario::Scenario& s, Eigen::Index m) {
  std::vector<std::string> v;
  if (m < 2) return v;
  for (Eigen::Index i = 0; i < m; ++i) {
    std::string label = fmt::format("input {}", i + 1);
    if (s.plant.info && static_cast<std::size_t>(m) == s.plant.plant().inputs.size()) {
      const sim::Channel& c = s.plant.plant().inputs[static_cast<std::size_t>(i)];
      label += ": " + plain_text(c.name + (c.unit.empty() ? "" : " [" + c.unit + "]"));
    }
    v.push_back(label);
  }
  return v;
}

}  // namespace

std::string loop_kind(const LoopAnalysis& a) { return a.sampled ? "sampled" : "continuous"; }

FrequencyRange figure_range(const LoopAnalysis& a) {
  const std::vector<double>& g = a.grid;
  if (g.empty()) return {};
  std::vector<double> wn;
  for (const design::ComplexVector& v : {a.poles, design::poles(a.systems.loop_input)})
    for (Eigen::Index i = 0; i < v.size(); ++i) wn.push_back(std::abs(design::s_equivalent(v[i], a.Ts)));
  const double fastest = wn.empty() ? 0 : *std::max_element(wn.begin(), wn.end());
  double slowest = std::numeric_limits<double>::infinity();
  for (const double x : wn)
    if (x > 1e-6 * fastest) slowest = std::min(slowest, x);
  for (const StabilityMargins& m : a.input)
    for (const double x : m.pm_frequencies) slowest = std::min(slowest, 10 * x);
  const double hi = g.back();
  return {std::min(hi / 1e3, std::max(g.front(), slowest / 100)), hi};
}

FrequencyRange merge(FrequencyRange a, FrequencyRange b) {
  if (!(a.hi > 0)) return b;
  if (!(b.hi > 0)) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

std::vector<double> figure_grid(const LoopAnalysis& a, FrequencyRange range, std::size_t points) {
  const double lo = range.lo, hi = range.hi;
  if (!(lo > 0 && hi > lo)) return {};
  points = std::max<std::size_t>(points, 2);
  std::vector<double> w;
  const double decades = std::log10(hi / lo);
  for (std::size_t k = 0; k < points; ++k)
    w.push_back(lo * std::pow(10.0, decades * static_cast<double>(k) / static_cast<double>(points - 1)));
  w.back() = hi;
  // The analysis grid's clusters: points closer to both neighbours than one step of w.
  const std::vector<double>& g = a.grid;
  const double step = std::pow(10.0, decades / static_cast<double>(points - 1));
  for (std::size_t k = 1; k + 1 < g.size(); ++k)
    if (g[k + 1] / g[k - 1] < step && g[k] > lo && g[k] < hi) w.push_back(g[k]);
  const auto mark = [&](double x) {
    if (std::isfinite(x) && x > lo && x < hi) w.push_back(x);
  };
  for (const StabilityMargins& m : a.input) {
    for (const double x : m.gm_frequencies) mark(x);
    for (const double x : m.pm_frequencies) mark(x);
    mark(m.disk_frequency);
  }
  mark(a.Ms.frequency);
  mark(a.Mt.frequency);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

std::string loop_csv(const LoopAnalysis& a, FrequencyRange range) { return csv(evaluate(a, range)); }

std::vector<LoopColumn> loop_columns(const LoopAnalysis& a, FrequencyRange range, bool bode) {
  return evaluate(a, range, bode).cols;
}

std::string loop_csv_path(const std::string& case_name, const LoopAnalysis& a) {
  return slug(case_name) + "_" + loop_kind(a) + ".csv";
}

std::vector<std::string> write_loop_figures(const StagedDir& dir, const scenario::Scenario& s,
                                            const std::vector<studies::CaseAnalysis>& cases) {
  std::vector<std::string> files;
  std::vector<gnuplot::Figure> figures;
  for (const bool sampled : {false, true}) {
    std::vector<std::pair<std::string, const LoopAnalysis*>> loops;
    FrequencyRange range;
    for (const studies::CaseAnalysis& c : cases) {
      const LoopAnalysis* a = sampled ? (c.sampled ? &*c.sampled : nullptr) : &c.continuous;
      if (a && !a->grid.empty()) {
        loops.emplace_back(c.name, a);
        range = merge(range, figure_range(*a));
      }
    }
    if (loops.empty()) continue;
    Kind k;
    for (const auto& [name, a] : loops) {
      Entry e{name, loop_csv_path(name, *a), a, evaluate(*a, range)};
      dir.write(e.csv, csv(e.data));
      files.push_back(e.csv);
      k.entries.push_back(std::move(e));
    }
    k.file_suffix = loop_kind(k.first());
    k.title = kind_title(s, k.first());
    k.inputs = input_labels(s, k.first().systems.m);
    for (gnuplot::Figure (*figure)(const Kind&) : {&bode, &nyquist, &sensitivity}) {
      figures.push_back(figure(k));
      files.push_back(figures.back().file);
    }
  }
  gnuplot::render(dir, "", figures, "loop_figures.gp",
                  "# Generated by adrc analyze --out: gnuplot loop_figures.gp in this folder re-renders the figures "
                  "from the CSVs.\n");
  files.push_back("loop_figures.gp");
  return files;
}

}  // namespace adrc::report

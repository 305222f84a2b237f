#include "adrc/design/margins.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <string>

#include "adrc/design/error.hpp"

namespace adrc::design {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A root of f in [a, b] (f(a), f(b) of opposite signs) to about 2 ulp.
template <class F>
double refine(F f, double a, double b, double fa, double fb) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  std::uintmax_t iters = 200;
  const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52),
                                                   iters);
  return 0.5 * (r.first + r.second);
}

double wrap_phase_margin(double pm) {  // into (-180, 180]
  pm = std::fmod(pm, 360.0);
  if (pm > 180) pm -= 360;
  if (pm <= -180) pm += 360;
  return pm;
}

}  // namespace

double disk_margin_from_peak(double peak) { return peak > 0 ? 1.0 / peak : kInf; }

std::vector<double> frequency_grid(const std::vector<std::complex<double>>& features, double Ts) {
  const double nyquist = Ts > 0 ? kPi / Ts : kInf;
  double lo = kInf, hi = 0;
  std::vector<double> w;
  for (const auto& f : features) {
    const double wn = std::abs(f);
    if (!(wn > 0) || !std::isfinite(wn)) continue;
    lo = std::min(lo, wn);
    hi = std::max(hi, wn);
    // A lightly damped feature: |l| varies over a width ~ zeta wn around wn.
    const double zeta = std::abs(f.real()) / wn;
    if (zeta < 0.5) {
      const double width = std::max(zeta, 1e-6) * wn;
      for (int k = -24; k <= 24; ++k) {
        const double x = wn + width * k / 8.0;
        if (x > 0) w.push_back(x);
      }
    }
  }
  if (!(lo < kInf)) lo = hi = 1;
  lo /= 100;
  hi = Ts > 0 ? nyquist : hi * 100;
  if (!(lo < hi / 1e4)) lo = std::min(lo, hi / 1e4);
  const double decades = std::log10(hi / lo);
  const int n = std::max(2, static_cast<int>(std::ceil(60 * decades)) + 1);
  for (int k = 0; k < n; ++k) w.push_back(lo * std::pow(10.0, decades * k / (n - 1)));
  w.push_back(hi);
  std::sort(w.begin(), w.end());
  w.erase(std::remove_if(w.begin(), w.end(), [&](double x) { return x < lo || x > hi; }), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

StabilityMargins margins(const LoopGain& l, const std::vector<double>& grid, double Ts) {
  std::vector<std::complex<double>> v(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) v[k] = l(grid[k]);
  return margins(l, grid, v, Ts);
}

StabilityMargins margins(const LoopGain& l, const std::vector<double>& grid,
                         const std::vector<std::complex<double>>& v, double Ts) {
  if (v.size() != grid.size())
    throw DesignError("margins: " + std::to_string(v.size()) + " values for " + std::to_string(grid.size()) +
                      " frequencies");
  StabilityMargins m;
  const std::size_t K = grid.size();
  const auto logmag = [&](double w) { return std::log(std::abs(l(w))); };
  const auto imag = [&](double w) { return l(w).imag(); };

  for (std::size_t k = 0; k + 1 < K; ++k) {
    const double a = grid[k], b = grid[k + 1];
    // Gain crossover: |l| = 1.
    const double ga = std::log(std::abs(v[k])), gb = std::log(std::abs(v[k + 1]));
    if (std::isfinite(ga) && std::isfinite(gb) && ((ga < 0) != (gb < 0) || gb == 0) && !(ga == 0 && k > 0)) {
      const double w = refine(logmag, a, b, ga, gb);
      const double pm = wrap_phase_margin(180 + std::arg(l(w)) * 180 / kPi);
      m.phase_margins.push_back(pm);
      m.pm_frequencies.push_back(w);
      m.delay_margins.push_back((pm < 0 ? pm + 360 : pm) * kPi / 180 / w);
    }
    // Phase crossover: l real and negative.
    const double ia = v[k].imag(), ib = v[k + 1].imag();
    if (std::isfinite(ia) && std::isfinite(ib) && ((ia < 0) != (ib < 0) || ib == 0) && !(ia == 0 && k > 0)) {
      const double w = refine(imag, a, b, ia, ib);
      const std::complex<double> lw = l(w);
      if (lw.real() < 0 && std::isfinite(lw.real())) {
        m.gain_margins.push_back(1 / std::abs(lw));
        m.gm_frequencies.push_back(w);
      }
    }
  }
  // A sampled loop is real at the Nyquist frequency: a phase crossover there
  // if l(-1) < 0 (a sign change of Im l is not seen at the grid's end).
  if (Ts > 0 && K > 0 && std::abs(grid[K - 1] * Ts - kPi) < 1e-12 && v[K - 1].real() < 0 &&
      (m.gm_frequencies.empty() || m.gm_frequencies.back() < grid[K - 1] * (1 - 1e-9))) {
    m.gain_margins.push_back(1 / std::abs(v[K - 1].real()));
    m.gm_frequencies.push_back(grid[K - 1]);
  }
  // The summary (Octave's margin.m).
  double best_above = kInf, best_below = 0;
  double w_above = m.gm_frequency, w_below = m.gm_frequency;
  for (std::size_t i = 0; i < m.gain_margins.size(); ++i) {
    const double g = m.gain_margins[i];
    if (g >= 1 && g < best_above) best_above = g, w_above = m.gm_frequencies[i];
    if (g < 1 && g > best_below) best_below = g, w_below = m.gm_frequencies[i];
  }
  if (best_above < kInf)
    m.gain_margin = best_above, m.gm_frequency = w_above;
  else if (best_below > 0)
    m.gain_margin = best_below, m.gm_frequency = w_below;
  for (std::size_t i = 0; i < m.phase_margins.size(); ++i) {
    if (std::abs(m.phase_margins[i]) < std::abs(m.phase_margin))
      m.phase_margin = m.phase_margins[i], m.pm_frequency = m.pm_frequencies[i];
    if (m.delay_margins[i] < m.delay_margin) m.delay_margin = m.delay_margins[i], m.dm_frequency = m.pm_frequencies[i];
  }

  // Disk margin: the peak of |S - 1/2| on the grid, refined by Brent's method.
  const auto dev = [&](double w) { return -std::abs(1.0 / (1.0 + l(w)) - 0.5); };
  std::size_t kmax = 0;
  double peak = -1;
  for (std::size_t k = 0; k < K; ++k) {
    const double h = std::abs(1.0 / (1.0 + v[k]) - 0.5);
    if (!(h <= peak)) peak = h, kmax = k;  // a NaN (l = -1 exactly) wins: no margin
  }
  double wpeak = K ? grid[kmax] : m.disk_frequency;
  if (std::isfinite(peak) && K > 2 && kmax > 0 && kmax + 1 < K) {
    std::uintmax_t iters = 100;
    const auto r = boost::math::tools::brent_find_minima(dev, grid[kmax - 1], grid[kmax + 1], 52, iters);
    if (-r.second > peak) peak = -r.second, wpeak = r.first;
  }
  if (!std::isfinite(peak)) peak = kInf;
  m.disk_margin = disk_margin_from_peak(peak);
  m.disk_frequency = wpeak;
  const double a = m.disk_margin;
  m.disk_gain_margin = a < 2 ? (2 + a) / (2 - a) : kInf;
  m.disk_phase_margin = 2 * std::atan(a / 2) * 180 / kPi;
  return m;
}

}  // namespace adrc::design

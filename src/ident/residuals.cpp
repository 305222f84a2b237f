// compare's fit and resid's correlation tests (ident/identify.hpp).
#include <cmath>
#include <vector>

#include "adrc/ident/error.hpp"
#include "internal.hpp"

namespace adrc::ident {

double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat) {
  if (y.size() != yhat.size() || y.empty()) throw DataError("fit_percent: y and yhat must have one equal, non-zero length");
  double mean = 0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double err = 0, spread = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    err += (y[k] - yhat[k]) * (y[k] - yhat[k]);
    spread += (y[k] - mean) * (y[k] - mean);
  }
  return 100 * (1 - std::sqrt(err) / std::sqrt(spread));
}

namespace detail {

Residuals residual_tests(const std::vector<ExperimentFit>& fits, const std::vector<std::vector<bool>>& use, int lags) {
  // The stretches of consecutive samples used, residuals and inputs with their means removed.
  std::vector<std::vector<double>> es, us;
  double emean = 0, umean = 0;
  int N = 0;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const ExperimentFit& f = fits[i];
    std::vector<double> e, u;
    for (std::size_t k = 0; k <= f.t.size(); ++k) {
      if (k < f.t.size() && use[i][k]) {
        e.push_back(f.y[k] - f.yhat[k]);
        u.push_back(f.u[k]);
        emean += e.back();
        umean += u.back();
        ++N;
      } else if (!e.empty()) {
        es.push_back(e);
        us.push_back(u);
        e.clear();
        u.clear();
      }
    }
  }
  Residuals r;
  r.samples = N;
  if (N == 0) return r;
  emean /= N;
  umean /= N;
  double ee = 0, uu = 0;
  for (std::size_t s = 0; s < es.size(); ++s)
    for (std::size_t k = 0; k < es[s].size(); ++k) {
      es[s][k] -= emean;
      us[s][k] -= umean;
      ee += es[s][k] * es[s][k];
      uu += us[s][k] * us[s][k];
    }
  r.bound = 2.58 / std::sqrt(static_cast<double>(N));
  for (int lag = 0; lag <= lags; ++lag) {
    double a = 0, c = 0;
    for (std::size_t s = 0; s < es.size(); ++s)
      for (std::size_t k = static_cast<std::size_t>(lag); k < es[s].size(); ++k) {
        a += es[s][k] * es[s][k - static_cast<std::size_t>(lag)];
        c += es[s][k] * us[s][k - static_cast<std::size_t>(lag)];
      }
    r.autocorrelation.push_back(ee > 0 ? a / ee : 0.0);
    r.crosscorrelation.push_back(ee > 0 && uu > 0 ? c / std::sqrt(ee * uu) : 0.0);
    if (lag >= 1 && std::abs(r.autocorrelation.back()) > r.bound) r.auto_outside.push_back(lag);
    if (std::abs(r.crosscorrelation.back()) > r.bound) r.cross_outside.push_back(lag);
  }
  return r;
}

}  // namespace detail
}  // namespace adrc::ident

// Fitting a model structure (ident/model.hpp) to measured experiments by
// output error, as MATLAB's procest: the simulated output (zero-order hold,
// ident/model_sim.hpp) against the measured one, in least squares, with
// Ceres Solver (Levenberg-Marquardt, the exact Jacobian by automatic
// differentiation, the parameters' bounds). Results as MATLAB's compare and
// resid give them: the fit in percent, the residuals' auto- and
// cross-correlations with 99% bounds; every estimate with its standard error
// from the Jacobian at the optimum, cov = s^2 (J'J)^-1, s^2 = SSR/(N - p).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "adrc/design/types.hpp"
#include "adrc/ident/data.hpp"
#include "adrc/ident/model.hpp"

namespace adrc::ident {

// Which samples validate: none (the estimation data also report the fit),
// a whole experiment (its name or 0-based index), or a time range [a, b] of
// every experiment (the model runs over the whole record; only the samples
// outside [a, b] are fitted).
struct Validation {
  enum class Kind { none, experiment, time } kind = Kind::none;
  std::string experiment;
  double from = 0, to = 0;
};
// "experiment:K" or "time:A..B"; a DataError otherwise.
Validation parse_validation(const std::string& text);

struct IdentifyOptions {
  ModelSpec model;
  Validation validation;
  std::optional<std::vector<double>> initial;  // theta to start from (no automatic guess, no multi-start)
  bool multi_start = true;                     // several starts of the dead time (and of a second pole)
  int max_iterations = 200;
  int lags = 25;                               // resid's lags 0..lags
};

struct Estimate {
  std::string name, meaning;
  double value = 0, std_error = 0;
  double lower = 0, upper = 0;  // the bounds of the fit
  bool at_bound = false;
  double ci95_low() const { return value - 1.959963984540054 * std_error; }
  double ci95_high() const { return value + 1.959963984540054 * std_error; }
};

struct ExperimentFit {
  std::string name;
  std::vector<double> t, u, y, yhat;
  std::vector<bool> estimation;  // the samples fitted
  bool validation = false;       // a validation experiment (its initial values fitted alone)
  std::vector<Estimate> initial; // y0, or x0 and f0 (of a validation experiment: fitted and its SE taken with theta fixed)
  double fit_percent = 0;        // compare's fit on this experiment's validation samples (or all, without)
};

// resid: correlations of the residuals e on the validation samples (the
// estimation samples without validation), lags 0..lags within each
// contiguous stretch, and the 99% bound 2.58/sqrt(N).
struct Residuals {
  std::vector<double> autocorrelation;    // R_e(k) / R_e(0), k = 0..lags
  std::vector<double> crosscorrelation;   // R_eu(k) / sqrt(R_e(0) R_u(0)), u leading by k
  double bound = 0;
  int samples = 0;
  std::vector<int> auto_outside, cross_outside;  // the lags beyond the bound (auto: k >= 1)
};

struct IdentifyResult {
  ModelSpec model;
  std::string input_name, output_name;
  std::vector<Estimate> parameters;  // theta
  design::Matrix covariance;         // of theta
  std::vector<ExperimentFit> experiments;
  LtiModel lti;                      // at the estimate
  double ssr = 0, sigma2 = 0;
  int samples = 0, parameter_count = 0;  // N and p of the estimation (theta and every eta)
  double fit_percent = 0;            // on the validation samples, or the estimation's without validation
  bool validated = false;
  Residuals residuals;
  double median_step = 0;
  int iterations = 0, starts = 0;
  std::string termination;
  std::vector<std::string> warnings;  // a poor fit by its own tests
};

// A DataError when the data cannot identify the model (a constant or
// rank-deficient input, too few samples, an unknown validation experiment).
IdentifyResult identify(const std::vector<Experiment>& data, const IdentifyOptions& options);

// The model's output at (t, u) of one experiment, for theta and eta.
std::vector<double> simulate_model(const ModelSpec& m, const std::vector<double>& theta, const std::vector<double>& eta,
                                   const std::vector<double>& t, const std::vector<double>& u);

// MATLAB's compare: 100 (1 - ||y - yhat|| / ||y - mean(y)||).
double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat);

}  // namespace adrc::ident

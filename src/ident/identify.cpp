// The output-error fit of ident/identify.hpp, with Ceres Solver.
#include "adrc/ident/identify.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/error.hpp"
#include "internal.hpp"
#include "model_sim.hpp"

namespace adrc::ident {
namespace {

constexpr int kStride = 4;  // Jets of 4: a first-order model with its y0 in one pass

// The residuals y - yhat of one experiment's fitted samples, and their
// Jacobian by forward-mode automatic differentiation (Ceres' Jets, in passes
// of kStride parameters), into buffers kept between evaluations (the
// problem is evaluated on one thread).
class ExperimentCost : public ceres::CostFunction {
 public:
  using Jet = ceres::Jet<double, kStride>;
  ExperimentCost(const ModelSpec& m, const Experiment& e, const std::vector<bool>& mask, int ntheta, int neta)
      : model_(m), data_(e), mask_(mask), ntheta_(ntheta), neta_(neta) {
    set_num_residuals(static_cast<int>(std::count(mask.begin(), mask.end(), true)));
    mutable_parameter_block_sizes()->push_back(ntheta);
    mutable_parameter_block_sizes()->push_back(neta);
  }

  bool Evaluate(double const* const* p, double* r, double** J) const override {
    const std::size_t N = data_.t.size();
    if (J == nullptr) {
      y_.resize(N);
      detail::simulate(model_, p[0], p[1], data_.t, data_.u, y_.data());
      return write(r, [&](std::size_t k) { return y_[k]; });
    }
    const int total = ntheta_ + neta_;
    jets_.resize(N);
    std::vector<Jet> theta(static_cast<std::size_t>(ntheta_)), eta(static_cast<std::size_t>(neta_));
    for (int first = 0; first < total; first += kStride) {
      for (int i = 0; i < total; ++i) {
        Jet& v = i < ntheta_ ? theta[static_cast<std::size_t>(i)] : eta[static_cast<std::size_t>(i - ntheta_)];
        v = Jet(i < ntheta_ ? p[0][i] : p[1][i - ntheta_]);
        if (i >= first && i < first + kStride) v.v[i - first] = 1;
      }
      detail::simulate(model_, theta.data(), eta.data(), data_.t, data_.u, jets_.data());
      if (first == 0 && !write(r, [&](std::size_t k) { return jets_[k].a; })) return false;
      std::size_t row = 0;
      for (std::size_t k = 0; k < N; ++k) {
        if (!mask_[k]) continue;
        for (int i = first; i < std::min(total, first + kStride); ++i) {
          const double d = -jets_[k].v[i - first];
          if (i < ntheta_) {
            if (J[0]) J[0][row * static_cast<std::size_t>(ntheta_) + static_cast<std::size_t>(i)] = d;
          } else if (J[1]) {
            J[1][row * static_cast<std::size_t>(neta_) + static_cast<std::size_t>(i - ntheta_)] = d;
          }
        }
        ++row;
      }
    }
    return true;
  }

 private:
  template <class F>
  bool write(double* r, const F& yhat) const {
    std::size_t j = 0;
    for (std::size_t k = 0; k < data_.t.size(); ++k)
      if (mask_[k]) {
        r[j] = data_.y[k] - yhat(k);
        if (!std::isfinite(r[j])) return false;
        ++j;
      }
    return true;
  }

  const ModelSpec& model_;
  const Experiment& data_;
  const std::vector<bool>& mask_;
  int ntheta_, neta_;
  mutable std::vector<double> y_;
  mutable std::vector<Jet> jets_;
};

struct Fit {
  std::vector<double> theta;
  std::vector<std::vector<double>> eta;  // per experiment (empty: not in this problem)
  double cost = std::numeric_limits<double>::infinity();
  ceres::Solver::Summary summary;
};

struct Setup {
  const std::vector<Experiment>* data;
  std::vector<std::vector<bool>> masks;
  ModelSpec model;
  std::vector<double> lower, upper;  // theta's bounds of the fit
  int max_iterations;
};

// A problem over theta and the eta of the experiments `which` (their masks'
// samples), theta constant if asked; storage stays in `fit`.
std::unique_ptr<ceres::Problem> make_problem(const Setup& s, Fit& fit, const std::vector<std::size_t>& which,
                                             const std::vector<std::vector<bool>>& masks, bool theta_constant) {
  ceres::Problem::Options po;
  auto problem = std::make_unique<ceres::Problem>(po);
  const int ntheta = static_cast<int>(fit.theta.size());
  for (const std::size_t i : which) {
    auto* cost = new ExperimentCost(s.model, (*s.data)[i], masks[i], ntheta, static_cast<int>(fit.eta[i].size()));
    problem->AddResidualBlock(cost, nullptr, fit.theta.data(), fit.eta[i].data());
  }
  if (theta_constant) {
    problem->SetParameterBlockConstant(fit.theta.data());
  } else {
    for (int j = 0; j < ntheta; ++j) {
      if (std::isfinite(s.lower[j])) problem->SetParameterLowerBound(fit.theta.data(), j, s.lower[j]);
      if (std::isfinite(s.upper[j])) problem->SetParameterUpperBound(fit.theta.data(), j, s.upper[j]);
    }
  }
  return problem;
}

void solve(const Setup& s, ceres::Problem& problem, Fit& fit) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = s.max_iterations;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-14;
  o.logging_type = ceres::SILENT;
  o.num_threads = 1;
  ceres::Solve(o, &problem, &fit.summary);
  fit.cost = fit.summary.final_cost;
}

// The standard errors of the blocks (in order), cov = s^2 (J'J)^-1.
Eigen::MatrixXd covariance(ceres::Problem& problem, const std::vector<double*>& blocks, double sigma2, bool& singular) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = blocks;
  double cost = 0;
  ceres::CRSMatrix crs;
  problem.Evaluate(eo, &cost, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
  const double top = es.eigenvalues().maxCoeff();
  singular = !(es.eigenvalues().minCoeff() > 1e-14 * top) || !(top > 0);
  if (singular) return Eigen::MatrixXd::Constant(JtJ.rows(), JtJ.cols(), std::numeric_limits<double>::infinity());
  return sigma2 * es.eigenvectors() * es.eigenvalues().cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
}

bool at_bound(double v, double lo, double hi, double scale) {
  const double tol = 1e-6 * std::max(std::abs(v), scale);
  return (std::isfinite(lo) && v - lo <= tol) || (std::isfinite(hi) && hi - v <= tol);
}

std::string lag_list(const std::vector<int>& lags) {
  std::string s;
  for (std::size_t i = 0; i < lags.size() && i < 8; ++i) s += (i ? ", " : "") + std::to_string(lags[i]);
  if (lags.size() > 8) s += ", ... (" + std::to_string(lags.size()) + " lags)";
  return s;
}

}  // namespace

std::vector<double> simulate_model(const ModelSpec& m, const std::vector<double>& theta, const std::vector<double>& eta,
                                   const std::vector<double>& t, const std::vector<double>& u) {
  if (theta.size() != model_parameters(m).size() || eta.size() != experiment_parameters(m).size() ||
      t.size() != u.size() || t.empty())
    throw DataError("simulate_model " + model_name(m) + ": expected " + std::to_string(model_parameters(m).size()) +
                    " model and " + std::to_string(experiment_parameters(m).size()) +
                    " experiment parameters and t, u of one non-zero length");
  std::vector<double> y(t.size());
  detail::simulate(m, theta.data(), eta.data(), t, u, y.data());
  return y;
}

IdentifyResult identify(const std::vector<Experiment>& data, const IdentifyOptions& options) {
  if (data.empty()) throw DataError("identify: no experiments");
  const ModelSpec& m = options.model;
  Setup s{&data, detail::estimation_masks(data, options.validation), m, {}, {}, options.max_iterations};
  detail::check_excitation(data, s.masks, m);
  const double h = detail::median_step(data);
  double duration = 0;
  for (const Experiment& e : data) duration = std::max(duration, e.t.back() - e.t.front());
  const std::vector<ParameterInfo> info = model_parameters(m), einfo = experiment_parameters(m);
  for (const ParameterInfo& p : info) {
    s.lower.push_back(p.strict ? std::max(p.lower, 1e-6 * h) : p.lower);
    s.upper.push_back(p.name == "Td" ? duration : p.upper);
  }

  std::vector<std::size_t> estimation, validation;
  for (std::size_t i = 0; i < data.size(); ++i) (s.masks[i].empty() ? validation : estimation).push_back(i);

  std::vector<std::vector<double>> starts;
  if (options.initial) {
    if (options.initial->size() != info.size())
      throw DataError("identify: initial guess of " + std::to_string(options.initial->size()) + " values, expected " +
                      std::to_string(info.size()) + " for " + model_name(m));
    starts.push_back(*options.initial);
  } else {
    starts = detail::initial_guesses(data, s.masks, m, h, options.multi_start);
  }

  Fit best;
  int iterations = 0;
  for (std::vector<double> theta : starts) {
    for (std::size_t j = 0; j < theta.size(); ++j) theta[j] = std::clamp(theta[j], s.lower[j], s.upper[j]);
    Fit fit;
    fit.theta = theta;
    fit.eta.resize(data.size());
    for (const std::size_t i : estimation) fit.eta[i] = detail::initial_eta(data[i], m);
    auto problem = make_problem(s, fit, estimation, s.masks, false);
    solve(s, *problem, fit);
    iterations += static_cast<int>(fit.summary.iterations.size());
    if (fit.cost < best.cost) best = fit;
  }
  if (!std::isfinite(best.cost))
    throw DataError("identify " + model_name(m) + ": the model could not be simulated from any start: " +
                    best.summary.message);

  IdentifyResult r;
  r.model = m;
  r.input_name = data.front().input_name;
  r.output_name = data.front().output_name;
  r.median_step = h;
  r.starts = static_cast<int>(starts.size());
  r.iterations = iterations;
  r.termination = best.summary.message;
  for (const std::size_t i : estimation)
    r.samples += static_cast<int>(std::count(s.masks[i].begin(), s.masks[i].end(), true));
  r.parameter_count = static_cast<int>(info.size() + einfo.size() * estimation.size());
  r.ssr = 2 * best.cost;
  r.sigma2 = r.ssr / (r.samples - r.parameter_count);

  // Standard errors of theta and the estimation experiments' eta.
  auto problem = make_problem(s, best, estimation, s.masks, false);
  std::vector<double*> blocks{best.theta.data()};
  for (const std::size_t i : estimation) blocks.push_back(best.eta[i].data());
  bool singular = false;
  const Eigen::MatrixXd cov = covariance(*problem, blocks, r.sigma2, singular);
  const auto se = [&](Eigen::Index j) { return std::sqrt(std::max(0.0, cov(j, j))); };
  for (std::size_t j = 0; j < info.size(); ++j) {
    Estimate e{info[j].name, info[j].meaning, best.theta[j], se(static_cast<Eigen::Index>(j)), s.lower[j], s.upper[j]};
    e.at_bound = at_bound(e.value, e.lower, e.upper, h);
    r.parameters.push_back(e);
  }
  r.covariance = cov.topLeftCorner(static_cast<Eigen::Index>(info.size()), static_cast<Eigen::Index>(info.size()));
  r.lti = to_lti(m, best.theta);

  // Each validation experiment's own initial values, theta fixed.
  std::vector<std::vector<bool>> all(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) all[i].assign(data[i].t.size(), true);
  std::vector<std::vector<double>> eta_se(data.size());
  for (const std::size_t i : validation) {
    Fit v = best;
    v.eta[i] = detail::initial_eta(data[i], m);
    auto vp = make_problem(s, v, {i}, all, true);
    solve(s, *vp, v);
    const double s2 = 2 * v.cost / std::max<double>(1, static_cast<double>(data[i].t.size() - einfo.size()));
    bool sing = false;
    const Eigen::MatrixXd c = covariance(*vp, {v.eta[i].data()}, s2, sing);
    best.eta[i] = v.eta[i];
    for (Eigen::Index j = 0; j < c.rows(); ++j) eta_se[i].push_back(std::sqrt(std::max(0.0, c(j, j))));
  }
  Eigen::Index offset = static_cast<Eigen::Index>(info.size());
  for (const std::size_t i : estimation)
    for (std::size_t j = 0; j < einfo.size(); ++j) eta_se[i].push_back(se(offset++));

  // The fitted outputs, compare's fit and resid.
  r.validated = !validation.empty() || options.validation.kind == Validation::Kind::time;
  std::vector<std::vector<bool>> report(data.size());
  std::vector<double> ys, yhs;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Experiment& d = data[i];
    ExperimentFit f{d.name, d.t, d.u, d.y, simulate_model(m, best.theta, best.eta[i], d.t, d.u), {}, false, {}, 0};
    f.estimation = s.masks[i].empty() ? std::vector<bool>(d.t.size(), false) : s.masks[i];
    f.validation = s.masks[i].empty();
    for (std::size_t j = 0; j < einfo.size(); ++j)
      f.initial.push_back({einfo[j].name, einfo[j].meaning, best.eta[i][j], eta_se[i][j],
                           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false});
    for (std::size_t k = 0; k < d.t.size(); ++k) report[i].push_back(r.validated ? !f.estimation[k] : true);
    std::vector<double> y, yh;
    for (std::size_t k = 0; k < d.t.size(); ++k)
      if (report[i][k]) {
        y.push_back(d.y[k]);
        yh.push_back(f.yhat[k]);
      }
    if (y.empty()) {
      y = d.y;
      yh = f.yhat;
    } else {
      ys.insert(ys.end(), y.begin(), y.end());
      yhs.insert(yhs.end(), yh.begin(), yh.end());
    }
    f.fit_percent = fit_percent(y, yh);
    r.experiments.push_back(std::move(f));
  }
  r.fit_percent = fit_percent(ys, yhs);
  r.residuals = detail::residual_tests(r.experiments, report, options.lags);

  // A poor fit by its own tests.
  if (best.summary.termination_type != ceres::CONVERGENCE)
    r.warnings.push_back("the fit did not converge: " + best.summary.message);
  if (singular)
    r.warnings.push_back("the parameters are not identifiable from these data: J'J is singular at the optimum");
  const std::string b = text::general(r.residuals.bound, 3);
  if (!r.residuals.auto_outside.empty())
    r.warnings.push_back("residuals correlated: their autocorrelation is outside the 99% bound +-" + b + " at lag(s) " +
                         lag_list(r.residuals.auto_outside) + ": dynamics or coloured noise left unexplained");
  if (!r.residuals.cross_outside.empty())
    r.warnings.push_back("residuals correlated with the input: outside the 99% bound +-" + b + " at lag(s) " +
                         lag_list(r.residuals.cross_outside) + ": input dynamics the model misses");
  for (const Estimate& e : r.parameters) {
    if (e.at_bound)
      r.warnings.push_back(e.name + " = " + text::precise(e.value) + " is at a bound of the fit [" +
                           text::general(e.lower) + ", " + text::general(e.upper) + "]");
    if (!(e.std_error <= std::abs(e.value)))
      r.warnings.push_back(e.name + ": standard error " + text::general(e.std_error) + " larger than the estimate " +
                           text::general(e.value) + ": not determined by the data");
  }
  return r;
}

}  // namespace adrc::ident

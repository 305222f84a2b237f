// The checks that data can identify a model: enough samples for the
// parameters, an input that is not constant, and one that is persistently
// exciting of the model's order: the Toeplitz matrix of the input with as
// many lags as the model has parameters, and a column of ones, must have
// full rank (a step has it for every order; one sine, with any offset, has
// rank 3 of 4 and cannot pin down the three parameters of a first-order
// model with dead time).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/error.hpp"
#include "internal.hpp"

namespace adrc::ident::detail {

double median_step(const std::vector<Experiment>& data) {
  std::vector<double> steps;
  for (const Experiment& e : data)
    for (std::size_t k = 1; k < e.t.size(); ++k) steps.push_back(e.t[k] - e.t[k - 1]);
  if (steps.empty()) return 0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

void check_excitation(const std::vector<Experiment>& data, const std::vector<std::vector<bool>>& masks,
                      const ModelSpec& m) {
  const std::size_t ntheta = model_parameters(m).size(), neta = experiment_parameters(m).size();
  std::size_t N = 0, p = ntheta;
  std::string files;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (masks[i].empty()) continue;
    p += neta;
    N += static_cast<std::size_t>(std::count(masks[i].begin(), masks[i].end(), true));
    if (files.find(data[i].source) == std::string::npos) files += (files.empty() ? "" : ", ") + data[i].source;
  }
  if (N <= p)
    throw DataError(files + ": too few samples: " + std::to_string(N) + " estimation samples for " + std::to_string(p) +
                    " parameters of " + model_name(m) + " (" + std::to_string(ntheta) + " of the model, " +
                    std::to_string(neta) + " per experiment); expected more samples than parameters");

  // The pooled Gram matrix of the Toeplitz rows [1, u_k - mean, ..., u_{k-lags+1} - mean].
  const Eigen::Index lags = static_cast<Eigen::Index>(ntheta), width = lags + 1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(width, width);
  const Experiment* first = nullptr;
  bool varies = false;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (masks[i].empty()) continue;
    const Experiment& e = data[i];
    if (first == nullptr) first = &e;
    double mean = 0;
    for (const double u : e.u) mean += u;
    mean /= static_cast<double>(e.u.size());
    for (const double u : e.u) varies = varies || u != e.u.front();
    double spread = 0;
    for (const double u : e.u) spread = std::max(spread, std::abs(u - mean));
    if (spread == 0) spread = 1;
    Eigen::VectorXd row(width);
    row(0) = 1;
    for (std::size_t k = static_cast<std::size_t>(lags) - 1; k < e.u.size(); ++k) {
      for (Eigen::Index j = 0; j < lags; ++j) row(j + 1) = (e.u[k - static_cast<std::size_t>(j)] - mean) / spread;
      G.noalias() += row * row.transpose();
    }
  }
  const std::string column = first->source + ": column \"" + first->input_name + "\" (lines " +
                             std::to_string(first->line.front()) + ".." + std::to_string(first->line.back()) + ")";
  if (!varies)
    throw DataError(column + ": the input is constant (" + text::precise(first->u.front()) +
                    ") in every estimation experiment: it does not excite the model; apply a step, a PRBS or a "
                    "multisine");
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G, Eigen::EigenvaluesOnly).eigenvalues();
  const double top = ev.maxCoeff();
  const long rank = (ev.array() > 1e-10 * top).count();
  if (rank < width)
    throw DataError(column + ": the input is rank-deficient for " + model_name(m) + ": its Toeplitz matrix of " +
                    std::to_string(lags) + " lags (one per model parameter) and a constant has rank " +
                    std::to_string(rank) + " < " + std::to_string(width) +
                    " (singular values below 1e-5 of the largest): it does not excite the model's " +
                    std::to_string(lags) + " parameters; apply a step, a PRBS or a multisine");
}

}  // namespace adrc::ident::detail

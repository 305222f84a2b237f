// Private pieces of ident's fit: the checks of the data, the initial
// guesses and the residual tests, each in its own file.
#pragma once

#include <string>
#include <vector>

#include "adrc/ident/identify.hpp"

namespace adrc::ident::detail {

// The estimation samples of each experiment (empty: a validation experiment).
std::vector<std::vector<bool>> estimation_masks(const std::vector<Experiment>& data, const Validation& v);

// Refuses data that cannot identify the model: too few samples, a constant
// or rank-deficient input.
void check_excitation(const std::vector<Experiment>& data, const std::vector<std::vector<bool>>& masks,
                      const ModelSpec& m);

// The median sample step over all experiments.
double median_step(const std::vector<Experiment>& data);

// Starting points of theta (several for the multi-start), from a low-order
// ARX fit of the estimation data.
std::vector<std::vector<double>> initial_guesses(const std::vector<Experiment>& data,
                                                 const std::vector<std::vector<bool>>& masks, const ModelSpec& m,
                                                 double step, bool multi_start);
// eta to start from for one experiment.
std::vector<double> initial_eta(const Experiment& e, const ModelSpec& m);

// resid on the samples selected (per experiment), residual e = y - yhat.
Residuals residual_tests(const std::vector<ExperimentFit>& fits, const std::vector<std::vector<bool>>& use, int lags);

}  // namespace adrc::ident::detail

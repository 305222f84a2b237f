// The study engine's cached, budgeted evaluator, shared by the searches over
// scenario numbers (tune, the worst case; their NLopt phases run through
// nlopt_phase.hpp): each point of a search runs once (a one-row study), its
// row is kept in the history and its score in an E; a new point past the
// phase's budget throws BudgetSpent.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies::detail {

struct BudgetSpent {};  // a new evaluation past the phase's budget

template <class E>  // E: what a search sees of a row; the evaluator sets E::row
class Evaluator {
 public:
  using Point = std::vector<double>;

  // The evaluation at s: the cached one, or score(s, run(s)) kept.
  template <class Run, class Score>
  const E& at(const Point& s, Run&& run, Score&& score) {
    const auto it = cache_.find(s);
    if (it != cache_.end()) return evals_[it->second];
    if (evals_.size() >= budget_) throw BudgetSpent{};
    return record(s, run(s), score);
  }

  // Keeps r, the row already run at s (a probe), as its evaluation.
  template <class Score>
  const E& record(const Point& s, const ResultTable& r, Score&& score) {
    E e = score(s, r);
    e.row = history_.rows();
    if (history_.columns() == 0) history_ = r.select({});
    history_.append(r);
    cache_.emplace(s, evals_.size());
    evals_.push_back(std::move(e));
    return evals_.back();
  }

  void set_budget(std::size_t total_evaluations) { budget_ = total_evaluations; }
  const std::vector<E>& evaluations() const { return evals_; }
  const ResultTable& history() const { return history_; }

 private:
  std::map<Point, std::size_t> cache_;
  std::vector<E> evals_;
  ResultTable history_;
  std::size_t budget_ = static_cast<std::size_t>(-1);
};

}  // namespace adrc::studies::detail

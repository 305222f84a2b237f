// One NLopt phase over a cached, budgeted search (tune and worst_case share it).
#pragma once

#include <nlopt.hpp>

#include <cstddef>
#include <exception>
#include <stdexcept>
#include <vector>

#include "evaluator.hpp"

namespace adrc::studies::detail {

// NLopt's name of a result code, as tune and worst_case report it.
inline const char* nlopt_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::FAILURE: return "FAILURE";
    case nlopt::INVALID_ARGS: return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
    default: return "UNKNOWN";
  }
}

// Why NLopt's C callback stopped the phase. An evaluation throws BudgetSpent
// past the phase's budget (DIRECT checks maxeval only between iterations, and
// one iteration can divide many boxes) and Broken when the search is over (a
// worst case that cannot get worse); guard() records it and forces a stop.
struct PhaseStop {
  using BudgetSpent = detail::BudgetSpent;
  struct Broken {};
  bool budget = false, broken = false;
  std::exception_ptr error;

  template <class F>
  double guard(F&& evaluate) {
    try {
      return evaluate();
    } catch (const BudgetSpent&) {
      budget = true;
    } catch (const Broken&) {
      broken = true;
    } catch (...) {
      error = std::current_exception();
    }
    throw nlopt::forced_stop();
  }
};

// Runs opt from start with at most `budget` new evaluations of the search
// (which has evaluations() and set_budget(total)). An NLopt failure is a stop,
// not an error (the evaluations so far stand); an evaluation's own exception
// is rethrown; a spent budget reads MAXEVAL_REACHED.
template <class Search>
nlopt::result run_phase(nlopt::opt& opt, Search& s, std::vector<double> start, std::size_t budget, PhaseStop& stop) {
  opt.set_maxeval(static_cast<int>(budget));
  s.set_budget(s.evaluations().size() + budget);
  double f = 0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(start, f);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const std::invalid_argument&) {
    r = nlopt::INVALID_ARGS;
  } catch (const std::runtime_error&) {
    r = nlopt::FAILURE;
  }
  s.set_budget(static_cast<std::size_t>(-1));
  if (stop.error) std::rethrow_exception(stop.error);
  return stop.budget ? nlopt::MAXEVAL_REACHED : r;
}

}  // namespace adrc::studies::detail

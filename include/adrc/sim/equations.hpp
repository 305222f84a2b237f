// A plant given as equations: dx_i/dt = f_i(t, x, u, d) and y_j = h_j(x),
// each an expression text evaluated with muparser (a bytecode interpreter;
// src/sim/equations.cpp). The expressions are compiled once, at construction:
// every error a text can have (syntax, unknown or reserved symbols, a missing
// parameter value, a wrong number of equations) is reported then, naming the
// equation, the 0-based character position muparser gives and the token.
//
// The language is muparser 2.3.3's: + - * / ^ (power, right-associative,
// above unary minus: -x^2 = -(x^2)), comparisons < <= > >= == != and && ||
// (1 or 0), c ? a : b; functions sin cos tan asin acos atan atan2 sinh cosh
// tanh asinh acosh atanh exp ln log (= ln) log2 log10 sqrt abs sign rint and
// min max sum avg (any number of arguments); constants _pi and _e (_pi
// corrected: muparser 2.3.3 has 3.141592653589). The
// assignment operator = is rejected. Symbols: the states, inputs,
// disturbances and parameters by name, and t (time, in dx only).
//
// Evaluation never clamps: a non-finite result (sqrt(-1), 1/0) throws
// EquationError naming the equation and the values it was evaluated at.
//
// One object must not be evaluated from two threads at once (the compiled
// parsers keep their evaluation stack inside); copy it per thread. A copy
// compiles its own parsers bound to its own storage.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace adrc::sim {

struct EquationSpec {
  std::string where;  // prefix for messages, e.g. "[plant.equations]"
  std::vector<std::string> states, inputs, disturbances;   // symbol names, in order
  std::vector<std::pair<std::string, double>> parameters;  // name, value; NaN = no value given
  std::vector<std::string> derivatives;  // one expression per state, dx_i/dt, same order as states
  std::vector<std::string> outputs;      // one expression per output, y_j = h_j(x, parameters)
};

class EquationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class EquationSystem {
 public:
  explicit EquationSystem(const EquationSpec& spec);  // compiles; throws EquationError
  EquationSystem(const EquationSystem& other);        // recompiles, bound to the copy's storage
  EquationSystem& operator=(const EquationSystem& other);
  EquationSystem(EquationSystem&& other) noexcept;    // other is left empty (only destroy or assign it)
  EquationSystem& operator=(EquationSystem&& other) noexcept;
  ~EquationSystem();

  unsigned n() const;  // states
  unsigned m() const;  // inputs
  unsigned p() const;  // disturbances
  unsigned r() const;  // outputs
  // The spec as given, with the parameter values set since.
  const EquationSpec& spec() const;

  // Throws EquationError on an unknown name or a non-finite value.
  void set_parameter(std::string_view name, double value);

  // dx = f(t, x, u, d): x, dx of size n, u of size m, d of size p (may be
  // null when the size is 0). Throws EquationError on a non-finite result,
  // naming the equation, its text, t and the value of every state, input and
  // disturbance. Allocates nothing unless it throws.
  void derivative(double t, const double* x, const double* u, const double* d, double* dx) const;
  // y = h(x): y of size r; the same error policy (without t).
  void output(const double* x, double* y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adrc::sim

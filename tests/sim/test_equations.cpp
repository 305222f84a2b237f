// EquationSystem: plants given as muparser expressions. Values are checked
// against the same formulas written in C++ (closed forms); errors by the
// parts of their messages (equation, position, token, expected).
//
// The no-allocation test replaces the global allocation functions for the
// test_sim binary (tests/support/counting_allocator.hpp; no other file of
// tests/sim may include it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <thread>

#include "adrc/sim/equations.hpp"

#include "../support/counting_allocator.hpp"

namespace {

using adrc::sim::EquationError;
using adrc::sim::EquationSpec;
using adrc::sim::EquationSystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// A damped pendulum with torque input and disturbance:
//   x1' = x2,  x2' = -a sin(x1) - c x2 + b u + d,  y = [x1, a x2^2].
EquationSpec pendulum() {
  EquationSpec s;
  s.where = "[plant.equations]";
  s.states = {"x1", "x2"};
  s.inputs = {"u"};
  s.disturbances = {"d"};
  s.parameters = {{"a", 9.81}, {"b", 2.0}, {"c", 0.3}};
  s.derivatives = {"x2", "-a*sin(x1) - c*x2 + b*u + d"};
  s.outputs = {"x1", "a*x2^2"};
  return s;
}

// The message of the EquationError f throws, or a marker HasSubstr fails on.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const EquationError& e) {
    return e.what();
  }
  return "<no EquationError thrown>";
}

std::string build_error(const EquationSpec& s) {
  return error_of([&] { EquationSystem sys(s); });
}

// One derivative expression in x (state), u, d and parameter k = 2.
EquationSpec scalar(const std::string& dx) {
  EquationSpec s;
  s.where = "[plant.equations]";
  s.states = {"x"};
  s.inputs = {"u"};
  s.disturbances = {"d"};
  s.parameters = {{"k", 2.0}};
  s.derivatives = {dx};
  s.outputs = {"x"};
  return s;
}

double eval_scalar(const std::string& dx, double x, double u = 0, double d = 0, double t = 0) {
  const EquationSystem sys(scalar(dx));
  double out = 0;
  sys.derivative(t, &x, &u, &d, &out);
  return out;
}

// muparser evaluates with the same libm functions and IEEE operations as the
// C++ closed form, but may order or fuse them differently; 4 ulp relative
// (1e-15) covers that and nothing else.
constexpr double kRoundoff = 1e-15;

TEST(EquationSystem, SizesAndSpec) {
  const EquationSystem sys(pendulum());
  EXPECT_EQ(sys.n(), 2u);
  EXPECT_EQ(sys.m(), 1u);
  EXPECT_EQ(sys.p(), 1u);
  EXPECT_EQ(sys.r(), 2u);
  EXPECT_EQ(sys.spec().derivatives[1], "-a*sin(x1) - c*x2 + b*u + d");
}

TEST(EquationSystem, PendulumMatchesClosedForm) {
  const EquationSystem sys(pendulum());
  const double a = 9.81, b = 2.0, c = 0.3;
  for (const double x1 : {-3.0, -0.4, 0.0, 0.7, 2.9}) {
    for (const double x2 : {-5.0, 0.0, 1.25}) {
      const double x[2] = {x1, x2}, u = 0.3 * x1 - 0.1, d = 0.05 * x2;
      double dx[2], y[2];
      sys.derivative(0.0, x, &u, &d, dx);
      sys.output(x, y);
      const double ref = -a * std::sin(x1) - c * x2 + b * u + d;
      EXPECT_EQ(dx[0], x2);  // a copy: exact
      EXPECT_NEAR(dx[1], ref, kRoundoff * (std::abs(ref) + a + c * std::abs(x2) + b * std::abs(u)));
      EXPECT_EQ(y[0], x1);
      EXPECT_NEAR(y[1], a * x2 * x2, kRoundoff * a * x2 * x2);
    }
  }
}

TEST(EquationSystem, TimeIsAvailableInDerivatives) {
  // x' = sin(t) + x at t = 0.7, x = 0.2: closed form, roundoff only.
  const double v = eval_scalar("sin(t) + x", 0.2, 0, 0, 0.7);
  EXPECT_NEAR(v, std::sin(0.7) + 0.2, kRoundoff);
}

// Every function the plants need, against <cmath>; tolerance kRoundoff.
TEST(EquationSystem, FunctionsAndOperators) {
  const double x = -0.37, u = 1.9;
  EXPECT_NEAR(eval_scalar("sin(x)", x), std::sin(x), kRoundoff);
  EXPECT_NEAR(eval_scalar("cos(x)", x), std::cos(x), kRoundoff);
  EXPECT_NEAR(eval_scalar("tanh(x)", x), std::tanh(x), kRoundoff);
  EXPECT_NEAR(eval_scalar("exp(x)", x), std::exp(x), kRoundoff);
  EXPECT_NEAR(eval_scalar("sqrt(u)", x, u), std::sqrt(u), kRoundoff);
  EXPECT_NEAR(eval_scalar("atan2(x, u)", x, u), std::atan2(x, u), kRoundoff);
  EXPECT_EQ(eval_scalar("abs(x)", x), 0.37);
  EXPECT_EQ(eval_scalar("sign(x)", x), -1.0);
  EXPECT_EQ(eval_scalar("sign(x)", 0.0), 0.0);
  EXPECT_EQ(eval_scalar("min(x, u, k)", x, u), x);
  EXPECT_EQ(eval_scalar("max(x, u, k)", x, u), 2.0);
  EXPECT_NEAR(eval_scalar("u^3", x, u), u * u * u, kRoundoff * 8);
  EXPECT_NEAR(eval_scalar("u^0.5", x, u), std::sqrt(u), kRoundoff);
  // Precedence as documented in the header: -x^2 = -(x^2), ^ is right-associative.
  EXPECT_NEAR(eval_scalar("-u^2", x, u), -u * u, kRoundoff * 4);
  EXPECT_EQ(eval_scalar("2^3^2", x), 512.0);
  // c ? a : b, nested, and comparisons as 1 / 0.
  EXPECT_EQ(eval_scalar("x < 0 ? -1 : x > 1 ? 2 : 3", x), -1.0);
  EXPECT_EQ(eval_scalar("x < 0 ? -1 : x > 1 ? 2 : 3", 5.0), 2.0);
  EXPECT_EQ(eval_scalar("x < 0 ? -1 : x > 1 ? 2 : 3", 0.5), 3.0);
  EXPECT_EQ(eval_scalar("(x >= 0) * k + (x == 0)", 0.0), 3.0);
  // _pi is the double nearest pi (muparser 2.3.3's own is 3.141592653589); exact.
  EXPECT_EQ(eval_scalar("_pi * x", 1.0), 3.14159265358979323846);
  EXPECT_EQ(eval_scalar("_e * x", 1.0), std::exp(1.0));
}

// A ternary in one equation must not swallow the next one in the combined
// comma-separated expression.
TEST(EquationSystem, TernaryAndConstantsInSeveralEquations) {
  EquationSpec s;
  s.states = {"x1", "x2", "x3"};
  s.derivatives = {"x1 < 0 ? 1 : 2", "0", "x1 > 0 ? x2 : x3"};
  s.outputs = {"x3", "x1 < 0 ? x2 : 7"};
  const EquationSystem sys(s);
  const double x[3] = {-1, 4, 5};
  double dx[3], y[2];
  sys.derivative(0, x, nullptr, nullptr, dx);
  sys.output(x, y);
  EXPECT_EQ(dx[0], 1.0);
  EXPECT_EQ(dx[1], 0.0);
  EXPECT_EQ(dx[2], 5.0);
  EXPECT_EQ(y[0], 5.0);
  EXPECT_EQ(y[1], 4.0);
}

TEST(EquationSystem, SetParameter) {
  EquationSystem sys(pendulum());
  sys.set_parameter("c", 1.5);
  EXPECT_EQ(sys.spec().parameters[2].second, 1.5);
  const double x[2] = {0, 2}, u = 0, d = 0;
  double dx[2];
  sys.derivative(0, x, &u, &d, dx);
  EXPECT_EQ(dx[1], -3.0);  // -9.81 sin(0) - 1.5 * 2: exact
  EXPECT_THAT(error_of([&] { sys.set_parameter("e", 1); }),
              AllOf(HasSubstr("[plant.equations] set_parameter: unknown parameter \"e\""), HasSubstr("a, b, c")));
  EXPECT_THAT(error_of([&] { sys.set_parameter("a", kInf); }),
              AllOf(HasSubstr("parameter \"a\""), HasSubstr("expected a finite value, got inf")));
  EXPECT_EQ(sys.spec().parameters[0].second, 9.81);  // unchanged by the rejected value
}

TEST(EquationSystem, CopyOwnsItsStorage) {
  auto original = std::make_unique<EquationSystem>(pendulum());
  EquationSystem copy(*original);
  original->set_parameter("b", 100);  // must not reach the copy
  original.reset();                   // nor may the copy use the original's storage
  const double x[2] = {0, 0}, u = 1, d = 0.5;
  double dx[2];
  copy.derivative(0, x, &u, &d, dx);
  EXPECT_EQ(dx[1], 2.5);  // b u + d = 2 + 0.5: exact

  EquationSystem assigned(scalar("x"));
  assigned = copy;
  copy.set_parameter("b", -1);
  assigned.derivative(0, x, &u, &d, dx);
  EXPECT_EQ(dx[1], 2.5);

  // A copy carries parameter values set before it was made.
  const EquationSystem second(copy);
  second.derivative(0, x, &u, &d, dx);
  EXPECT_EQ(dx[1], -0.5);

  EquationSystem moved(std::move(copy));
  moved.derivative(0, x, &u, &d, dx);
  EXPECT_EQ(dx[1], -0.5);
}

// One copy per thread, each checked against the closed form (kRoundoff).
TEST(EquationSystem, CopiesEvaluateInParallel) {
  const EquationSystem proto(pendulum());
  auto work = [](EquationSystem sys, int seed, bool* ok) {
    *ok = true;
    for (int k = 0; k < 20000; ++k) {
      const double x[2] = {0.001 * k * seed, 0.5}, u = 0.1, d = 0;
      double dx[2];
      sys.derivative(0, x, &u, &d, dx);
      const double ref = -9.81 * std::sin(x[0]) - 0.3 * 0.5 + 2.0 * 0.1;
      *ok = *ok && std::abs(dx[1] - ref) <= kRoundoff * 12;
    }
  };
  bool ok1 = false, ok2 = false;
  std::thread a(work, proto, 1, &ok1), b(work, proto, -3, &ok2);
  a.join();
  b.join();
  EXPECT_TRUE(ok1);
  EXPECT_TRUE(ok2);
}

TEST(EquationSystem, EvaluationAllocatesNothing) {
  const EquationSystem sys(pendulum());
  // The counter must see allocations at all, or the test could not fail.
  const long before_probe = adrc_test::allocations().load();
  void* volatile probe = ::operator new(16);
  ::operator delete(probe);
  ASSERT_EQ(adrc_test::allocations().load(), before_probe + 1);

  double x[2] = {0.1, 0.2}, dx[2], y[2];
  const double u = 0.3, d = 0.4;
  sys.derivative(0, x, &u, &d, dx);  // any lazy set-up happens here, not below
  sys.output(x, y);
  const long before = adrc_test::allocations().load();
  for (int k = 0; k < 10000; ++k) {
    x[0] = 1e-4 * k;
    sys.derivative(1e-5 * k, x, &u, &d, dx);
    sys.output(x, y);
  }
  EXPECT_EQ(adrc_test::allocations().load(), before);
}

// Derivatives that are one bare symbol skip the interpreter: each is the
// symbol's value exactly (what muparser returns for it), in its own row.
TEST(EquationSystem, BareDerivativesAreTheSymbolsValues) {
  EquationSpec s;
  s.states = {"p", "v", "w", "z", "q"};
  s.inputs = {"u"};
  s.disturbances = {"d"};
  s.parameters = {{"k", 2.5}};
  s.derivatives = {" v ", "u", "t", "k", "d + z"};
  s.outputs = {"p"};
  const EquationSystem sys(s);
  const double x[5] = {0.1, -0.7, 3.0, 4.0, 5.0}, u = 0.3, d = -1.25;
  double dx[5] = {};
  sys.derivative(0.75, x, &u, &d, dx);
  EXPECT_EQ(dx[0], -0.7);
  EXPECT_EQ(dx[1], 0.3);
  EXPECT_EQ(dx[2], 0.75);
  EXPECT_EQ(dx[3], 2.5);
  EXPECT_EQ(dx[4], 4.0 - 1.25);
  const double bad[5] = {0.1, std::numeric_limits<double>::infinity(), 3.0, 4.0, 5.0};
  double keep[5] = {9, 9, 9, 9, 9};
  EXPECT_THAT(error_of([&] { sys.derivative(0.5, bad, &u, &d, keep); }), HasSubstr("dx.p = \" v \" gave inf"));
  EXPECT_EQ(keep[4], 9.0);  // nothing written
}

// ---- run-time errors: never clamped, the message names everything --------

TEST(EquationSystem, NonFiniteDerivativeNamesEquationAndValues) {
  EquationSpec s = pendulum();
  s.derivatives[1] = "sqrt(x1)";
  const EquationSystem sys(s);
  const double x[2] = {-0.2, 1.5}, u = 0.3, d = 0;
  double dx[2] = {7, 7};
  EXPECT_EQ(error_of([&] { sys.derivative(0.31, x, &u, &d, dx); }),
            "[plant.equations] dx.x2 = \"sqrt(x1)\" gave nan at t = 0.31: x1 = -0.2, x2 = 1.5, u = 0.3, d = 0");
  EXPECT_EQ(dx[0], 7.0);  // nothing written
  // 1/0 = inf is rejected too; %.9g shows the values.
  s.derivatives[0] = "1/(x2 - 1.5)";
  const EquationSystem sys2(s);
  EXPECT_THAT(error_of([&] { sys2.derivative(2.0, x, &u, &d, dx); }),
              HasSubstr("dx.x1 = \"1/(x2 - 1.5)\" gave inf at t = 2: x1 = -0.2, x2 = 1.5"));
}

TEST(EquationSystem, NonFiniteOutput) {
  EquationSpec s = pendulum();
  s.outputs[1] = "ln(x2)";
  const EquationSystem sys(s);
  const double x[2] = {1.0 / 3, 0};
  double y[2];
  EXPECT_EQ(error_of([&] { sys.output(x, y); }),
            "[plant.equations] outputs[1] = \"ln(x2)\" gave -inf: x1 = 0.333333333, x2 = 0");
}

// ---- construction errors --------------------------------------------------

TEST(EquationSystemErrors, SyntaxErrorNamesEquationPositionAndToken) {
  EquationSpec s = pendulum();
  s.derivatives[1] = "x1 + * 2";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("[plant.equations] dx.x2 = \"x1 + * 2\": syntax error"),
                                    HasSubstr("at position 5 (0-based)"), HasSubstr("near \"*\"")));
}

TEST(EquationSystemErrors, UnbalancedParentheses) {
  EquationSpec s = pendulum();
  s.derivatives[0] = "(x1 + 2";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("dx.x1 = \"(x1 + 2\": syntax error"),
                                    HasSubstr("at position 7 (0-based, the end): Missing parenthesis")));
  s.derivatives[0] = "x1 + 2)";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("dx.x1 = \"x1 + 2)\": syntax error"),
                                    HasSubstr("at position 6 (0-based)"), HasSubstr("near \")\"")));
}

TEST(EquationSystemErrors, UnknownSymbolListsKnownOnes) {
  EquationSpec s = pendulum();
  s.derivatives[1] = "x2 + 3*x3";
  EXPECT_THAT(build_error(s),
              AllOf(HasSubstr("dx.x2 = \"x2 + 3*x3\": unknown symbol \"x3\" at position 7 (0-based)"),
                    HasSubstr("t (time); x1, x2 (states); u (inputs); d (disturbances); a, b, c (parameters)")));
  s.derivatives[1] = "sin x1";
  EXPECT_THAT(build_error(s), HasSubstr("function \"sin\" at position 0 (0-based) needs its arguments in parentheses"));
  s.derivatives[1] = "fmod(x1, 2)";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("unknown function \"fmod\" at position 0 (0-based)"),
                                    HasSubstr("abs, acos"), HasSubstr("tanh")));
}

TEST(EquationSystemErrors, DuplicateAndReservedNames) {
  EquationSpec s = pendulum();
  s.parameters[1].first = "x1";
  EXPECT_THAT(build_error(s),
              HasSubstr("[plant.equations] parameters[1] \"x1\": \"x1\" is already declared as states[0]"));
  s = pendulum();
  s.disturbances = {"u"};
  EXPECT_THAT(build_error(s), HasSubstr("disturbances[0] \"u\": \"u\" is already declared as inputs[0]"));
  s = pendulum();
  s.inputs = {"t"};
  EXPECT_THAT(build_error(s), HasSubstr("inputs[0] \"t\": \"t\" is reserved (time)"));
  s = pendulum();
  s.states = {"x1", "sin"};
  EXPECT_THAT(build_error(s), HasSubstr("states[1] \"sin\": \"sin\" is reserved (a muparser function)"));
  s = pendulum();
  s.parameters[0].first = "_pi";
  EXPECT_THAT(build_error(s), HasSubstr("parameters[0] \"_pi\": \"_pi\" is reserved (a muparser constant)"));
  s = pendulum();
  s.states = {"x1", "2x"};
  EXPECT_THAT(build_error(s), HasSubstr("states[1] \"2x\": a symbol name must be an identifier"));
}

TEST(EquationSystemErrors, WrongNumberOfEquations) {
  EquationSpec s = pendulum();
  s.derivatives.push_back("x1");
  EXPECT_THAT(build_error(s),
              HasSubstr("[plant.equations] derivatives: expected one expression per state (n = 2: x1, x2), got 3"));
  s = pendulum();
  s.outputs.clear();
  EXPECT_THAT(build_error(s), HasSubstr("outputs: expected at least one output expression, got none"));
  s = pendulum();
  s.states.clear();
  s.derivatives.clear();
  EXPECT_THAT(build_error(s), HasSubstr("states: expected at least one state, got none"));
}

TEST(EquationSystemErrors, ParameterWithoutValue) {
  EquationSpec s = pendulum();
  s.parameters[1].second = kNaN;
  EXPECT_THAT(build_error(s), HasSubstr("[plant.equations] parameters[1] \"b\": no value given"));
  s.parameters[1].second = -kInf;
  EXPECT_THAT(build_error(s), HasSubstr("parameters[1] \"b\": expected a finite value, got -inf"));
}

TEST(EquationSystemErrors, EmptyOrSeveralValues) {
  EquationSpec s = pendulum();
  s.derivatives[0] = "  ";
  EXPECT_THAT(build_error(s), HasSubstr("dx.x1 = \"  \": the expression is empty"));
  s.derivatives[0] = "x2, x1";
  EXPECT_THAT(build_error(s), HasSubstr("dx.x1 = \"x2, x1\": gives 2 values (a comma separates expressions)"));
  s = pendulum();
  s.outputs[0] = "x1, x2";
  EXPECT_THAT(build_error(s), HasSubstr("outputs[0] = \"x1, x2\": gives 2 values"));
}

TEST(EquationSystemErrors, OutputsDependOnStatesAndParametersOnly) {
  const char* expected = "outputs y = h(x) may reference only states and parameters, not inputs, disturbances or t";
  EquationSpec s = pendulum();
  s.outputs[1] = "x1 + b*u";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("outputs[1] = \"x1 + b*u\": \"u\" at position 7 (0-based) is an input"),
                                    HasSubstr(expected)));
  s.outputs[1] = "d";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("\"d\" at position 0 (0-based) is a disturbance"), HasSubstr(expected)));
  s.outputs[1] = "x1*t";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("\"t\" at position 3 (0-based) is the time"), HasSubstr(expected)));
  s.outputs[1] = "x9";
  EXPECT_THAT(build_error(s), AllOf(HasSubstr("unknown symbol \"x9\""), HasSubstr("x1, x2 (states); a, b, c"),
                                    Not(HasSubstr("(inputs)"))));
}

// muparser's = would overwrite a bound variable at every evaluation.
TEST(EquationSystemErrors, AssignmentIsRejected) {
  EquationSpec s = pendulum();
  s.derivatives[1] = "x1 = 3";
  EXPECT_THAT(build_error(s), HasSubstr("dx.x2 = \"x1 = 3\": \"=\" at position 3 (0-based) would assign a variable"));
  s.derivatives[1] = "(x1 == 3) + (x1 <= 2) + (x1 != 0)";  // comparisons are fine
  EXPECT_NO_THROW(EquationSystem{s});
}

}  // namespace

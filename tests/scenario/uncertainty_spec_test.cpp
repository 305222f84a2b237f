// The [uncertainty] table: each distribution read back, its defaults, and
// every error naming the entry, the parameter's path, the offending value and
// the line (parse_scenario and parse_uncertainty_table agree); the checks of a
// spec built in code; normal_mass in the far tails against std::erfc.
#include "adrc/scenario/uncertainty_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <variant>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// test::Toml's lines 1-15 (B_u[1][0] = 10 on line 4, A[0][0] = 0 on line 3), then the table from line 16.
std::string with(const std::string& table) {
  test::Toml t;
  t.extra = table;
  return t.str();
}

// The error of the table: parse_scenario and parse_uncertainty_table agree.
std::string table_error(const std::string& table) {
  const std::string text = with(table);
  const std::string e = test::parse_error(text);
  EXPECT_EQ(test::error_of([&] { parse_uncertainty_table(text, "bad.toml"); }), e);
  return e;
}

// One parameter on plant.B_u[1][0]: [uncertainty] on line 16, the parameter's keys from line 19.
std::string one(const std::string& distribution, const std::string& head = "samples = 10\n") {
  return table_error("[uncertainty]\n" + head + "[[uncertainty.parameter]]\nkey = \"plant.B_u[1][0]\"\n" +
                     distribution);
}

TEST(UncertaintyTable, ReadsEveryDistribution) {
  const std::string text = with(
      "[uncertainty]\n"
      "samples = 1000\n"
      "method = \"lhs\"\n"
      "seed = 9223372036854775807\n"
      "[[uncertainty.parameter]]\n"
      "key = \"plant.B_u[1][0]\"\n"
      "uniform = [8, 13.5]\n"
      "[[uncertainty.parameter]]\n"
      "key = \"plant.A[1][0]\"\n"
      "relative = 0.2\n"
      "[[uncertainty.parameter]]\n"
      "key = \"plant.A[1][1]\"\n"
      "normal = {mean = 0.025, std = 0.005, min = 0.02}\n"
      "[[uncertainty.parameter]]\n"
      "key = \"lq.R[0][0]\"\n"
      "loguniform = [10, 1000]\n"
      "[[uncertainty.parameter]]\n"
      "key = \"observer.poles[0]\"\n"
      "values = [-300, -400, -500]\n");
  EXPECT_NO_THROW(parse_scenario(text, "t.toml"));
  const UncertaintySpec s = parse_uncertainty_table(text, "t.toml");
  EXPECT_EQ(s.samples, 1000u);
  EXPECT_EQ(s.method, UncertaintySpec::Method::lhs);
  EXPECT_EQ(s.seed, 9223372036854775807u);
  ASSERT_EQ(s.parameters.size(), 5u);
  EXPECT_EQ(s.parameters[0].key, "plant.B_u[1][0]");
  const auto& u = std::get<Uniform>(s.parameters[0].distribution);
  EXPECT_EQ(u.lo, 8);
  EXPECT_EQ(u.hi, 13.5);
  EXPECT_EQ(std::get<Relative>(s.parameters[1].distribution).r, 0.2);
  const auto& g = std::get<Normal>(s.parameters[2].distribution);
  EXPECT_EQ(g.mean, 0.025);
  EXPECT_EQ(g.std, 0.005);
  EXPECT_EQ(g.min, 0.02);
  EXPECT_EQ(g.max, std::numeric_limits<double>::infinity());
  const auto& l = std::get<LogUniform>(s.parameters[3].distribution);
  EXPECT_EQ(l.lo, 10);
  EXPECT_EQ(l.hi, 1000);
  EXPECT_THAT(std::get<Discrete>(s.parameters[4].distribution).values, ElementsAre(-300, -400, -500));
  EXPECT_STREQ(kind_name(s.parameters[4].distribution), "values");
}

TEST(UncertaintyTable, TheDocsExampleOnTheCaseStudy) {
  std::ifstream f(test::shipped("paper_case_study.toml"));
  const std::string text = std::string(std::istreambuf_iterator<char>(f), {}) +
                           "[uncertainty]\nsamples = 1000\nmethod = \"lhs\"\nseed = 1\n"
                           "[[uncertainty.parameter]]\nkey = \"simulation.plant.b\"\nrelative = 0.2\n"
                           "[[uncertainty.parameter]]\nkey = \"simulation.disturbance[sin].terms[0].amp\"\n"
                           "normal = {mean = 2.0, std = 0.2, min = 1.0}\n";
  EXPECT_NO_THROW(parse_scenario(text, "t.toml"));
  EXPECT_EQ(parse_uncertainty_table(text, "t.toml").parameters.size(), 2u);
}

TEST(UncertaintyTable, DefaultsAndNoTable) {
  const UncertaintySpec s =
      parse_uncertainty_table(with("[uncertainty]\nsamples = 1\n[[uncertainty.parameter]]\nkey = "
                                   "\"lq.R[0][0]\"\nnormal = {mean = 100, std = 5}\n"));
  EXPECT_EQ(s.method, UncertaintySpec::Method::random);
  EXPECT_EQ(s.seed, 0u);
  const auto& g = std::get<Normal>(s.parameters[0].distribution);
  EXPECT_EQ(g.min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.max, std::numeric_limits<double>::infinity());
  const UncertaintySpec none = parse_uncertainty_table(with(""));
  EXPECT_EQ(none.samples, 0u);
  EXPECT_TRUE(none.parameters.empty());
}

TEST(UncertaintyTableErrors, DistributionsNameTheEntryThePathTheValueAndTheLine) {
  const std::string at = "bad.toml: [[uncertainty.parameter]][0] (plant.B_u[1][0]) ";
  EXPECT_EQ(one("uniform = [13, 8]\n"),
            at + "uniform: expected lo < hi, hi - lo finite, got lo = 13, hi = 8 (line 20)");
  EXPECT_EQ(one("uniform = [1, 1]\n"), at + "uniform: expected lo < hi, hi - lo finite, got lo = 1, hi = 1 (line 20)");
  EXPECT_EQ(one("uniform = [-1e308, 1e308]\n"),
            at + "uniform: expected lo < hi, hi - lo finite, got lo = -1e+308, hi = 1e+308 (line 20)");
  EXPECT_EQ(one("uniform = [1, inf]\n"), at + "uniform: hi: expected a finite number, got inf (line 20)");
  EXPECT_EQ(one("uniform = [1, 2, 3]\n"), at + "uniform: expected [lo, hi], got array [1, 2, 3] (line 20)");
  EXPECT_EQ(one("loguniform = [0, 10]\n"),
            at + "loguniform: expected finite 0 < lo < hi (a log scale), got lo = 0, hi = 10 (line 20)");
  EXPECT_EQ(one("loguniform = [-1, 10]\n"),
            at + "loguniform: expected finite 0 < lo < hi (a log scale), got lo = -1, hi = 10 (line 20)");
  EXPECT_EQ(one("normal = {mean = 10, std = 0}\n"), at + "normal std: expected a finite std > 0, got 0 (line 20)");
  EXPECT_EQ(one("normal = {mean = 10, std = -0.5}\n"),
            at + "normal std: expected a finite std > 0, got -0.5 (line 20)");
  EXPECT_EQ(one("normal = {mean = nan, std = 1}\n"), at + "normal mean: expected a finite number, got nan (line 20)");
  EXPECT_EQ(one("normal = {mean = 10, std = 1, min = 11, max = 9}\n"),
            at + "normal max: expected min < max, got min = 11, max = 9 (line 20)");
  EXPECT_EQ(one("normal = {std = 1}\n"), at + "normal mean: missing required key, expected a finite number (line 20)");
  EXPECT_EQ(one("normal = {mean = 1, std = 1, sigma = 2}\n"),
            at + "normal sigma: unknown key (= integer 2); known keys: mean, std, min, max (line 20)");
  // 37 std out still has a normal mass (5.7e-300); 38.5 std out (both ends) has none.
  EXPECT_NO_THROW(parse_scenario(with("[uncertainty]\nsamples = 1\n[[uncertainty.parameter]]\nkey = "
                                      "\"plant.B_u[1][0]\"\nnormal = {mean = 0, std = 1, min = 37}\n"),
                                 "t.toml"));
  EXPECT_EQ(one("normal = {mean = 10, std = 1, min = 48.5, max = 60}\n"),
            at + "normal: expected [min, max] within about 37.5 std of the mean (a mass of at least 2.23e-308, "
                 "the smallest normal double), got min = 48.5, max = 60: 38.5 to 50 std from mean = 10, mass 0 "
                 "(line 20)");
  EXPECT_THAT(one("normal = {mean = 0, std = 1, max = -40}\n"),
              HasSubstr("got min = -inf, max = -40: -inf to -40 std"));
  EXPECT_EQ(one("relative = 1\n"),
            at + "relative: expected a half width 0 < r < 1 (relative to the nominal, so the sign is kept), got 1 "
                 "(line 20)");
  EXPECT_THAT(one("relative = 0\n"), HasSubstr("got 0 (line 20)"));
  EXPECT_EQ(one("values = []\n"),
            at + "values: expected a non-empty array of numbers, e.g. [1, 2], got array [] (line 20)");
  EXPECT_EQ(one("values = [1, inf]\n"), at + "values: entry 1: expected a finite number, got inf (line 20)");
  EXPECT_EQ(one(""), at.substr(0, at.size() - 1) +
                         ": expected exactly one of uniform, relative, normal, loguniform, values, got none (line 18)");
  EXPECT_THAT(one("uniform = [1, 2]\nvalues = [1]\n"),
              HasSubstr("(plant.B_u[1][0]): expected exactly one of uniform, relative, normal, loguniform, values, got "
                        "uniform and values (line 18)"));
  EXPECT_EQ(one("uniform = [1, 2]\nspread = 3\n"),
            "bad.toml: [[uncertainty.parameter]][0] spread: unknown key (= integer 3); known keys: key, uniform, "
            "relative, normal, loguniform, values (line 21)");
}

TEST(UncertaintyTableErrors, RelativeNeedsANonzeroNominal) {
  // plant.A[0][0] = 0 (line 3).
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 10\n[[uncertainty.parameter]]\nkey = \"plant.A[0][0]\"\n"
                        "relative = 0.1\n"),
            "bad.toml: [[uncertainty.parameter]][0] (plant.A[0][0]) relative: the file's value there is 0: a relative "
            "spread needs a finite nonzero nominal (give uniform = [lo, hi]) (line 20)");
}

TEST(UncertaintyTableErrors, KeysNameAPathOfTheFileOnce) {
  const std::string head = "[uncertainty]\nsamples = 10\n";
  const std::string b = "[[uncertainty.parameter]]\nkey = \"plant.B_u[1][0]\"\nuniform = [8, 12]\n";
  // The same number spelled twice.
  EXPECT_EQ(table_error(head + b + "[[uncertainty.parameter]]\nkey = 'plant.\"B_u\"[1][00]'\nvalues = [9]\n"),
            "bad.toml: [[uncertainty.parameter]][1] key: path \"plant.\"B_u\"[1][00]\" is sampled twice: by "
            "parameter 0 (\"plant.B_u[1][0]\") and parameter 1 (line 22)");
  EXPECT_THAT(table_error(head + "[[uncertainty.parameter]]\nkey = \"plant.b\"\nuniform = [8, 12]\n"),
              AllOf(HasSubstr("bad.toml: [[uncertainty.parameter]][0] key: unknown path \"plant.b\""),
                    HasSubstr("plant.B_u[1][0]"), HasSubstr("(line 19)")));
  EXPECT_THAT(table_error(head + "[[uncertainty.parameter]]\nkey = \"lq.Q\"\nuniform = [8, 12]\n"),
              AllOf(HasSubstr("path \"lq.Q\" names an array"), HasSubstr("(line 19)")));
  EXPECT_EQ(table_error(head + "[[uncertainty.parameter]]\nkey = \"uncertainty.samples\"\nuniform = [8, 12]\n"),
            "bad.toml: [[uncertainty.parameter]][0] key: path \"uncertainty.samples\" is a number of the "
            "[uncertainty] table itself, not of the scenario (line 19)");
  EXPECT_EQ(table_error(head + "[[uncertainty.parameter]]\nkey = 3\nuniform = [8, 12]\n"),
            "bad.toml: [[uncertainty.parameter]][0] key: expected a string, got integer 3 (line 19)");
  EXPECT_EQ(table_error(head + "[[uncertainty.parameter]]\nuniform = [8, 12]\n"),
            "bad.toml: [[uncertainty.parameter]][0] key: missing required key, expected the numeric path to sample, "
            "e.g. \"plant.parameters.b\" (line 18)");
}

TEST(UncertaintyTableErrors, TheTableNamesItsKeyAndValue) {
  const std::string b = "[[uncertainty.parameter]]\nkey = \"plant.B_u[1][0]\"\nuniform = [8, 12]\n";
  const std::string n = "expected an integer number of samples 1 <= N <= 10000000, got ";
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 0\n" + b),
            "bad.toml: [uncertainty] samples: " + n + "integer 0 (line 17)");
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 1.5\n" + b),
            "bad.toml: [uncertainty] samples: " + n + "float 1.5 (line 17)");
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 10000001\n" + b),
            "bad.toml: [uncertainty] samples: " + n + "integer 10000001 (line 17)");
  EXPECT_THAT(table_error("[uncertainty]\n" + b),
              HasSubstr("[uncertainty] samples: missing required key, expected an integer number of samples"));
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 5\nmethod = \"halton\"\n" + b),
            "bad.toml: [uncertainty] method: expected one of \"random\", \"lhs\", \"sobol\", got \"halton\" (line 18)");
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 5\nseed = -1\n" + b),
            "bad.toml: [uncertainty] seed: expected an integer >= 0, got integer -1 (line 18)");
  EXPECT_EQ(table_error("[uncertainty]\nsamples = 5\nseeds = 1\n" + b),
            "bad.toml: [uncertainty] seeds: unknown key (= integer 1); known keys: samples, method, seed, parameter "
            "(line 18)");
  EXPECT_THAT(table_error("[uncertainty]\nsamples = 5\n"),
              HasSubstr("[uncertainty] parameter: missing required key, expected an array of tables "
                        "[[uncertainty.parameter]]"));
  EXPECT_THAT(
      table_error("[uncertainty]\nsamples = 5\nparameter = []\n"),
      AllOf(HasSubstr("[uncertainty] parameter: expected an array of tables"), HasSubstr("(at least one), got "
                                                                                         "array [] (line 18)")));
  test::Toml t;
  t.head += "uncertainty = 3\n";
  EXPECT_EQ(test::parse_error(t.str()), "bad.toml: [uncertainty]: expected a table, got integer 3 (line 2)");
  EXPECT_EQ(test::error_of([&] { parse_uncertainty_table(t.str(), "bad.toml"); }), test::parse_error(t.str()));
}

// ---------------------------------------------------------- a spec built in code

TEST(CheckUncertainty, SameRulesWithoutLines) {
  const std::string text = with("");
  UncertaintySpec s;
  s.samples = 100;
  s.parameters = {{"plant.B_u[1][0]", Uniform{8, 12}},
                  {"lq.R[0][0]", Normal{100, 5, 90, std::numeric_limits<double>::infinity()}}};
  EXPECT_NO_THROW(check_uncertainty(s, text, "t.toml"));
  s.parameters[1].distribution = Normal{100, 5, 110, 100};
  EXPECT_EQ(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
            "t.toml: [[uncertainty.parameter]][1] (lq.R[0][0]) normal max: expected min < max, got min = 110, max = "
            "100");
  s.parameters[1] = {"plant.A[0][0]", Relative{0.5}};
  EXPECT_EQ(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
            "t.toml: [[uncertainty.parameter]][1] (plant.A[0][0]) relative: the file's value there is 0: a relative "
            "spread needs a finite nonzero nominal (give uniform = [lo, hi])");
  s.samples = 0;
  EXPECT_THAT(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
              AllOf(HasSubstr("t.toml: [uncertainty] samples: expected an integer number of samples"),
                    HasSubstr("got 0"), Not(HasSubstr("line"))));
  s.samples = 10;
  s.parameters.clear();
  EXPECT_EQ(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
            "t.toml: [uncertainty] parameter: expected at least one [[uncertainty.parameter]]");
  // Sobol's dimension is checked before the keys.
  s.method = UncertaintySpec::Method::sobol;
  s.parameters.assign(kMaxSobolDimension + 1, {"lq.R[0][0]", Uniform{1, 2}});
  EXPECT_EQ(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
            "t.toml: [uncertainty] parameter: method \"sobol\" takes at most 3667 parameters, got 3668");
  s.parameters.resize(2);
  EXPECT_EQ(test::error_of([&] { check_uncertainty(s, text, "t.toml"); }),
            "t.toml: [[uncertainty.parameter]][1] key: path \"lq.R[0][0]\" is sampled twice: by parameter 0 "
            "(\"lq.R[0][0]\") and parameter 1");
}

// ------------------------------------------------------------------ normal_mass

TEST(NormalMass, FarTailsKeepTheirRelativeAccuracy) {
  // Q(x) = erfc(x / sqrt 2) / 2 (glibc's erfc: a few ulp); 1e-13 relative
  // allows for boost's erfc and the standardization's rounding.
  const auto q = [](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); };
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.5, 5.0, 20.0, 30.0, 37.0}) {
    EXPECT_NEAR(normal_mass(Normal{0, 1, x, inf}) / q(x), 1, 1e-13) << x;
    EXPECT_NEAR(normal_mass(Normal{0, 1, -inf, -x}) / q(x), 1, 1e-13) << x;
    EXPECT_NEAR(normal_mass(Normal{3, 2, 3 + 2 * x, 3 + 2 * (x + 1)}) / (q(x) - q(x + 1)), 1, 1e-13) << x;
  }
  EXPECT_NEAR(normal_mass(Normal{0, 1, -1, 2}), q(-1) - q(2), 1e-15);
  EXPECT_EQ(normal_mass(Normal{0, 1, -inf, inf}), 1);
}

}  // namespace
}  // namespace adrc::scenario

// Sweep specifications: ranges against closed forms, lists, the [sweep] table
// (the same values and errors as the CLI spelling), key checks, and the points'
// order. Tolerances are stated per test; ends of ranges are exact.
#include "adrc/scenario/sweep_spec.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using test::error_of;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Distance in units in the last place (adjacent doubles are 1 apart; +0 and -0 are 0 apart).
std::uint64_t ulps(double a, double b) {
  const auto key = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = key(a) - key(b);
  return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

std::vector<double> values(const std::string& option) { return parse_vary(option).values; }

std::string vary_error(const std::string& option) {
  return test::error_of([&] { parse_vary(option); });
}

// ------------------------------------------------------------------- ranges

TEST(SweepSpec, LinspaceAgainstClosedForms) {
  // k/10 is the correctly rounded double of k/10 (one division); the range is
  // computed in long double and rounded once more: within 1 ulp.
  const auto v = values("lq.R[0][0]=0..1:11");
  ASSERT_EQ(v.size(), 11u);
  for (int k = 0; k < 11; ++k) EXPECT_LE(ulps(v[k], k / 10.0), 1u) << k;
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), 1.0);
  // Exactly representable points are exact, either direction.
  EXPECT_THAT(values("k=-2.5..7.5:5"), ElementsAre(-2.5, 0, 2.5, 5, 7.5));
  EXPECT_THAT(values("k=1..0:5"), ElementsAre(1, 0.75, 0.5, 0.25, 0));
  EXPECT_THAT(values("k=3..3:1"), ElementsAre(3));
  EXPECT_THAT(values("k=3..3:3"), ElementsAre(3, 3, 3));
  // HI - LO overflows a double, not the computation.
  EXPECT_THAT(values("k=1e308..-1e308:3"), ElementsAre(1e308, 0, -1e308));
}

TEST(SweepSpec, LogspaceAgainstClosedForms) {
  // Decades: exactly 10^k.
  EXPECT_THAT(values("k=1..1e6:7:log"), ElementsAre(1, 10, 100, 1e3, 1e4, 1e5, 1e6));
  EXPECT_THAT(values("k=-1..-100:3:log"), ElementsAre(-1, -10, -100));
  EXPECT_THAT(values("k=2..2:1:log"), ElementsAre(2));
  // Half decades: 10^(k/2 - 3), the exponent exact, powl rounded to double:
  // within 4 ulp (the brief's bound; observed <= 1).
  const auto v = values("k=1e-3..1e3:13:log");
  ASSERT_EQ(v.size(), 13u);
  EXPECT_EQ(v.front(), 1e-3);
  EXPECT_EQ(v.back(), 1e3);
  for (int k = 0; k < 13; ++k) EXPECT_LE(ulps(v[k], static_cast<double>(std::pow(10.0L, k / 2.0L - 3))), 4u) << k;
  // The whole range of doubles: against the decimal literals, within 4 ulp.
  const auto w = values("k=1e-300..1e300:7:log");
  const double expected[] = {1e-300, 1e-200, 1e-100, 1, 1e100, 1e200, 1e300};
  for (int k = 0; k < 7; ++k) EXPECT_LE(ulps(w[k], expected[k]), 4u) << k;
  // The generic closed form 10^(log10 lo + k (log10 hi - log10 lo) / (N - 1)), long double: 4 ulp.
  const double lo = 0.37, hi = 4.1e4;
  const auto g = values(fmt::format("k={}..{}:9:log", lo, hi));
  for (int k = 0; k < 9; ++k) {
    const long double e = std::log10(static_cast<long double>(lo)) +
                          k * (std::log10(static_cast<long double>(hi)) - std::log10(static_cast<long double>(lo))) / 8;
    EXPECT_LE(ulps(g[k], static_cast<double>(std::pow(10.0L, e))), 4u) << k;
  }
}

TEST(SweepSpec, ListsKeepTheirOrderAndSpelling) {
  const SweepAxis a = parse_vary("compensator.Gamma[diag(1,10)].value[1][1]= 1, 2.5 ,-3e-2,+4,inf,-inf,1e-300");
  EXPECT_EQ(a.key, "compensator.Gamma[diag(1,10)].value[1][1]");
  EXPECT_EQ(a.spec, "1, 2.5 ,-3e-2,+4,inf,-inf,1e-300");
  EXPECT_THAT(a.values, ElementsAre(1, 2.5, -3e-2, 4, HUGE_VAL, -HUGE_VAL, 1e-300));
  EXPECT_THAT(values("k=5e-324"), ElementsAre(5e-324));
  // The key is split at the last '=', so a quoted key may hold one.
  EXPECT_EQ(parse_vary("t.\"a=b\"=1").key, "t.\"a=b\"");
}

// ------------------------------------------------------------------- errors

TEST(SweepSpecErrors, EachNamesTheOptionTheTokenAndWhatWasExpected) {
  EXPECT_EQ(vary_error("lq.R[0][0]=1..0:0"), "--vary \"lq.R[0][0]=1..0:0\": empty range: N = 0, expected N >= 1");
  EXPECT_EQ(vary_error("k=-1..10:5:log"),
            "--vary \"k=-1..10:5:log\": log range through zero: LO = -1, HI = 10, expected LO and HI both > 0 or both "
            "< 0");
  EXPECT_THAT(vary_error("k=0..10:5:log"), HasSubstr("log range through zero: LO = 0, HI = 10"));
  EXPECT_EQ(vary_error("k=1..2x:3"), "--vary \"k=1..2x:3\": HI \"2x\": expected a number");
  EXPECT_THAT(vary_error("k=1y..2:3"), HasSubstr("LO \"1y\": expected a number"));
  EXPECT_THAT(vary_error("k=1,abc"), HasSubstr("list entry 1 \"abc\": expected a number"));
  EXPECT_THAT(vary_error("k=1,,2"), HasSubstr("list entry 1 \"\": expected a number"));
  EXPECT_THAT(vary_error("k=1..2:3.5"), HasSubstr("N \"3.5\": expected an integer N >= 1"));
  EXPECT_THAT(vary_error("k=1..2:-3"), HasSubstr("N \"-3\": expected an integer N >= 1"));
  EXPECT_THAT(vary_error("k=1..2:3:lg"), HasSubstr("\"lg\" after N: expected log (LO..HI:N:log)"));
  EXPECT_THAT(vary_error("k=1..2"), HasSubstr("range \"1..2\": expected LO..HI:N or LO..HI:N:log"));
  EXPECT_THAT(vary_error("k=1..2:1"), HasSubstr("N = 1 with LO = 1, HI = 2: one value needs LO == HI"));
  EXPECT_THAT(vary_error("k=1..inf:3"), HasSubstr("a range needs finite ends, got LO = 1, HI = inf"));
  EXPECT_THAT(vary_error("k=nan"), HasSubstr("list entry 0 \"nan\": expected a number, got nan"));
  EXPECT_THAT(vary_error("k=1e400"), HasSubstr("list entry 0 \"1e400\": out of the range of a double"));
  EXPECT_THAT(vary_error("k=0..1:20000000"), HasSubstr("N = 20000000, more than the limit of 10000000 values"));
  EXPECT_THAT(vary_error("lq.R"), HasSubstr("--vary \"lq.R\": expected KEY=SPEC"));
  EXPECT_THAT(vary_error("k="), HasSubstr("--vary \"k=\": empty SPEC"));
  EXPECT_THAT(vary_error("=1"), HasSubstr("--vary \"=1\": bad path \"\": expected a key"));
  EXPECT_THAT(vary_error("lq.Q[0=1,2"), HasSubstr("bad path \"lq.Q[0\": expected ']'"));
}

// ------------------------------------------------------------- [sweep] table

// test::Toml's lines 1-15, then the [sweep] table from line 16.
std::string with_sweep(const std::string& sweep) {
  test::Toml t;
  t.extra = sweep;
  return t.str();
}

// The error of the [sweep] table: parse_scenario and parse_sweep_table agree.
std::string sweep_error(const std::string& sweep) {
  const std::string text = with_sweep(sweep);
  const std::string e = test::parse_error(text);
  EXPECT_EQ(error_of([&] { parse_sweep_table(text, "bad.toml"); }), e);
  return e;
}

TEST(SweepTable, SameValuesAsTheCliSpelling) {
  const std::string text = with_sweep(
      "[sweep]\n"
      "combine = \"zip\"\n"
      "[[sweep.vary]]\n"
      "key = \"lq.R[0][0]\"\n"
      "logspace = [1, 1000, 4]\n"
      "[[sweep.vary]]\n"
      "key = \"observer.poles[0]\"\n"
      "linspace = [-400, -100.5, 4]\n"
      "[[sweep.vary]]\n"
      "key = 'compensator.Gamma[g].value[1][1]'\n"
      "values = [1, 10, 100.5, 1e3]\n");
  const SweepSpec s = parse_sweep_table(text, "s.toml");
  EXPECT_EQ(s.combine, SweepSpec::Combine::zip);
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.axes[0].spec, "1..1000:4:log");
  EXPECT_EQ(s.axes[1].spec, "-400..-100.5:4");
  EXPECT_EQ(s.axes[2].spec, "1,10,100.5,1000");
  for (const SweepAxis& a : s.axes) {
    EXPECT_EQ(a.values, values(a.key + "=" + a.spec)) << a.key;
    ASSERT_EQ(a.values.size(), 4u);
  }
  EXPECT_THAT(s.axes[0].values, ElementsAre(1, 10, 100, 1000));
  EXPECT_EQ(point_count(s), 4u);
  EXPECT_NO_THROW(parse_scenario(text));  // parse_scenario accepts [sweep]
  // No [sweep]: an empty spec, whose one point is the scenario itself.
  const SweepSpec none = parse_sweep_table(with_sweep(""));
  EXPECT_TRUE(none.axes.empty());
  EXPECT_EQ(none.combine, SweepSpec::Combine::product);
  EXPECT_EQ(expand(none), std::vector<SweepPoint>{SweepPoint{}});
}

TEST(SweepTable, ErrorsNameTheEntryTheKeyAndTheLine) {
  const std::string vary = "[sweep]\n[[sweep.vary]]\nkey = \"lq.R[0][0]\"\n";  // lines 16-18
  EXPECT_EQ(sweep_error(vary + "linspace = [1, 0, 0]\n"),
            "bad.toml: [[sweep.vary]][0] linspace: empty range: N = 0, expected N >= 1 (line 19)");
  EXPECT_THAT(
      sweep_error(vary + "logspace = [-1, 10, 3]\n"),
      AllOf(HasSubstr("[[sweep.vary]][0] logspace: log range through zero: LO = -1, HI = 10"), HasSubstr("(line 19)")));
  EXPECT_THAT(sweep_error(vary + "linspace = [1, 2]\n"), HasSubstr("linspace: expected [lo, hi, n], got array [1, 2]"));
  EXPECT_THAT(sweep_error(vary + "linspace = [1, 2, 5.0]\n"), HasSubstr("n: expected an integer N >= 1, got float 5"));
  EXPECT_THAT(sweep_error(vary + "linspace = [1, nan, 5]\n"), HasSubstr("hi: expected a finite number, got nan"));
  EXPECT_THAT(sweep_error(vary + "values = []\n"), HasSubstr("[[sweep.vary]][0] values: expected a non-empty array"));
  EXPECT_THAT(sweep_error(vary + "values = [1, nan]\n"), HasSubstr("entry 1: expected a number or +-inf, got nan"));
  EXPECT_THAT(
      sweep_error(vary + "values = [1]\nlinspace = [1, 2, 3]\n"),
      HasSubstr("[[sweep.vary]][0]: expected exactly one of values, linspace, logspace, got values and linspace"));
  EXPECT_THAT(sweep_error(vary), HasSubstr("expected exactly one of values, linspace, logspace, got none"));
  EXPECT_THAT(
      sweep_error(vary + "values = [1]\nstep = 2\n"),
      HasSubstr("[[sweep.vary]][0] step: unknown key (= integer 2); known keys: key, values, linspace, logspace"));
  EXPECT_THAT(sweep_error("[sweep]\nmode = 1\n"), HasSubstr("[sweep] mode: unknown key"));
  EXPECT_THAT(sweep_error("[sweep]\ncombine = \"cartesian\"\n"),
              HasSubstr("[sweep] combine: expected one of \"product\", \"zip\", got \"cartesian\""));
  EXPECT_THAT(sweep_error("[sweep]\n"), HasSubstr("[sweep] vary: missing required key"));
  const std::string not_a_table = "sweep = 1\n" + test::Toml().str();
  EXPECT_EQ(test::parse_error(not_a_table), "bad.toml: [sweep]: expected a table, got integer 1 (line 1)");
  EXPECT_EQ(error_of([&] { parse_sweep_table(not_a_table, "bad.toml"); }), test::parse_error(not_a_table));
  EXPECT_THAT(sweep_error("[[sweep.vary]]\nvalues = [1]\n"), HasSubstr("[[sweep.vary]][0] key: missing required key"));
  // The key against the document: all 22 paths listed (fewer than 40).
  EXPECT_THAT(sweep_error("[sweep]\n[[sweep.vary]]\nkey = \"lq.Q[2][0]\"\nvalues = [1]\n"),
              AllOf(HasSubstr("bad.toml: [[sweep.vary]][0] key: unknown path \"lq.Q[2][0]\"; the numeric paths are: "
                              "plant.A[0][0], plant.A[0][1], "),
                    HasSubstr("compensator.Gamma[g].value[1][1] (line 18)")));
  EXPECT_THAT(sweep_error("[sweep]\n[[sweep.vary]]\nkey = \"lq\"\nvalues = [1]\n"),
              HasSubstr("[[sweep.vary]][0] key: path \"lq\" names a table {Q, R}, not a number"));
  EXPECT_THAT(sweep_error(vary + "values = [1]\n[[sweep.vary]]\nkey = 'lq.\"R\"[0][00]'\nvalues = [2]\n"),
              HasSubstr("[[sweep.vary]][1] key: path \"lq.\"R\"[0][00]\" is varied twice: by axis 0 (\"lq.R[0][0]\") "
                        "and axis 1 (line 21)"));
  EXPECT_THAT(sweep_error("[sweep]\ncombine = \"zip\"\n[[sweep.vary]]\nkey = \"lq.R[0][0]\"\nvalues = [1, 2]\n"
                          "[[sweep.vary]]\nkey = \"lq.Q[0][0]\"\nvalues = [1, 2, 3]\n"),
              HasSubstr("bad.toml: [sweep]: a zipped sweep needs axes of equal length, got 2 (lq.R[0][0]), "
                        "3 (lq.Q[0][0]) (line 16)"));
}

// ------------------------------------------------------------ keys, points

TEST(SweepKeys, UnknownKeyHasSetNumericsMessage) {
  const std::string text = test::Toml().str();
  SweepSpec s;
  s.axes = {parse_vary("lq.R[0][0]=1,2"), parse_vary("lq.Q[2][0]=1,2")};
  const std::string from_set = error_of([&] { set_numeric(text, {{"lq.Q[2][0]", 1}}, "f.toml"); });
  EXPECT_THAT(from_set, HasSubstr("f.toml: unknown path \"lq.Q[2][0]\"; the numeric paths are: plant.A[0][0]"));
  EXPECT_EQ(error_of([&] { check_keys(s, text, "f.toml"); }), from_set);
  s.axes[1] = parse_vary("lq.R[00][0]=3");
  EXPECT_EQ(error_of([&] { check_keys(s, text, "f.toml"); }),
            "f.toml: path \"lq.R[00][0]\" is varied twice: by axis 0 (\"lq.R[0][0]\") and axis 1");
  s.axes[1] = parse_vary("lq.Q[1][1]=3");
  EXPECT_NO_THROW(check_keys(s, text, "f.toml"));
}

SweepSpec spec_of(std::initializer_list<const char*> options, SweepSpec::Combine c) {
  SweepSpec s;
  s.combine = c;
  for (const char* o : options) s.axes.push_back(parse_vary(o));
  return s;
}

TEST(SweepPoints, ProductLastAxisFastestZipTogether) {
  using P = SweepPoint;
  const SweepSpec prod = spec_of({"a=1,2", "b=10,20,30"}, SweepSpec::Combine::product);
  EXPECT_EQ(expand(prod), (std::vector<P>{{{"a", 1}, {"b", 10}},
                                          {{"a", 1}, {"b", 20}},
                                          {{"a", 1}, {"b", 30}},
                                          {{"a", 2}, {"b", 10}},
                                          {{"a", 2}, {"b", 20}},
                                          {{"a", 2}, {"b", 30}}}));
  EXPECT_EQ(sweep_point(prod, 4), (P{{"a", 2}, {"b", 20}}));
  EXPECT_THROW(sweep_point(prod, 6), std::out_of_range);
  const SweepSpec zip = spec_of({"a=1,2,3", "b=4..6:3"}, SweepSpec::Combine::zip);
  EXPECT_EQ(expand(zip), (std::vector<P>{{{"a", 1}, {"b", 4}}, {{"a", 2}, {"b", 5}}, {{"a", 3}, {"b", 6}}}));
  EXPECT_EQ(error_of([] {
              point_count(spec_of({"a=1,2", "b=1,2,3"}, SweepSpec::Combine::zip));
            }),
            "a zipped sweep needs axes of equal length, got 2 (a), 3 (b)");
}

TEST(SweepPoints, TooManyPointsIsAnErrorNotAHang) {
  const SweepSpec big = spec_of({"a=0..1:1000", "b=0..1:1000", "c=0..1:100"}, SweepSpec::Combine::product);
  const std::string e = error_of([&] { expand(big); });
  EXPECT_THAT(e, AllOf(HasSubstr("more than the limit of 10000000 points"), HasSubstr("1000 (a), 1000 (b), 100 (c)")));
  EXPECT_EQ(point_count(spec_of({"a=0..1:1000", "b=0..1:10000"}, SweepSpec::Combine::product)), 10'000'000u);
  SweepSpec empty_axis;
  empty_axis.axes.push_back({"a", {}, ""});
  EXPECT_EQ(error_of([&] { point_count(empty_axis); }), "sweep axis \"a\" has no values");
}

// Random specs: a range's ends are exact, its values monotone and within the
// stated tolerance of the closed form (lin: 1 ulp of max(|LO|, |HI|); log: 4
// ulp), the TOML and CLI spellings agree, and the points are the product or zip.
TEST(SweepProperty, RandomSpecs) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> exponent(-6, 6), unit(0, 1);
  std::uniform_int_distribution<int> count(1, 12), coin(0, 1), axes(1, 3);
  const auto random_value = [&] { return (coin(rng) ? -1 : 1) * std::pow(10.0, exponent(rng)); };
  for (int trial = 0; trial < 300; ++trial) {
    SweepSpec spec;
    spec.combine = coin(rng) ? SweepSpec::Combine::zip : SweepSpec::Combine::product;
    const int n_axes = axes(rng);
    const int zip_len = count(rng);
    std::string toml = "a = 1.0\nb = 2.0\nc = 3.0\n[sweep]\ncombine = \"" +
                       std::string(spec.combine == SweepSpec::Combine::zip ? "zip" : "product") + "\"\n";
    for (int k = 0; k < n_axes; ++k) {
      const std::string key(1, static_cast<char>('a' + k));
      const int n = spec.combine == SweepSpec::Combine::zip ? zip_len : count(rng);
      const double lo = random_value();
      const double hi = n == 1 ? lo : (coin(rng) ? std::copysign(std::pow(10.0, exponent(rng)), lo) : random_value());
      const bool log = (lo > 0) == (hi > 0) && coin(rng);
      const std::string option = fmt::format("{}={}..{}:{}{}", key, lo, hi, n, log ? ":log" : "");
      const SweepAxis a = parse_vary(option);
      ASSERT_EQ(a.values.size(), static_cast<std::size_t>(n)) << option;
      ASSERT_EQ(a.values.front(), lo) << option;
      ASSERT_EQ(a.values.back(), hi) << option;
      for (int j = 1; j < n; ++j)
        ASSERT_TRUE(hi >= lo ? a.values[j] >= a.values[j - 1] : a.values[j] <= a.values[j - 1]) << option;
      for (int j = 0; j < n && n > 1; ++j) {
        const long double t = static_cast<long double>(j) / (n - 1);
        if (log) {
          const long double la = std::log10(std::fabs(static_cast<long double>(lo)));
          const long double lb = std::log10(std::fabs(static_cast<long double>(hi)));
          const double exact = static_cast<double>(std::copysign(std::pow(10.0L, la + t * (lb - la)), lo));
          ASSERT_LE(ulps(a.values[j], exact), 4u) << option << " [" << j << "]";
        } else {
          const long double exact = lo + t * (static_cast<long double>(hi) - lo);
          ASSERT_LE(std::fabs(a.values[j] - exact),
                    std::numeric_limits<double>::epsilon() * std::max(std::fabs(lo), std::fabs(hi)))
              << option << " [" << j << "]";
        }
      }
      toml += fmt::format("[[sweep.vary]]\nkey = \"{}\"\n{} = [{}, {}, {}]\n", key, log ? "logspace" : "linspace", lo,
                          hi, n);
      spec.axes.push_back(a);
    }
    // The [sweep] table gives the same axes, spelt as the CLI would.
    const SweepSpec from_toml = parse_sweep_table(toml, "p.toml");
    ASSERT_EQ(from_toml.axes.size(), spec.axes.size());
    for (std::size_t k = 0; k < spec.axes.size(); ++k) {
      EXPECT_EQ(from_toml.axes[k].values, spec.axes[k].values);
      EXPECT_EQ(from_toml.axes[k].spec, spec.axes[k].spec);
    }
    // The points: nested loops, the first axis outermost; or zipped.
    std::vector<SweepPoint> expected;
    if (spec.combine == SweepSpec::Combine::zip) {
      for (int i = 0; i < zip_len; ++i) {
        SweepPoint p;
        for (const SweepAxis& a : spec.axes) p.emplace_back(a.key, a.values[i]);
        expected.push_back(p);
      }
    } else {
      expected = {SweepPoint{}};
      for (const SweepAxis& a : spec.axes) {
        std::vector<SweepPoint> next;
        for (const SweepPoint& p : expected)
          for (double v : a.values) {
            SweepPoint q = p;
            q.emplace_back(a.key, v);
            next.push_back(q);
          }
        expected = next;
      }
    }
    ASSERT_EQ(expand(spec), expected) << toml;
    ASSERT_EQ(point_count(spec), expected.size());
  }
}

// A sweep over a shipped scenario, end to end: every point parses with its values.
TEST(SweepPoints, ShippedScenarioPointsParseWithTheirValues) {
  std::ifstream f(test::shipped("paper_case_study.toml"), std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const SweepSpec s = spec_of({"compensator.Gamma[diag(1,10)].value[1][1]=1,10", "lq.R[0][0]=1..100:3:log"},
                              SweepSpec::Combine::product);
  check_keys(s, text, "cs.toml");
  const auto points = expand(s);
  ASSERT_EQ(points.size(), 6u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Scenario p = parse_scenario(set_numeric(text, points[i], "cs.toml"), "cs.toml");
    EXPECT_EQ(p.cases[2].Gamma(1, 1), i < 3 ? 1 : 10) << i;
    const double R[] = {1, 10, 100};
    EXPECT_EQ(p.spec.R(0, 0), R[i % 3]) << i;
  }
}

}  // namespace
}  // namespace adrc::scenario

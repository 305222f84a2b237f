// Scenario paths: the numeric leaves of every shipped scenario can be named,
// set and read back by parse_scenario bit for bit, the quoting rule keeps odd
// keys addressable, the text outside the number is kept, and every error names
// the file and the path.
#include "adrc/scenario/scenario_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <toml++/toml.h>

#include "adrc/scenario/scenario.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string shipped_text(const std::string& name) { return read(test::shipped(name)); }

// scenarios/*.toml and scenarios/examples/*.toml, sorted.
std::vector<std::string> shipped_files() {
  std::vector<std::string> out;
  for (const char* dir : {"/scenarios", "/scenarios/examples"})
    for (const auto& e : std::filesystem::directory_iterator(std::string(ADRC_SOURCE_DIR) + dir))
      if (e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string set_error(const std::string& text, const std::vector<std::pair<std::string, double>>& a) {
  return test::error_of([&] { set_numeric(text, a, "s.toml"); });
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

// ------------------------------------------------------------------ listing

TEST(ScenarioPaths, EmbeddedCaseStudyInDocumentOrder) {
  EXPECT_THAT(
      numeric_paths(shipped_text("embedded_case_study.toml")),
      ElementsAre("lq.Q[0][0]", "lq.Q[0][1]", "lq.Q[1][0]", "lq.Q[1][1]", "lq.R[0][0]", "observer.poles[0]",
                  "observer.poles[1]", "observer.poles[2]", "compensator.Gamma[diag(1,10)].value[0][0]",
                  "compensator.Gamma[diag(1,10)].value[0][1]", "compensator.Gamma[diag(1,10)].value[1][0]",
                  "compensator.Gamma[diag(1,10)].value[1][1]", "limits.u_min[0]", "limits.u_max[0]", "sampling.Ts"));
}

TEST(ScenarioPaths, NamedEntriesAndQuotedKeysOfThePaperScenarios) {
  const auto cs = numeric_paths(shipped_text("paper_case_study.toml"));
  for (const char* p : {"simulation.T", "simulation.h", "simulation.record_every", "simulation.plant.b",
                        "simulation.disturbance[sin].terms[0].amp", "simulation.disturbance[sin].terms[0].omega",
                        "simulation.disturbance[pulse].terms[0].t1", "reference.iae.sin.\"diag(1,10)\"",
                        "reference.iae.pulse.conventional", "compensator.Gamma[conventional].value[1][1]"})
    EXPECT_THAT(cs, Contains(p));
  const auto iwp = numeric_paths(shipped_text("paper_iwp.toml"));
  for (const char* p : {"plant.parameters.m_b", "plant.parameters.I_w", "observer.L[2][0]",
                        "compensator.Gamma[\"[1,20]\"].value[1][1]", "reference.peak_abs_e.pulse.\"[1,50]\"",
                        "simulation.plant.speed_bandwidth", "simulation.disturbance[pulse].terms[0].amp"})
    EXPECT_THAT(iwp, Contains(p));
  EXPECT_THAT(numeric_paths(shipped_text("examples/inverted_pendulum_equations.toml")),
              AllOf(Contains("plant.equations.parameters.m"), Contains("plant.operating_point.x[1]"),
                    Contains("simulation.disturbance[torque pulse].terms[0].t0") /* a space needs no quotes */));
}

TEST(ScenarioPaths, QuotingRuleKeepsOddKeysAddressable) {
  const std::string doc = R"(top = 1
"a b" = 2.5
"x.y" = { "z[0]" = 3 }
grid = [[1, 2], [3, 4]]
[[item]]
name = "3"
v = 1.0
[[item]]
name = "[1,20]"
v = 2.0
[[item]]
name = "dup"
v = 3.0
[[item]]
name = "dup"
v = 4.0
[[item]]
v = 5.0
[t]
'q"uote' = 6.0
"back\\slash" = 7.0
flag = true
[sweep]
x = 1
)";
  const std::vector<std::string> expected = {
      "top",        "\"a b\"",    "\"x.y\".\"z[0]\"", "grid[0][0]",         "grid[0][1]",
      "grid[1][0]", "grid[1][1]", "item[\"3\"].v",    "item[\"[1,20]\"].v", "item[2].v",
      "item[3].v",  "item[4].v",  "t.\"q\\\"uote\"",  "t.\"back\\\\slash\""};
  ASSERT_EQ(numeric_paths(doc), expected);  // [sweep] has no paths; duplicate names fall back to [i]
  const std::vector<double> values = {1, 2.5, 3, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(numeric_value(doc, expected[k]), values[k]) << expected[k];
    EXPECT_EQ(numeric_value(set_numeric(doc, {{expected[k], -8.5}}), expected[k]), -8.5) << expected[k];
  }
  // Other spellings of the same leaves.
  EXPECT_EQ(numeric_value(doc, "\"top\""), 1);
  EXPECT_EQ(numeric_value(doc, "item[004].v"), 5);
  EXPECT_EQ(numeric_value(doc, "\"t\".\"back\\\\slash\""), 7);
  EXPECT_EQ(numeric_value(doc, "\"x.y\".\"z[0]\""), 3);
}

// ---------------------------------------------------------- set, read back

// The schema's integer keys (docs/scenarios.md).
bool integer_key(const std::string& path) {
  for (const char* k : {".record_every", ".seed", ".channel", ".order", ".smoothness", ".samples"}) {
    const std::string key = k;
    if (path.size() >= key.size() && path.compare(path.size() - key.size(), key.size(), key) == 0) return true;
  }
  return false;
}

// A new value for a leaf that the schema still accepts: the next double away
// from zero (0 -> the smallest subnormal); an integer key + 1, but a channel
// keeps its value (its range is the plant's channel count).
double perturbed(const std::string& path, double v) {
  if (integer_key(path)) return path.find(".channel") != std::string::npos ? v : v + 1;
  if (v == 0) return std::numeric_limits<double>::denorm_min();
  return std::nextafter(v, v > 0 ? HUGE_VAL : -HUGE_VAL);
}

TEST(ScenarioPaths, EveryLeafOfEveryShippedScenarioCanBeSetAndParsed) {
  const auto files = shipped_files();
  ASSERT_GE(files.size(), 12u);
  std::size_t leaves = 0;
  for (const std::string& file : files) {
    const std::string text = read(file);
    const std::vector<std::string> paths = numeric_paths(text, file);
    ASSERT_FALSE(paths.empty()) << file;
    const auto before = lines(text);
    std::vector<std::pair<std::string, double>> all;
    for (const std::string& p : paths) {
      const double v = numeric_value(text, p, file);
      const double nv = perturbed(p, v);
      all.emplace_back(p, nv);
      // One at a time: the value reads back, and only its line changed
      // (comments and layout are kept).
      const std::string out = set_numeric(text, {{p, nv}}, file);
      ++leaves;
      EXPECT_TRUE(same_bits(numeric_value(out, p, file), nv)) << file << ": " << p;
      const auto after = lines(out);
      ASSERT_EQ(after.size(), before.size()) << file << ": " << p;
      int changed = 0;
      for (std::size_t i = 0; i < after.size(); ++i) changed += after[i] != before[i];
      EXPECT_EQ(changed, nv == v ? 0 : 1) << file << ": " << p;
    }
    // All at once (parse_scenario is the slow part: one parse a file): the
    // schema accepts every new value, and every leaf has it.
    const std::string out = set_numeric(text, all, file);
    EXPECT_EQ(numeric_paths(out, file), paths) << file;
    for (const auto& [p, nv] : all) EXPECT_TRUE(same_bits(numeric_value(out, p, file), nv)) << file << ": " << p;
    try {
      parse_scenario(out, file);
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GT(leaves, 400u);
}

// Representative keys against the parsed Scenario's fields.
TEST(ScenarioPaths, SetValuesArriveInTheParsedScenario) {
  {
    const std::string text = shipped_text("paper_case_study.toml");
    const Scenario s = parse_scenario(set_numeric(text,
                                                  {{"compensator.Gamma[diag(1,10)].value[1][1]", 12.5},
                                                   {"lq.Q[0][0]", 0.1},
                                                   {"lq.R[0][0]", 1.0 / 3},
                                                   {"observer.poles[1]", -123.456},
                                                   {"limits.u_max[0]", 12.0},
                                                   {"simulation.T", 7.25},
                                                   {"simulation.record_every", 20},
                                                   {"simulation.plant.b", 11.25},
                                                   {"simulation.disturbance[sin].terms[0].amp", 3.5},
                                                   {"simulation.disturbance[pulse].terms[0].t1", 0.7},
                                                   {"reference.iae.sin.\"diag(1,10)\"", 6.5e-3}},
                                                  "cs.toml"),
                                      "cs.toml");
    EXPECT_EQ(s.cases[2].name, "diag(1,10)");
    EXPECT_EQ(s.cases[2].Gamma(1, 1), 12.5);
    EXPECT_EQ(s.cases[3].Gamma(1, 1), 100);  // the others untouched
    EXPECT_EQ(s.spec.Q(0, 0), 0.1);
    EXPECT_EQ(s.spec.R(0, 0), 1.0 / 3);
    EXPECT_EQ((*s.spec.observer.poles)(1), std::complex<double>(-123.456, 0));
    EXPECT_EQ((*s.spec.observer.poles)(0), std::complex<double>(-400, 0));
    EXPECT_EQ(s.spec.u_max(0), 12.0);
    ASSERT_TRUE(s.simulation.has_value());
    EXPECT_EQ(s.simulation->options.T, 7.25);
    EXPECT_EQ(s.simulation->options.record_every, 20u);
    EXPECT_EQ(s.simulation->plant.values["b"], 11.25);
    EXPECT_EQ(s.simulation->disturbances[0].d[0].terms()[0].amp, 3.5);
    EXPECT_EQ(s.simulation->disturbances[1].d[0].terms()[0].t1, 0.7);
    EXPECT_EQ(s.reference.values.at("iae").at("sin").at("diag(1,10)"), 6.5e-3);
  }
  {
    const Scenario s =
        parse_scenario(set_numeric(shipped_text("paper_case_study_sampled.toml"), {{"sampling.Ts", 0.002}}));
    EXPECT_EQ(*s.spec.Ts, 0.002);
  }
  {
    const Scenario s = parse_scenario(set_numeric(shipped_text("examples/dc_motor.toml"),
                                                  {{"observer.bandwidth", 250.5}, {"plant.parameters.J", 6.5e-5}}));
    EXPECT_EQ(*s.spec.observer.bandwidth, 250.5);
    EXPECT_EQ(s.plant.values["J"], 6.5e-5);
  }
  {
    const Scenario s =
        parse_scenario(set_numeric(shipped_text("paper_iwp.toml"), {{"observer.L[2][0]", 6100},
                                                                    {"compensator.Gamma[\"[1,50]\"].value[1][1]", 55},
                                                                    {"plant.parameters.m_b", 0.2}}));
    EXPECT_EQ((*s.spec.observer.gain)(2, 0), 6100);
    EXPECT_EQ(s.cases[2].name, "[1,50]");
    EXPECT_EQ(s.cases[2].Gamma(1, 1), 55);
    EXPECT_EQ(s.plant.values["m_b"], 0.2);
  }
}

TEST(ScenarioPaths, AwkwardDoublesRoundTripBitExact) {
  const std::string text = shipped_text("paper_case_study.toml");
  for (const double v : {0.1, 1e-300, 5e-324, -0.0, 1.7976931348623157e308, -1.7976931348623157e308, 1.0 / 3,
                         2.2250738585072014e-308, 2.225073858507201e-308, 9007199254740993.0, 1e23, 100.0, -7.0}) {
    const std::string out = set_numeric(text, {{"lq.Q[0][1]", v}});
    const Scenario s = parse_scenario(out);
    EXPECT_TRUE(same_bits(s.spec.Q(0, 1), v)) << v << " read back as " << s.spec.Q(0, 1);
  }
  // +-inf where the schema allows it (limits), as TOML's inf.
  const Scenario s = parse_scenario(set_numeric(text, {{"limits.u_max[0]", HUGE_VAL}, {"limits.u_min[0]", -HUGE_VAL}}));
  EXPECT_EQ(s.spec.u_max(0), HUGE_VAL);
  EXPECT_EQ(s.spec.u_min(0), -HUGE_VAL);
}

TEST(ScenarioPaths, RandomDoublesRoundTripBitExact) {
  // 3000 random finite bit patterns (every exponent, subnormals included).
  std::mt19937_64 rng(12);
  const std::string text = "x = 1.0\ny = [0.5, 2]\n";
  for (int k = 0; k < 3000; ++k) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string out = set_numeric(text, {{"x", v}, {"y[0]", -v}});
    ASSERT_TRUE(same_bits(numeric_value(out, "x"), v)) << out;
    ASSERT_TRUE(same_bits(numeric_value(out, "y[0]"), -v)) << out;
  }
}

TEST(ScenarioPaths, IntegerLeavesStayIntegersWhenIntegral) {
  const std::string text = shipped_text("paper_case_study.toml");
  EXPECT_THAT(set_numeric(text, {{"simulation.record_every", 20}}), HasSubstr("record_every = 20 "));
  EXPECT_THAT(set_numeric(text, {{"lq.R[0][0]", 20}}), HasSubstr("R = [[20.0]]"));  // a float stays a float
  EXPECT_THAT(set_numeric("n = 3\n", {{"n", -0.0}}), HasSubstr("n = 0\n"));
  EXPECT_THAT(set_numeric("n = 3\n", {{"n", 1e300}}), HasSubstr("n = 1e+300\n"));
  EXPECT_THAT(set_numeric("n = 0x10\n", {{"n", 2.5}}), HasSubstr("n = 2.5\n"));
  // A non-integral value at an integer key is the schema's error, naming the key.
  EXPECT_THAT(test::parse_error(set_numeric(text, {{"simulation.record_every", 2.5}})),
              AllOf(HasSubstr("record_every"), HasSubstr("expected an integer"), HasSubstr("2.5")));
}

TEST(ScenarioPaths, EditsKeepCommentsAndNonAsciiColumns) {
  const std::string text = "# θ̇ ≥ 0\nx = {s = \"θθθ\", v = 3.25}  # ω\ny = [1, 2,   3]\n";
  const std::string out = set_numeric(text, {{"x.v", -1e-5}, {"y[2]", 30}, {"y[0]", 0.5}});
  EXPECT_EQ(out, "# θ̇ ≥ 0\nx = {s = \"θθθ\", v = -1e-05}  # ω\ny = [0.5, 2,   30]\n");
  // Other spellings of numbers, a multi-line array, dotted keys, a spaced header.
  const std::string odd =
      "p = +1.5\nq = -inf\nr = 1_000.25\ns = [\n  1,\n  2, # two\n]\nd.e = 5\n[ w . \"x y\" ]\nm = 0o17\n";
  EXPECT_EQ(set_numeric(odd, {{"p", 2}, {"q", 0.25}, {"r", -3}, {"s[1]", 7.5}, {"d.e", 8}, {"w.\"x y\".m", 9}}),
            "p = 2.0\nq = 0.25\nr = -3.0\ns = [\n  1,\n  7.5, # two\n]\nd.e = 8\n[ w . \"x y\" ]\nm = 9\n");
  const std::string crlf = "a = 1.5\r\nb = 2.5\r\n";
  EXPECT_EQ(set_numeric(crlf, {{"b", 7}}), "a = 1.5\r\nb = 7.0\r\n");
}

// ------------------------------------------------------------------- errors

TEST(ScenarioPathErrors, UnknownPathInASmallDocumentListsEveryPath) {
  EXPECT_EQ(set_error("a = 1\n[t]\nb = [2, 3]\ns = \"x\"\n", {{"t.c", 1}}),
            "s.toml: unknown path \"t.c\"; the numeric paths are: a, t.b[0], t.b[1]");
}

TEST(ScenarioPathErrors, UnknownPathInALargeDocumentListsTheNearest) {
  const std::string text = shipped_text("paper_case_study.toml");
  ASSERT_GE(numeric_paths(text).size(), 40u);
  const std::string e = set_error(text, {{"lq.Q[2][0]", 1}});
  EXPECT_THAT(e, AllOf(HasSubstr("s.toml: unknown path \"lq.Q[2][0]\""),
                       HasSubstr("4 of the " + std::to_string(numeric_paths(text).size()) +
                                 " numeric paths start with \"lq.Q[\": lq.Q[0][0], lq.Q[0][1], lq.Q[1][0], lq.Q[1][1]"),
                       HasSubstr("are not listed"), Not(HasSubstr("lq.R"))));
  // Nothing in common: the first 40 and a count.
  EXPECT_THAT(set_error(text, {{"zzz", 1}}),
              AllOf(HasSubstr("unknown path \"zzz\"; the "), HasSubstr("lq.Q[0][0], "), HasSubstr(" more")));
  // A misspelt name of an array of tables.
  EXPECT_THAT(set_error(text, {{"compensator.Gamma[diag(1,1000)].value[1][1]", 1}}),
              AllOf(HasSubstr("4 of the 43 numeric paths start with \"compensator.Gamma[diag(1,100\": "
                              "compensator.Gamma[diag(1,100)].value[0][0]"),
                    Not(HasSubstr("compensator.Gamma[diag(1,10)]"))));
}

TEST(ScenarioPathErrors, APathNamingATableArrayOrStringIsNotANumber) {
  const std::string text = shipped_text("embedded_case_study.toml");
  EXPECT_THAT(set_error(text, {{"lq", 1}}),
              AllOf(HasSubstr("s.toml: path \"lq\" names a table {Q, R}, not a number"),
                    HasSubstr("its numeric paths are: lq.Q[0][0], lq.Q[0][1], lq.Q[1][0], lq.Q[1][1], lq.R[0][0]")));
  EXPECT_THAT(
      set_error(text, {{"lq.Q[1]", 1}}),
      HasSubstr("path \"lq.Q[1]\" names an array [0, 1], not a number; its numeric paths are: lq.Q[1][0], lq.Q[1][1]"));
  EXPECT_THAT(set_error(text, {{"name", 1}}),
              HasSubstr("path \"name\" names a string \"embedded_case_study\", not a number"));
  EXPECT_THAT(set_error(text, {{"compensator.acts_on", 1}}), HasSubstr("names a string \"estimate\""));
}

TEST(ScenarioPathErrors, BadPathSyntaxNamesThePosition) {
  const std::string text = "a = [1]\n";
  EXPECT_EQ(set_error(text, {{"a[0", 1}}), "s.toml: bad path \"a[0\": expected ']' at position 2 (0-based)");
  EXPECT_THAT(set_error(text, {{"a..b", 1}}), HasSubstr("bad path \"a..b\": expected a key"));
  EXPECT_THAT(set_error(text, {{"", 1}}), HasSubstr("bad path \"\": expected a key"));
  EXPECT_THAT(set_error(text, {{"a[]", 1}}), HasSubstr("expected an index or a name in []"));
  EXPECT_THAT(set_error(text, {{"\"a", 1}}), HasSubstr("unterminated quoted key"));
  EXPECT_THAT(set_error(text, {{"g[[1,20]]", 1}}), HasSubstr("must be quoted"));
  EXPECT_THAT(set_error(text, {{"a b", 1}}), HasSubstr("expected '.' or '['"));
}

TEST(ScenarioPathErrors, ALeafAssignedTwiceAndInvalidToml) {
  EXPECT_EQ(set_error("a = [1]\n", {{"a[0]", 1}, {"a[00]", 2}}), "s.toml: path \"a[00]\" is assigned twice");
  EXPECT_THAT(set_error("a = [1\n", {{"a[0]", 1}}), HasSubstr("s.toml: invalid TOML at line"));
  EXPECT_THAT(set_error("a = 1\n[sweep]\nb = 2\n", {{"sweep.b", 1}}),
              HasSubstr("unknown path \"sweep.b\"; the numeric paths are: a"));
}

// ------------------------------------------------------------ set_string

std::string string_error(const std::string& text, const std::string& path, const std::string& value) {
  try {
    set_string(text, path, value, "s.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioStrings, ReplacesOnlyTheStringAndReadsBack) {
  const std::string text = "# c\n[sampling]\nTs = 0.001\ndiscretization = \"euler\"   # how\nform = 'predictor'\n";
  EXPECT_EQ(set_string(text, "sampling.discretization", "zoh"),
            "# c\n[sampling]\nTs = 0.001\ndiscretization = \"zoh\"   # how\nform = 'predictor'\n");
  // A literal string becomes a basic one; quotes, backslashes and control
  // characters are escaped, and the text reads back as given.
  const std::string odd = set_string(text, "sampling.form", "a\"b\\c\td\x01");
  EXPECT_EQ(odd, "# c\n[sampling]\nTs = 0.001\ndiscretization = \"euler\"   # how\nform = \"a\\\"b\\\\c\\u0009d\\u0001\"\n");
  EXPECT_EQ(toml::parse(odd).at_path("sampling.form").value<std::string>(), "a\"b\\c\td\x01");
  EXPECT_EQ(set_string("n = \"θ\"\n", "n", "ω ≥ 0"), "n = \"ω ≥ 0\"\n");
}

TEST(ScenarioStrings, TheShippedDiscretizationsParse) {
  const std::string text = shipped_text("paper_case_study_sampled.toml");
  for (const char* d : {"euler", "zoh", "matched"}) {
    const Scenario s = parse_scenario(set_string(text, "sampling.discretization", d), "s.toml");
    ASSERT_TRUE(s.spec.Ts.has_value());
  }
  try {
    parse_scenario(set_string(text, "sampling.discretization", "bogus"), "s.toml");
    FAIL() << "a bad discretization parsed";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("discretization"), HasSubstr("bogus")));
  }
}

TEST(ScenarioStrings, ErrorsNameThePath) {
  const std::string text = "a = 1\n[t]\ns = \"x\"\nu = [\"p\", \"q\"]\n";
  EXPECT_EQ(string_error(text, "t.v", "y"), "s.toml: unknown path \"t.v\"; the string paths are: t.s, t.u[0], t.u[1]");
  EXPECT_EQ(string_error(text, "a", "y"), "s.toml: path \"a\" names an integer 1, not a string");
  EXPECT_EQ(string_error(text, "t", "y"), "s.toml: path \"t\" names a table {s, u}, not a string");
  EXPECT_THAT(string_error(text, "t[", "y"), HasSubstr("s.toml: "));
  EXPECT_EQ(string_error("a = 1\n", "b", "y"), "s.toml: unknown path \"b\"; the document has no string values");
}

}  // namespace
}  // namespace adrc::scenario

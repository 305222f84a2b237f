// Each kind of bad data refused with the name of what is wrong: the file,
// the line, the column, the value, what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "adrc/ident/data.hpp"
#include "adrc/ident/error.hpp"
#include "adrc/ident/identify.hpp"

namespace adrc::ident {
namespace {

std::string step_csv(int n) {
  std::string s = "t,u,y\n";
  for (int k = 0; k < n; ++k) s += std::to_string(0.1 * k) + "," + (k >= n / 4 ? "1" : "0") + "," + std::to_string(k) + "\n";
  return s;
}

struct Case {
  const char* name;
  std::string csv;
  DataColumns columns;
  const char* model;
  std::vector<std::string> expected;  // substrings of the message
};

std::string error_of(const Case& c) {
  try {
    const std::vector<Experiment> data = read_data_csv(c.csv, "bad.csv", c.columns);
    IdentifyOptions o;
    o.model = parse_model(c.model);
    (void)identify(data, o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(IdentBadData, EachCaseRefusedWithWhatIsWrong) {
  DataColumns named;
  named.input = "v";
  named.output = "y";
  std::string sine = "t,u,y\n";
  for (int k = 0; k < 200; ++k)
    sine += std::to_string(0.01 * k) + "," + std::to_string(0.2 + std::sin(0.3 * k)) + "," + std::to_string(k % 7) + "\n";
  std::string constant = "t,u,y\n";
  for (int k = 0; k < 50; ++k) constant += std::to_string(0.1 * k) + ",2.5," + std::to_string(k % 3) + "\n";
  const std::vector<Case> cases = {
      {"NaN field", "t,u,y\n0,0,0\n0.1,1,nan\n0.2,1,1\n", {}, "fopdt",
       {"bad.csv: line 3, column \"y\"", "expected a finite number", "\"nan\""}},
      {"non-numeric field", "t,u,y\n0,0,0\n0.1,abc,1\n", {}, "fopdt",
       {"bad.csv: line 3, column \"u\"", "expected a number", "\"abc\""}},
      {"trailing characters", "t,u,y\n0,0,0\n0.1,1,2x\n", {}, "fopdt", {"line 3, column \"y\"", "\"2x\""}},
      {"empty field", "t,u,y\n0,0,0\n0.1,,2\n", {}, "fopdt", {"line 3, column \"u\"", "expected a number"}},
      {"time not increasing", "t,u,y\n0,0,0\n0.2,1,1\n0.2,1,2\n", {}, "fopdt",
       {"line 4, column \"t\"", "time 0.2 is not after 0.2 (line 3)", "expected increasing time"}},
      {"time going back", "# comment\nt,u,y\n0,0,0\n0.2,1,1\n0.1,1,2\n", {}, "fopdt",
       {"line 5, column \"t\"", "not after 0.2"}},
      {"missing named column", "t,v,w\n0,0,0\n", named, "fopdt",
       {"line 1: missing column \"y\" (--output)", "the columns are: t, v, w"}},
      {"missing time", "time,u,y\n0,0,0\n", {}, "fopdt", {"missing column \"t\" (--time)"}},
      {"ambiguous columns", "t,u1,u2,y\n0,0,0,0\n", {}, "fopdt", {"cannot tell", "--input and --output"}},
      {"wrong field count", "t,u,y\n0,0,0\n0.1,1\n", {}, "fopdt", {"line 3: 2 fields, expected 3"}},
      {"no rows", "t,u,y\n", {}, "fopdt", {"bad.csv: no data"}},
      {"constant input", constant, {}, "fopdt",
       {"bad.csv: column \"u\" (lines 2..51)", "the input is constant (2.5)", "does not excite"}},
      {"rank-deficient input", sine, {}, "fopdt", {"column \"u\"", "rank-deficient for P1D", "rank 3 < 4"}},
      {"too few samples", step_csv(4), {}, "fopdt",
       {"too few samples: 4 estimation samples for 4 parameters of P1D"}},
      {"unknown model", step_csv(40), {}, "P3D", {"--model \"P3D\"", "expected one of"}},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c);
    for (const std::string& part : c.expected)
      EXPECT_NE(message.find(part), std::string::npos) << c.name << ": \"" << part << "\" not in: " << message;
  }
}

TEST(IdentBadData, ValidationSpecsRefused) {
  for (const auto& [spec, part] : std::vector<std::pair<std::string, std::string>>{
           {"time:2..1", "expected A < B"}, {"time:1", "expected time:A..B"}, {"time:a..2", "\"a\": expected a finite number"},
           {"experiment", "expected experiment:K"}, {"sample:3", "expected experiment:K"}}) {
    try {
      (void)parse_validation(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
  const std::vector<Experiment> data = read_data_csv(step_csv(40), "one.csv", {});
  IdentifyOptions o;
  o.model = parse_model("fopdt");
  o.validation = parse_validation("experiment:1");
  try {
    (void)identify(data, o);
    ADD_FAILURE() << "an unknown experiment accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no such experiment; the experiments are 0 = one.csv"), std::string::npos)
        << e.what();
  }
}

TEST(IdentBadData, ExperimentColumnSplitsAndOrdersRows) {
  const std::vector<Experiment> data =
      read_data_csv("t,u,y,experiment\n0,0,1,b\n0,0,2,a\n1,1,3,b\n1,1,4,a\n", "two.csv", {});
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(data[0].name, "two.csv[b]");
  EXPECT_EQ(data[1].name, "two.csv[a]");
  EXPECT_EQ(data[1].y, (std::vector<double>{2, 4}));
  EXPECT_EQ(data[1].line, (std::vector<int>{3, 5}));
}

}  // namespace
}  // namespace adrc::ident

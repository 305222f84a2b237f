// The constraint grammar of adrc pareto --subject-to / --where
// (studies/constraints.hpp): parsing good and bad expressions (every error
// names the token, its 1-based position and what was expected), checking
// against a table, the evaluation forms and the signed violation. Values are
// exact (no tolerance) except where stated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "adrc/studies/constraints.hpp"

namespace {

using namespace adrc::studies;
using ::testing::HasSubstr;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A sweep-like table: two rows.
ResultTable table() {
  ResultTable t;
  for (const char* name : {"point", "compensator.Gamma[diag(1,10)].value[1][1]", "case", "disturbance", "status", "Ms",
                           "iae[1]", "a b, c"}) {
    const std::string n = name;
    t.add_column(n, n == "case" || n == "disturbance" || n == "status" ? Column::Kind::text : Column::Kind::number);
  }
  const double ms[] = {1.5, kNaN};
  for (std::size_t r = 0; r < 2; ++r) {
    t.add_row();
    t.set(r, 0, static_cast<double>(r));
    t.set(r, 1, 10.0 * static_cast<double>(r));
    t.set(r, 2, std::string(r == 0 ? "diag(1,10)" : "conventional"));
    t.set(r, 3, std::string(r == 0 ? "sin" : "pulse"));
    t.set(r, 4, std::string("ok"));
    t.set(r, 5, ms[r]);
    t.set(r, 6, 0.25);
    t.set(r, 7, -1.0);
  }
  return t;
}

// The message of the TableError expr throws when parsed and checked against table().
std::string error_of(const std::string& expr) {
  try {
    Constraints c = parse_constraints(expr, "--subject-to");
    check_columns(c, table());
  } catch (const TableError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Constraints, ParsesOperandsAndOperators) {
  const Constraints c = parse_constraints("disk_margin >= 0.5, Ms<=2,max_abs_u < 1e-3 , x > -inf, 3 == y, z != +4",
                                          "--subject-to");
  ASSERT_EQ(c.items.size(), 6u);
  EXPECT_EQ(c.items[0].lhs.kind, Operand::Kind::word);
  EXPECT_EQ(c.items[0].lhs.text, "disk_margin");
  EXPECT_EQ(c.items[0].op, CompareOp::ge);
  EXPECT_EQ(c.items[0].rhs.kind, Operand::Kind::number);
  EXPECT_EQ(c.items[0].rhs.number, 0.5);
  EXPECT_EQ(c.items[0].source, "disk_margin >= 0.5");
  EXPECT_EQ(c.items[1].op, CompareOp::le);
  EXPECT_EQ(c.items[1].source, "Ms<=2");
  EXPECT_EQ(c.items[1].lhs.position, 21u);
  EXPECT_EQ(c.items[2].op, CompareOp::lt);
  EXPECT_EQ(c.items[2].rhs.number, 1e-3);
  EXPECT_EQ(c.items[3].op, CompareOp::gt);
  EXPECT_EQ(c.items[3].rhs.number, -kInf);
  EXPECT_EQ(c.items[4].op, CompareOp::eq);
  EXPECT_EQ(c.items[4].lhs.number, 3.0);
  EXPECT_EQ(c.items[5].op, CompareOp::ne);
  EXPECT_EQ(c.items[5].rhs.number, 4.0);
  EXPECT_EQ(parse_constraints("Ms <= inf", "w").items[0].rhs.number, kInf);
  EXPECT_EQ(parse_constraints("Ms <= -2.5e+2", "w").items[0].rhs.number, -250.0);
}

TEST(Constraints, ParsesKeyPathsAndQuotedNames) {
  const Constraints c = parse_constraints(
      "compensator.Gamma[diag(1,10)].value[1][1] <= 50, iae[1] < 0.3, \"a b, c\" < 0, "
      "x.Gamma[\"[1,20]\"].v[0] > 1, case == \"diag(1,10)\", disturbance == sin",
      "--where");
  ASSERT_EQ(c.items.size(), 6u);
  EXPECT_EQ(c.items[0].lhs.text, "compensator.Gamma[diag(1,10)].value[1][1]");
  EXPECT_EQ(c.items[1].lhs.text, "iae[1]");
  EXPECT_EQ(c.items[2].lhs.text, "a b, c");
  EXPECT_TRUE(c.items[2].lhs.quoted);
  EXPECT_EQ(c.items[3].lhs.text, "x.Gamma[\"[1,20]\"].v[0]");  // a scenario path's quoting kept
  EXPECT_EQ(c.items[4].rhs.text, "diag(1,10)");
  EXPECT_EQ(c.items[5].rhs.text, "sin");
  EXPECT_EQ(parse_constraints("\"say \\\"hi\\\"\" == x", "w").items[0].lhs.text, "say \"hi\"");
}

TEST(Constraints, SyntaxErrorsNameTokenPositionAndExpectation) {
  const auto parse_error = [](const std::string& expr) {
    try {
      parse_constraints(expr, "--subject-to");
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(parse_error("Ms <== 2"), "--subject-to \"Ms <== 2\": unexpected \"=\" at 6, expected a number or a column");
  EXPECT_EQ(parse_error("Ms <= 2,"), "--subject-to \"Ms <= 2,\": unexpected end at 9, expected a number or a column");
  EXPECT_EQ(parse_error(""), "--subject-to \"\": empty at 1, expected a comparison such as \"Ms <= 2\"");
  EXPECT_EQ(parse_error("  "), "--subject-to \"  \": empty at 3, expected a comparison such as \"Ms <= 2\"");
  EXPECT_THAT(parse_error("Ms 2"), HasSubstr("unexpected \"2\" at 4, expected one of <= >= < > == !="));
  EXPECT_THAT(parse_error("Ms = 2"), HasSubstr("unexpected \"=\" at 4, expected one of"));
  EXPECT_THAT(parse_error("Ms <= 2 3"), HasSubstr("unexpected \"3\" at 9, expected \",\" or the end"));
  EXPECT_THAT(parse_error("Ms <= 2x"), HasSubstr("unexpected \"2x\" at 7, expected a number or a column"));
  EXPECT_THAT(parse_error("Ms <= --2"), HasSubstr("unexpected \"--2\" at 7"));
  EXPECT_THAT(parse_error("Ms <= 0x10"), HasSubstr("unexpected \"0x10\" at 7"));
  EXPECT_EQ(parse_error("Ms <= nan"), "(no error)");  // a word: unknown once checked (below)
  EXPECT_THAT(parse_error("iae[1 <= 2"), HasSubstr("unclosed \"[\" at 4, expected \"]\""));
  EXPECT_THAT(parse_error("Ms <= \"2"), HasSubstr("unclosed quote at 7"));
  EXPECT_THAT(parse_error("case == diag(1,10)"), HasSubstr("unexpected \"(\" at 13, expected \",\" or the end"));
  EXPECT_THAT(parse_error("Ms <= 2; Mt <= 2"), HasSubstr("unexpected \";\" at 8"));
  EXPECT_THAT(parse_error("<= 2"), HasSubstr("unexpected \"<\" at 1, expected a number or a column"));
}

TEST(Constraints, CheckedAgainstATable) {
  Constraints c = parse_constraints("ms <= 2, case == \"diag(1,10)\", disturbance != pulse, \"a b, c\" < 0", "--where");
  check_columns(c, table());
  EXPECT_EQ(c.items[0].lhs.kind, Operand::Kind::column);
  EXPECT_EQ(c.items[0].lhs.text, "Ms");  // case-insensitive match, the table's spelling
  EXPECT_EQ(c.items[1].rhs.kind, Operand::Kind::text);
  EXPECT_EQ(c.items[2].rhs.kind, Operand::Kind::text);
  EXPECT_EQ(c.items[3].lhs.kind, Operand::Kind::column);
  // Next to a text column, a word is a text unless it names a text column.
  Constraints text = parse_constraints("disturbance == Ms, disturbance != case", "--where");
  check_columns(text, table());
  EXPECT_EQ(text.items[0].rhs.kind, Operand::Kind::text);
  EXPECT_EQ(text.items[1].rhs.kind, Operand::Kind::column);
  EXPECT_TRUE(satisfied(c, table(), 0));
  EXPECT_EQ(first_failing(c, table(), 1), 0u);  // Ms is NaN in row 1
}

TEST(Constraints, CheckErrorsNameTokenAndPosition) {
  EXPECT_THAT(error_of("Ms <= 2, foo >= 1"),
              HasSubstr("--subject-to \"Ms <= 2, foo >= 1\": unknown column \"foo\" at 10; the numeric columns are: "
                        "point, compensator.Gamma[diag(1,10)].value[1][1], Ms, iae[1], a b, c"));
  EXPECT_THAT(error_of("case < Ms"), HasSubstr("\"case\" is a text at 1, expected a number or a numeric column with <"));
  EXPECT_THAT(error_of("case < x"), HasSubstr("unknown column \"x\" at 8; the text columns are: case, disturbance, status"));
  EXPECT_THAT(error_of("case == 3"), HasSubstr("\"3\" is a number at 9, expected a text to compare with the text "
                                               "column \"case\""));
  EXPECT_THAT(error_of("Ms == sin"), HasSubstr("unknown column \"sin\" at 7; the numeric columns are"));
  EXPECT_THAT(error_of("Ms <= nan"), HasSubstr("unknown column \"nan\" at 7"));
}

TEST(Constraints, ComparisonsWithNaNAreFalse) {
  const std::map<std::string, double> v = {{"x", kNaN}, {"y", 1.0}};
  const Lookup lookup = [&](const std::string& n) { return Value{false, v.at(n), {}}; };
  for (const char* e : {"x <= 1", "x >= 1", "x < 1", "x > 1", "x == 1", "x != 1", "x != x", "y != x"}) {
    const Constraints c = parse_constraints(e, "w");
    EXPECT_FALSE(satisfied(c, lookup)) << e;
    EXPECT_EQ(violation(c.items[0], lookup), kInf) << e;
  }
}

TEST(Constraints, SignedViolation) {
  const std::map<std::string, double> v = {{"Ms", 1.5}, {"dm", 0.4}, {"u", kInf}};
  const Lookup lookup = [&](const std::string& n) { return Value{false, v.at(n), {}}; };
  const auto g = [&](const char* e) { return violation(parse_constraints(e, "w").items[0], lookup); };
  const auto h = [&](const char* e) { return holds(parse_constraints(e, "w").items[0], lookup); };
  // Tolerance 1e-15 (one rounding of the difference).
  EXPECT_NEAR(g("Ms <= 2"), -0.5, 1e-15);
  EXPECT_NEAR(g("Ms <= 1"), 0.5, 1e-15);
  EXPECT_NEAR(g("dm >= 0.5"), 0.1, 1e-15);
  EXPECT_NEAR(g("0.5 <= dm"), 0.1, 1e-15);
  EXPECT_NEAR(g("Ms == 1"), 0.5, 1e-15);
  EXPECT_NEAR(g("Ms != 1"), -0.5, 1e-15);
  EXPECT_EQ(g("Ms < 1.5"), 0.0);  // fails by equality
  EXPECT_FALSE(h("Ms < 1.5"));
  EXPECT_TRUE(h("Ms <= 1.5"));
  EXPECT_EQ(g("u <= inf"), 0.0);  // inf - inf would be NaN
  EXPECT_TRUE(h("u <= inf"));
  EXPECT_EQ(g("u <= 10"), kInf);
  for (const char* e : {"Ms <= 2", "dm <= 1", "Ms != 1", "u > 0", "Ms == 1.5"}) {
    EXPECT_TRUE(h(e)) << e;
    EXPECT_LE(g(e), 0.0) << e;
  }
  for (const char* e : {"Ms >= 2", "dm > 1", "Ms == 1", "u < 0", "Ms != 1.5"}) {
    EXPECT_FALSE(h(e)) << e;
    EXPECT_GE(g(e), 0.0) << e;
  }
}

TEST(Constraints, TextsByLookup) {
  const Lookup lookup = [](const std::string& n) {
    return n == "disturbance" ? Value{true, 0, "sin"} : Value{false, 2.0, {}};
  };
  Constraints c = parse_constraints("disturbance == sin", "w");
  c.items[0].rhs.kind = Operand::Kind::text;  // what check_columns decides against a table
  EXPECT_TRUE(satisfied(c, lookup));
  EXPECT_EQ(violation(c.items[0], lookup), 0.0);
  c.items[0].op = CompareOp::ne;
  EXPECT_FALSE(satisfied(c, lookup));
  EXPECT_EQ(violation(c.items[0], lookup), 1.0);
}

TEST(Constraints, LookupColumn) {
  const ResultTable t = table();
  EXPECT_EQ(lookup_column(t, "Ms")->name, "Ms");
  EXPECT_EQ(lookup_column(t, "MS")->name, "Ms");
  EXPECT_EQ(lookup_column(t, "IAE[1]")->name, "iae[1]");
  EXPECT_EQ(lookup_column(t, "nope"), nullptr);
  ResultTable two;
  two.add_column("ms", Column::Kind::number);
  two.add_column("Ms", Column::Kind::number);
  EXPECT_EQ(lookup_column(two, "ms")->name, "ms");  // exact first
  EXPECT_EQ(lookup_column(two, "MS"), nullptr);     // ambiguous
}

}  // namespace

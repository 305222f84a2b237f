// Constraints and filters over the rows of a result table: what `adrc pareto
// --subject-to` and `--where` read (docs/pareto.md), and what an optimizer
// can use as inequality constraints g(x) <= 0 (violation below).
//
// Grammar (a comma-separated list; every comparison must hold):
//
//   list       = comparison { "," comparison }
//   comparison = operand op operand          op = "<=" | ">=" | "<" | ">" | "==" | "!="
//   operand    = number | name | quoted
//   number     = [+-] digits [. digits] [e [+-] digits] | [+-] "inf"   (std::from_chars; "nan" is not one)
//   name       = (letter | "_") { letter | digit | "_" | "." | "-" | "[" ... "]" }
//                inside [ ] anything but "[" and "]" (so iae[1] and
//                compensator.Gamma[diag(1,10)].value[1][1]); a "..." inside [ ]
//                or after "." is taken whole (scenario paths' quoting)
//   quoted     = '"' { any but " and \ | "\" any } '"'   a column name with spaces
//                or commas, or a text (below)
//
// A name or quoted operand is a column (matched case-sensitively, then
// case-insensitively when that is unique). Otherwise, compared with == or !=
// to a text column, it is a text: `disturbance == sin`, `case == "diag(1,10)"`.
// Numbers compare with numbers (a numeric column or a literal), texts with
// texts (== and != only). A comparison involving NaN (a missing number) is
// false, != included.
//
// Errors are TableErrors: `<where> "<expr>": <what> at <position>` with the
// 1-based character position of the offending token and what was expected,
// e.g. `--subject-to "Ms <== 2": unexpected "=" at 6, expected a number or a column`.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct Operand {
  // word: a name or quoted string not yet checked against a table (check_columns
  // makes it a column or a text).
  enum class Kind { number, word, column, text };
  Kind kind = Kind::number;
  double number = 0;    // kind == number
  std::string text;     // the name as written (quotes removed); kind == column: the table's name
  std::size_t position = 0;  // 1-based, in the expression
  bool quoted = false;
};

enum class CompareOp { le, ge, lt, gt, eq, ne };

struct Comparison {
  Operand lhs;
  CompareOp op = CompareOp::le;
  Operand rhs;
  std::string source;  // the comparison's text, e.g. "Ms <= 2"
};

struct Constraints {
  std::string expr;   // as given
  std::string where;  // for messages: "--subject-to"
  std::vector<Comparison> items;
  bool empty() const { return items.empty(); }
};

// Parses expr (an empty or blank expr is a TableError: it must hold a comparison).
Constraints parse_constraints(std::string_view expr, const std::string& where);

// "<=", ">=", ...
const char* op_text(CompareOp op);

// The column a name denotes: exact, else the unique case-insensitive match;
// nullptr if none (or several differ only in case).
const Column* lookup_column(const ResultTable& t, std::string_view name);
// "a, b, c": the names of t's columns of that kind.
std::string column_list(const ResultTable& t, Column::Kind kind);

// Resolves every word operand against t (a column, or a text compared with a
// text column) and checks the kinds: a TableError naming the token and its
// position for an unknown column (listing the numeric columns, or the text
// ones when compared with a text), a text with <, <=, >, >=, or a number
// compared with a text.
void check_columns(Constraints& c, const ResultTable& t);

// The value of a column in one row, for the evaluation forms below.
struct Value {
  bool is_text = false;
  double number = 0;
  std::string_view text;
};
using Lookup = std::function<Value(const std::string& column)>;

// How far a comparison is from holding: <= 0 when it holds, > 0 when not (in
// the operands' units), +inf when an operand is NaN.
//   a <= b, a < b: a - b     a >= b, a > b: b - a
//   a == b: |a - b|          a != b: -|a - b|   (texts: 0 holds, 1 does not)
// A strict comparison or != that fails by equality has violation 0.
double violation(const Comparison& c, const Lookup& value);
bool holds(const Comparison& c, const Lookup& value);

// The cells of one row of t (a column name as check_columns leaves it; a
// TableError for a name not in t).
Lookup row_lookup(const ResultTable& t, std::size_t row);

// Every comparison holds (operands of kind column looked up; a word one is
// taken as a column name, so check_columns is optional for a Lookup).
bool satisfied(const Constraints& c, const Lookup& value);
// The index of the first comparison that fails in a row, or c.items.size().
// c must have been checked against t (check_columns).
std::size_t first_failing(const Constraints& c, const ResultTable& t, std::size_t row);
bool satisfied(const Constraints& c, const ResultTable& t, std::size_t row);

}  // namespace adrc::studies

#include "adrc/studies/constraints.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <charconv>
#include <system_error>
#include <limits>

namespace adrc::studies {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'; }
bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// A recursive-descent reader of the grammar in constraints.hpp.
class Parser {
 public:
  Parser(std::string_view expr, const std::string& where) : s_(expr), where_(where) {}

  Constraints parse() {
    Constraints c{std::string(s_), where_, {}};
    skip_space();
    if (i_ == s_.size()) fail("empty", "expected a comparison such as \"Ms <= 2\"");
    while (true) {
      c.items.push_back(comparison());
      skip_space();
      if (i_ == s_.size()) return c;
      if (s_[i_] != ',') fail(unexpected(), "expected \",\" or the end");
      ++i_;
    }
  }

 private:
  std::string_view s_;
  const std::string& where_;
  std::size_t i_ = 0;

  [[noreturn]] void fail(const std::string& what, const std::string& expected) const {
    throw TableError(fmt::format("{} \"{}\": {} at {}, {}", where_, s_, what, i_ + 1, expected));
  }
  // The token at i_, for messages: a run of name characters, a quoted string, or one character.
  std::string unexpected() const {
    if (i_ == s_.size()) return "unexpected end";
    std::size_t j = i_;
    while (j < s_.size() && (is_name_char(s_[j]) || s_[j] == '+')) ++j;
    if (j == i_) j = i_ + 1;
    return "unexpected \"" + std::string(s_.substr(i_, j - i_)) + "\"";
  }
  void skip_space() {
    while (i_ < s_.size() && is_space(s_[i_])) ++i_;
  }

  Comparison comparison() {
    skip_space();
    const std::size_t start = i_;
    Comparison c;
    c.lhs = operand();
    skip_space();
    c.op = op();
    skip_space();
    c.rhs = operand();
    c.source = std::string(s_.substr(start, i_ - start));
    return c;
  }

  CompareOp op() {
    const std::string_view two = s_.substr(i_, 2);
    for (const auto& [text, o] : {std::pair{"<=", CompareOp::le}, {">=", CompareOp::ge}, {"==", CompareOp::eq},
                                  {"!=", CompareOp::ne}}) {
      if (two == text) {
        i_ += 2;
        return o;
      }
    }
    if (i_ < s_.size() && (s_[i_] == '<' || s_[i_] == '>')) return s_[i_++] == '<' ? CompareOp::lt : CompareOp::gt;
    fail(unexpected(), i_ < s_.size() && s_[i_] == '=' ? "expected one of <= >= < > == != (== for equality)"
                                                       : "expected one of <= >= < > == !=");
  }

  Operand operand() {
    Operand o;
    o.position = i_ + 1;
    if (i_ == s_.size()) fail("unexpected end", "expected a number or a column");
    const char c = s_[i_];
    if (c == '"') {
      o.kind = Operand::Kind::word;
      o.quoted = true;
      o.text = quoted();
      return o;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-' || is_letter(c)) {
      if (number(o.number)) return o;
      if (is_letter(c)) {
        o.kind = Operand::Kind::word;
        o.text = name();
        return o;
      }
    }
    fail(unexpected(), "expected a number or a column");
  }

  // A number ending at a boundary (not followed by a name character); i_ moves past it.
  bool number(double& v) {
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) return false;
    const char* begin = s_.data() + j;
    const auto r = std::from_chars(begin, s_.data() + s_.size(), v);  // no hex, no locale
    if (r.ec != std::errc() || std::isnan(v)) return false;
    const std::size_t end = static_cast<std::size_t>(r.ptr - s_.data());
    if (end < s_.size() && (is_name_char(s_[end]) || s_[end] == '[' || s_[end] == '"')) return false;
    if (s_[i_] == '-') v = -v;
    i_ = end;
    return true;
  }

  // A "..." string at i_ with \ escaping the next character; i_ moves past it.
  std::string quoted() {
    const std::size_t open = i_;
    std::string out;
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '"') {
        ++i_;
        return out;
      }
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;
      out += s_[i_];
    }
    i_ = open;
    fail("unclosed quote", "expected a closing \"");
  }

  // A column name: name characters, [ ... ] selectors, "..." parts kept verbatim (quotes included).
  std::string name() {
    const std::size_t start = i_;
    std::size_t open = 0;  // where the innermost unclosed "[" is
    int depth = 0;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '"' && (depth > 0 || (i_ > start && s_[i_ - 1] == '.'))) {
        quoted();  // skips it, checking that it is closed
        continue;
      }
      if (c == '[') {
        if (depth > 0) fail("unexpected \"[\"", "expected \"]\" (a [ inside a selector must be quoted)");
        open = i_;
        ++depth;
      } else if (c == ']') {
        if (depth == 0) break;
        --depth;
      } else if (depth == 0 && !is_name_char(c)) {
        break;
      }
      ++i_;
    }
    if (depth > 0) {
      i_ = open;
      fail("unclosed \"[\"", "expected \"]\"");
    }
    return std::string(s_.substr(start, i_ - start));
  }
};

std::string message(const Constraints& c, const Operand& o, const std::string& what) {
  return fmt::format("{} \"{}\": {} at {}", c.where, c.expr, what, o.position);
}

bool text_column(const ResultTable& t, const Operand& o) {
  if (o.kind == Operand::Kind::column) return t.find(o.text)->kind == Column::Kind::text;
  if (o.kind != Operand::Kind::word) return false;
  const Column* col = lookup_column(t, o.text);
  return col && col->kind == Column::Kind::text;
}

// A word becomes a text when compared by == or != with a text column (unless
// it names another text column), else a column.
void resolve(const Constraints& c, const Comparison& cmp, Operand& o, const Operand& other, const ResultTable& t) {
  if (o.kind != Operand::Kind::word) return;
  const Column* col = lookup_column(t, o.text);
  const bool texts = text_column(t, other);
  if (texts && (cmp.op == CompareOp::eq || cmp.op == CompareOp::ne) && !(col && col->kind == Column::Kind::text)) {
    o.kind = Operand::Kind::text;
    return;
  }
  if (!col)
    throw TableError(message(c, o, "unknown column \"" + o.text + "\"") + "; the " + (texts ? "text" : "numeric") +
                     " columns are: " + column_list(t, texts ? Column::Kind::text : Column::Kind::number));
  o.kind = Operand::Kind::column;
  o.text = col->name;
}

Value value_of(const Operand& o, const Lookup& lookup) {
  switch (o.kind) {
    case Operand::Kind::number: return Value{false, o.number, {}};
    case Operand::Kind::text: return Value{true, 0, o.text};
    default: return lookup(o.text);
  }
}

}  // namespace

Constraints parse_constraints(std::string_view expr, const std::string& where) {
  return Parser(expr, where).parse();
}

const char* op_text(CompareOp op) {
  switch (op) {
    case CompareOp::le: return "<=";
    case CompareOp::ge: return ">=";
    case CompareOp::lt: return "<";
    case CompareOp::gt: return ">";
    case CompareOp::eq: return "==";
    case CompareOp::ne: return "!=";
  }
  return "?";
}

const Column* lookup_column(const ResultTable& t, std::string_view name) {
  if (const Column* c = t.find(name)) return c;
  const Column* found = nullptr;
  for (const Column& c : t.all()) {
    if (!iequal(c.name, name)) continue;
    if (found) return nullptr;  // ambiguous
    found = &c;
  }
  return found;
}

std::string column_list(const ResultTable& t, Column::Kind kind) {
  std::string list;
  for (const Column& c : t.all())
    if (c.kind == kind) list += (list.empty() ? "" : ", ") + c.name;
  return list.empty() ? "(none)" : list;
}

void check_columns(Constraints& c, const ResultTable& t) {
  for (Comparison& cmp : c.items) {
    resolve(c, cmp, cmp.lhs, cmp.rhs, t);
    resolve(c, cmp, cmp.rhs, cmp.lhs, t);
    const bool equality = cmp.op == CompareOp::eq || cmp.op == CompareOp::ne;
    const auto is_text = [&](const Operand& o) { return o.kind == Operand::Kind::text || text_column(t, o); };
    const bool lt = is_text(cmp.lhs), rt = is_text(cmp.rhs);
    const Operand& bad = lt ? cmp.lhs : cmp.rhs;
    if ((lt || rt) && !equality)
      throw TableError(message(c, bad, "\"" + bad.text + "\" is a text") + ", expected a number or a numeric "
                       "column with " + op_text(cmp.op) + " (texts compare with == and != only)");
    if (lt != rt) {
      const Operand& num = lt ? cmp.rhs : cmp.lhs;
      throw TableError(message(c, num, "\"" + (num.kind == Operand::Kind::number ? fmt::format("{}", num.number)
                                                                                  : num.text) +
                                           "\" is a number") +
                       ", expected a text to compare with the text column \"" + bad.text + "\"");
    }
  }
}

double violation(const Comparison& c, const Lookup& lookup) {
  const Value a = value_of(c.lhs, lookup), b = value_of(c.rhs, lookup);
  if (a.is_text || b.is_text) return holds(c, lookup) ? 0 : 1;
  if (std::isnan(a.number) || std::isnan(b.number)) return kInf;
  const double x = a.number, y = b.number;
  if (x == y) return 0;  // also inf == inf, where x - y is NaN
  switch (c.op) {
    case CompareOp::le:
    case CompareOp::lt: return x - y;
    case CompareOp::ge:
    case CompareOp::gt: return y - x;
    case CompareOp::eq: return std::abs(x - y);
    case CompareOp::ne: return -std::abs(x - y);
  }
  return kInf;
}

bool holds(const Comparison& c, const Lookup& lookup) {
  const Value a = value_of(c.lhs, lookup), b = value_of(c.rhs, lookup);
  if (a.is_text || b.is_text) {
    const bool same = a.is_text && b.is_text && a.text == b.text;
    return c.op == CompareOp::eq ? same : c.op == CompareOp::ne && a.is_text && b.is_text && !same;
  }
  const double x = a.number, y = b.number;
  if (std::isnan(x) || std::isnan(y)) return false;
  switch (c.op) {
    case CompareOp::le: return x <= y;
    case CompareOp::ge: return x >= y;
    case CompareOp::lt: return x < y;
    case CompareOp::gt: return x > y;
    case CompareOp::eq: return x == y;
    case CompareOp::ne: return x != y;
  }
  return false;
}

bool satisfied(const Constraints& c, const Lookup& lookup) {
  for (const Comparison& cmp : c.items)
    if (!holds(cmp, lookup)) return false;
  return true;
}

Lookup row_lookup(const ResultTable& t, std::size_t row) {
  return [&t, row](const std::string& name) {
    const Column& col = t.at(name);
    return col.kind == Column::Kind::text ? Value{true, 0, col.texts.at(row)} : Value{false, col.numbers.at(row), {}};
  };
}

std::size_t first_failing(const Constraints& c, const ResultTable& t, std::size_t row) {
  const Lookup cell = row_lookup(t, row);
  for (std::size_t k = 0; k < c.items.size(); ++k)
    if (!holds(c.items[k], cell)) return k;
  return c.items.size();
}

bool satisfied(const Constraints& c, const ResultTable& t, std::size_t row) {
  return first_failing(c, t, row) == c.items.size();
}

}  // namespace adrc::studies

// Internal: the TOML reader shared by the scenario's sections. Every error
// is formatted as
//   <source>: <key path>: <what was expected>, got <value> (line N)
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "adrc/design/types.hpp"
#include "adrc/scenario/option_names.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario::detail {

using design::ComplexVector;
using design::Matrix;
using design::Vector;
using Keys = std::initializer_list<std::string_view>;

inline std::string number_text(double v) { return fmt::format("{}", v); }

inline const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    case toml::node_type::array: return "array";
    case toml::node_type::table: return "table";
    default: return "value";
  }
}

// Compact text of a TOML value, elided beyond ~100 characters.
inline std::string render(const toml::node& n) {
  constexpr std::size_t kMax = 100;
  std::string s;
  if (const auto* str = n.as_string()) {
    s = "\"" + str->get() + "\"";
  } else if (const auto* i = n.as_integer()) {
    s = std::to_string(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    s = number_text(f->get());
  } else if (const auto* b = n.as_boolean()) {
    s = b->get() ? "true" : "false";
  } else if (const auto* a = n.as_array()) {
    s = "[";
    for (std::size_t k = 0; k < a->size() && s.size() < kMax; ++k) s += (k ? ", " : "") + render(*a->get(k));
    s += "]";
  } else if (const auto* t = n.as_table()) {
    s = "{";
    bool first = true;
    for (auto&& [key, value] : *t) {
      if (s.size() >= kMax) break;
      s += (first ? "" : ", ") + std::string(key.str());
      first = false;
      (void)value;
    }
    s += "}";
  } else {
    std::ostringstream o;
    n.visit([&o](auto&& v) { o << v; });
    s = o.str();
  }
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return s;
}

// "string \"abc\"", "array [1, 2]": the type and the value.
inline std::string describe(const toml::node& n) { return std::string(type_name(n)) + " " + render(n); }

inline std::string join(Keys keys) {
  std::string s;
  for (auto k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

inline std::string quoted_list(Keys keys) {
  std::string s;
  for (auto k : keys) s += (s.empty() ? "\"" : ", \"") + std::string(k) + "\"";
  return s;
}

inline std::string shape_text(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

// ------------------------------------------------------------------- reader

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& key, const toml::node* at, const std::string& what) const {
    std::string msg = source_ + ": " + key + ": " + what;
    if (at && at->source().begin.line > 0) msg += " (line " + std::to_string(at->source().begin.line) + ")";
    throw ScenarioError(msg);
  }

  // Every key of t must be one of known.
  void check_keys(const toml::table& t, const std::string& table_path, Keys known) const {
    for (auto&& [key, value] : t) {
      const std::string_view k = key.str();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      const std::string path = table_path.empty()
                                   ? (value.is_table() ? "[" + std::string(k) + "]" : std::string(k))
                                   : table_path + " " + std::string(k);
      fail(path, &value,
           std::string(table_path.empty() ? "unknown top-level key" : "unknown key") + " (= " + describe(value) +
               "); known keys: " + join(known));
    }
  }

  const toml::table& table(const toml::node& n, const std::string& path) const {
    if (const auto* t = n.as_table()) return *t;
    fail(path, &n, "expected a table, got " + describe(n));
  }

  const toml::node& required(const toml::table& t, std::string_view key, const std::string& table_path,
                             const std::string& expected) const {
    if (const toml::node* n = t.get(key)) return *n;
    fail(table_path + " " + std::string(key), &t, "missing required key, expected " + expected);
  }

  std::string string(const toml::node& n, const std::string& path) const {
    if (const auto* s = n.as_string()) return s->get();
    fail(path, &n, "expected a string, got " + describe(n));
  }

  template <typename E>
  E enumeration(const toml::node& n, const std::string& path,
                std::initializer_list<std::pair<std::string_view, E>> values) const {
    const std::string s = string(n, path);
    std::string names;
    for (const auto& [name, value] : values) {
      if (s == name) return value;
      names += (names.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    fail(path, &n, "expected one of " + names + ", got \"" + s + "\"");
  }
  // One of an option table's spellings (option_names.hpp).
  template <class E, std::size_t N>
  E enumeration(const toml::node& n, const std::string& path, const OptionName<E> (&table)[N]) const {
    const std::string s = string(n, path);
    if (const std::optional<E> v = parse_option(table, s)) return *v;
    fail(path, &n, "expected one of " + option_list(table) + ", got \"" + s + "\"");
  }

  // A number (integer or float). allow_inf: +-inf accepted (limits); nan never.
  double number(const toml::node& n, const std::string& path, bool allow_inf = false,
                const std::string& where = "") const {
    const std::string prefix = where.empty() ? "" : where + ": ";
    double v = 0;
    if (const auto* i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      v = f->get();
    } else {
      fail(path, &n, prefix + "expected a number, got " + describe(n));
    }
    if (std::isnan(v) || (std::isinf(v) && !allow_inf))
      fail(path, &n, prefix + (allow_inf ? "expected a number or +-inf, got " : "expected a finite number, got ") +
                         number_text(v));
    return v;
  }

  double positive(const toml::node& n, const std::string& path) const {
    const double v = number(n, path);
    if (!(v > 0)) fail(path, &n, "expected a number > 0, got " + number_text(v));
    return v;
  }

  // An array of rows of numbers: [[1, 2], [3, 4]].
  Matrix matrix(const toml::node& n, const std::string& path) const {
    const auto* rows = n.as_array();
    if (!rows)
      fail(path, &n, "expected a matrix (an array of rows of numbers, e.g. [[1, 0], [0, 1]]), got " + describe(n));
    if (rows->empty()) fail(path, &n, "expected a non-empty matrix (an array of rows of numbers), got []");
    if (!rows->get(0)->is_array()) {
      if (std::all_of(rows->begin(), rows->end(), [](const toml::node& e) { return e.is_number(); }))
        fail(path, &n, "expected a matrix (an array of rows), got the 1-D array " + render(n) +
                           "; write a row as [" + render(n) + "], a column as [[a], [b], ...]");
      fail(path, rows->get(0), "row 0: expected an array of numbers, got " + describe(*rows->get(0)));
    }
    const std::size_t cols = rows->get(0)->as_array()->size();
    Matrix M(static_cast<Eigen::Index>(rows->size()), static_cast<Eigen::Index>(cols));
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const std::string row = "row " + std::to_string(i);
      const toml::node& rn = *rows->get(i);
      const auto* r = rn.as_array();
      if (!r) fail(path, &rn, row + ": expected an array of numbers, got " + describe(rn));
      if (r->empty()) fail(path, &rn, row + ": expected a non-empty row of numbers, got []");
      if (r->size() != cols)
        fail(path, &rn, row + " has " + std::to_string(r->size()) + " entries, row 0 has " + std::to_string(cols) +
                            " (rows must have equal length), got " + render(rn));
      for (std::size_t j = 0; j < cols; ++j)
        M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            number(*r->get(j), path, false, row + ", column " + std::to_string(j));
    }
    return M;
  }

  // A 1-D array of numbers.
  Vector vector(const toml::node& n, const std::string& path, bool allow_inf = false) const {
    const auto* a = n.as_array();
    if (!a || a->empty()) fail(path, &n, "expected a non-empty array of numbers, e.g. [1, 2], got " + describe(n));
    Vector v(static_cast<Eigen::Index>(a->size()));
    for (std::size_t i = 0; i < a->size(); ++i)
      v(static_cast<Eigen::Index>(i)) = number(*a->get(i), path, allow_inf, "entry " + std::to_string(i));
    return v;
  }

  void require_shape(const Matrix& M, Eigen::Index rows, Eigen::Index cols, const std::string& path,
                     const toml::node& n, const std::string& meaning) const {
    if (M.rows() != rows || M.cols() != cols)
      fail(path, &n, "expected a " + shape_text(rows, cols) + " matrix (" + meaning + "), got " +
                         shape_text(M.rows(), M.cols()) + " " + render(n));
  }

 private:
  std::string source_;
};


// The plant's dimensions, which later sections are checked against.
struct Dims {
  Eigen::Index n = 0, m = 0, q = 0, r = 0;
};

struct Context {
  const Reader& in;
  Scenario& s;
  Dims dims;
  const toml::table* root = nullptr;  // the whole document ([sweep] checks its keys against it)
};

// toml::parse, its error as "<source>: invalid TOML at line L, column C: ...".
inline toml::table parse_document(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw ScenarioError(source + ": invalid TOML at line " + std::to_string(at.line) + ", column " +
                        std::to_string(at.column) + ": " + std::string(e.description()));
  }
}

// [plant] (plant_section.cpp): the design model, through the plant registry.
void parse_plant(Context& c, const toml::node& node);
// [simulation.plant] (plant_section.cpp): the true plant; t may be null.
sim::PlantSpec parse_true_plant(Context& c, const toml::table* t);
// A signal term's `channel` key: an integer in [0, channels), 0 if absent;
// the error reads "expected an integer <unit> in [0, k) (<owner> k <unit>s)".
unsigned term_channel(const Reader& in, const toml::table& t, const std::string& path, unsigned channels,
                      const char* owner, const char* unit);
// [simulation.reference] (reference_section.cpp): one reference per output.
std::vector<sim::ReferenceSignal> parse_tracking(Context& c, const toml::node& node);
// The keys of t (but skip) as parameters of info, each checked against its range.
void read_parameters(const Reader& in, const toml::table& t, const std::string& path, const sim::PlantInfo& info,
                     sim::ParameterValues& v, Keys skip);
// info.prepare(v), its error reported at path.
void prepare_parameters(const Reader& in, const toml::node* at, const std::string& path, const sim::PlantInfo& info,
                        sim::ParameterValues& v);

// [simulation] (simulation_section.cpp).
void parse_simulation(Context& c, const toml::node& node);
// [reference] (simulation_section.cpp): published values to compare against.
void parse_reference(Context& c, const toml::node& node);
// [sweep] (sweep_spec.cpp): validated (its ranges, and its keys against c.root), not stored.
void parse_sweep(Context& c, const toml::node& node);

}  // namespace adrc::scenario::detail

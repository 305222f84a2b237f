// Scenario paths (grammar: include/adrc/scenario/scenario_paths.hpp): an index of
// the document's nodes by canonical path, and set_numeric, which splices new
// number text into the source at each leaf's source region.
#include "adrc/scenario/scenario_paths.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "toml_paths.hpp"
#include "toml_reader.hpp"

namespace adrc::scenario {
namespace detail {
namespace {

constexpr std::size_t kListed = 40;  // an unknown path's message lists at most this many paths

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

bool bare_key_char(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string key_segment(std::string_view k) {
  return !k.empty() && std::all_of(k.begin(), k.end(), bare_key_char) ? std::string(k) : quoted(k);
}

std::string name_selector(std::string_view name) {
  const bool bare = !name.empty() && !all_digits(name) && name.find_first_of("[]\"\\") == std::string_view::npos;
  return "[" + (bare ? std::string(name) : quoted(name)) + "]";
}

// The selector of each entry of a: [name] for a table whose string `name` no
// other entry shares, else [i].
std::vector<std::string> selectors(const toml::array& a) {
  std::vector<const std::string*> names(a.size(), nullptr);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (const auto* t = a.get(i)->as_table())
      if (const auto* n = t->get_as<std::string>("name")) names[i] = &n->get();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool unique = names[i] && std::count_if(names.begin(), names.end(),
                                                  [&](const std::string* n) { return n && *n == *names[i]; }) == 1;
    out.push_back(unique ? name_selector(*names[i]) : "[" + std::to_string(i) + "]");
  }
  return out;
}

void walk(const toml::node& n, const std::string& path, std::vector<PathEntry>& out) {
  out.push_back({path, &n});
  if (const auto* t = n.as_table()) {
    for (auto&& [k, v] : *t) walk(v, path + "." + key_segment(k.str()), out);
  } else if (const auto* a = n.as_array()) {
    const std::vector<std::string> sel = selectors(*a);
    for (std::size_t i = 0; i < a->size(); ++i) walk(*a->get(i), path + sel[i], out);
  }
}

std::vector<std::string> numeric_of(const std::vector<PathEntry>& index, std::string_view prefix = {}) {
  std::vector<std::string> out;
  for (const PathEntry& e : index)
    if (e.node->is_number() && std::string_view(e.path).substr(0, prefix.size()) == prefix) out.push_back(e.path);
  return out;
}

std::vector<std::string> strings_of(const std::vector<PathEntry>& index) {
  std::vector<std::string> out;
  for (const PathEntry& e : index)
    if (e.node->is_string()) out.push_back(e.path);
  return out;
}

// A TOML basic string holding s.
std::string toml_string(std::string_view s) {
  std::string q = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20 || c == 0x7f) {
      q += fmt::format("\\u{:04X}", c);
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

// "a, b, c" with at most kListed entries, then "and N more".
std::string listing(const std::vector<std::string>& paths) {
  std::string s;
  for (std::size_t i = 0; i < paths.size() && i < kListed; ++i) s += (i ? ", " : "") + paths[i];
  if (paths.size() > kListed) s += ", and " + std::to_string(paths.size() - kListed) + " more";
  return s;
}

std::string unknown_path(std::string_view path, const std::vector<std::string>& numeric,
                         const std::string& kind = "numeric") {
  std::string msg = "unknown path \"" + std::string(path) + "\"; ";
  if (numeric.empty()) return msg + "the document has no " + kind + " values";
  if (numeric.size() < kListed) return msg + "the " + kind + " paths are: " + listing(numeric);
  const auto common = [&](const std::string& p) {
    return static_cast<std::size_t>(std::mismatch(p.begin(), p.end(), path.begin(), path.end()).first - p.begin());
  };
  std::size_t longest = 0;
  for (const std::string& p : numeric) longest = std::max(longest, common(p));
  if (longest == 0) return msg + "the " + std::to_string(numeric.size()) + " " + kind + " paths are: " + listing(numeric);
  std::vector<std::string> near;
  for (const std::string& p : numeric)
    if (common(p) == longest) near.push_back(p);
  return msg + std::to_string(near.size()) + " of the " + std::to_string(numeric.size()) +
         " " + kind + " paths start with \"" + std::string(path.substr(0, longest)) + "\": " + listing(near) +
         "; the other " + std::to_string(numeric.size() - near.size()) + " are not listed";
}

// Line and column (1-based, in code points, as toml++ counts) to a byte offset.
class Offsets {
 public:
  explicit Offsets(std::string_view text) : text_(text) {
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  std::size_t operator()(const toml::source_position& p) const {
    std::size_t i = starts_.at(p.line - 1);
    for (toml::source_index c = 1; c < p.column; ++c)
      for (++i; i < text_.size() && (static_cast<unsigned char>(text_[i]) & 0xC0) == 0x80; ++i) {
      }
    return i;
  }

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_{0};
};

// The TOML text of v at a leaf of the given type, and the value it reads back as.
struct Written {
  std::string text;
  bool integer;
  std::int64_t i = 0;
  double d = 0;
};

Written write(const toml::node& leaf, double v) {
  constexpr double kTwo63 = 9223372036854775808.0;
  if (leaf.is_integer() && v == std::trunc(v) && v >= -kTwo63 && v < kTwo63) {
    const auto i = static_cast<std::int64_t>(v);
    return {std::to_string(i), true, i, 0};
  }
  if (std::isnan(v)) return {std::signbit(v) ? "-nan" : "nan", false, 0, v};
#if defined(__EMSCRIPTEN__)  // emscripten 3.1.6's libc++ has no to_chars(double): fmt's, also shortest
  std::string s = fmt::format("{}", v);
#else
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip; "inf", "-inf"
  std::string s(buf, r.ptr);
#endif
  if (s.find_first_of(".ein") == std::string::npos) s += ".0";  // "2" would read as an integer
  return {s, false, 0, v};
}

bool reads_back(const toml::node& n, const Written& w) {
  if (w.integer) return n.is_integer() && n.as_integer()->get() == w.i;
  if (!n.is_floating_point()) return false;
  const double d = n.as_floating_point()->get();
  return std::isnan(w.d) ? std::isnan(d) : std::memcmp(&d, &w.d, sizeof d) == 0;
}

const toml::node* at(const std::vector<PathEntry>& index, const std::string& canon) {
  const auto it = std::find_if(index.begin(), index.end(), [&](const PathEntry& e) { return e.path == canon; });
  return it == index.end() ? nullptr : it->node;
}

const toml::node& numeric_node(const std::vector<PathEntry>& index, std::string_view path, const std::string& source) {
  std::string why;
  if (const toml::node* n = find_numeric(index, path, why)) return *n;
  throw ScenarioError(source + ": " + why);
}

}  // namespace

std::vector<PathEntry> path_index(const toml::table& root) {
  std::vector<PathEntry> out;
  for (auto&& [k, v] : root)
    if (k.str() != "sweep") walk(v, key_segment(k.str()), out);
  std::stable_sort(out.begin(), out.end(), [](const PathEntry& a, const PathEntry& b) {
    const auto& x = a.node->source().begin;
    const auto& y = b.node->source().begin;
    return std::tie(x.line, x.column) < std::tie(y.line, y.column);
  });
  return out;
}

std::optional<std::string> canonical_path(std::string_view p, std::string& why) {
  std::size_t i = 0;
  const auto fail = [&](const std::string& what) {
    why = "bad path \"" + std::string(p) + "\": " + what + " at position " + std::to_string(i) + " (0-based)";
    return std::nullopt;
  };
  // A quoted string at p[i] == '"'; false if unterminated.
  const auto read_quoted = [&](std::string& s) {
    for (++i; i < p.size() && p[i] != '"'; ++i) {
      if (p[i] == '\\' && ++i == p.size()) break;
      s += p[i];
    }
    return i < p.size() && p[i++] == '"';
  };
  std::string out;
  while (true) {
    std::string key;
    if (i < p.size() && p[i] == '"') {
      if (!read_quoted(key)) return fail("unterminated quoted key");
    } else {
      while (i < p.size() && bare_key_char(p[i])) key += p[i++];
      if (key.empty()) return fail("expected a key (letters, digits, _ and -, or a \"quoted\" key)");
    }
    out += (out.empty() ? "" : ".") + key_segment(key);
    while (i < p.size() && p[i] == '[') {
      ++i;
      std::string sel;
      if (i < p.size() && p[i] == '"') {
        if (!read_quoted(sel)) return fail("unterminated quoted name");
        if (i >= p.size() || p[i] != ']') return fail("expected ']' after the quoted name");
        out += name_selector(sel);
      } else {
        const std::size_t close = p.find(']', i);
        if (close == std::string_view::npos) return fail("expected ']'");
        sel = p.substr(i, close - i);
        if (sel.empty()) return fail("expected an index or a name in []");
        if (sel.find_first_of("[\"\\") != std::string::npos)
          return fail("a name with [ \" or \\ must be quoted, e.g. [\"[1,20]\"]");
        if (all_digits(sel)) {
          sel.erase(0, std::min(sel.find_first_not_of('0'), sel.size() - 1));
          out += "[" + sel + "]";
        } else {
          out += name_selector(sel);
        }
        i = close;
      }
      ++i;  // the ']'
    }
    if (i == p.size()) return out;
    if (p[i] != '.') return fail("expected '.' or '['");
    ++i;
  }
}

const toml::node* find_numeric(const std::vector<PathEntry>& index, std::string_view path, std::string& why) {
  const std::optional<std::string> canon = canonical_path(path, why);
  if (!canon) return nullptr;
  const toml::node* n = at(index, *canon);
  if (!n) {
    why = unknown_path(path, numeric_of(index));
    return nullptr;
  }
  if (n->is_number()) return n;
  why = "path \"" + std::string(path) + "\" names " + (n->is_array() ? "an " : "a ") + describe(*n) + ", not a number";
  if (n->is_table() || n->is_array()) {
    const std::vector<std::string> inner = numeric_of(index, *canon + (n->is_table() ? "." : "["));
    why += inner.empty() ? " (and holds none)" : "; its numeric paths are: " + listing(inner);
  }
  return nullptr;
}

}  // namespace detail

std::vector<std::string> numeric_paths(std::string_view toml_text, const std::string& source) {
  return detail::numeric_of(detail::path_index(detail::parse_document(toml_text, source)));
}

double numeric_value(std::string_view toml_text, const std::string& path, const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  const toml::node& n = detail::numeric_node(detail::path_index(root), path, source);
  return n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
}

std::string set_numeric(std::string_view toml_text, const std::vector<std::pair<std::string, double>>& assignments,
                        const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  const std::vector<detail::PathEntry> index = detail::path_index(root);
  const detail::Offsets offset(toml_text);
  struct Edit {
    std::size_t begin, end;
    const toml::node* leaf;
    detail::Written value;
  };
  std::vector<Edit> edits;
  for (const auto& [path, v] : assignments) {
    const toml::node& leaf = detail::numeric_node(index, path, source);
    for (const Edit& e : edits)
      if (e.leaf == &leaf) throw ScenarioError(source + ": path \"" + path + "\" is assigned twice");
    edits.push_back({offset(leaf.source().begin), offset(leaf.source().end), &leaf, detail::write(leaf, v)});
  }
  std::string out(toml_text);
  std::vector<std::size_t> order(edits.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return edits[a].begin > edits[b].begin; });
  for (std::size_t k : order) out.replace(edits[k].begin, edits[k].end - edits[k].begin, edits[k].value.text);

  // Guard against a misread source region: every leaf must read back as written.
  const toml::table check = detail::parse_document(out, source);
  const std::vector<detail::PathEntry> after = detail::path_index(check);
  for (std::size_t k = 0; k < edits.size(); ++k) {
    std::string why;
    const toml::node* n = detail::find_numeric(after, assignments[k].first, why);
    if (!n || !detail::reads_back(*n, edits[k].value))
      throw std::logic_error(source + ": set_numeric: \"" + assignments[k].first + "\" = " + edits[k].value.text +
                             " did not read back (" + why + ")");
  }
  return out;
}

std::string set_string(std::string_view toml_text, const std::string& path, const std::string& value,
                       const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  const std::vector<detail::PathEntry> index = detail::path_index(root);
  std::string why;
  const std::optional<std::string> canon = detail::canonical_path(path, why);
  if (!canon) throw ScenarioError(source + ": " + why);
  const toml::node* leaf = detail::at(index, *canon);
  if (!leaf) throw ScenarioError(source + ": " + detail::unknown_path(path, detail::strings_of(index), "string"));
  if (!leaf->is_string()) {
    const std::string what = detail::describe(*leaf);
    throw ScenarioError(source + ": path \"" + path + "\" names " + (std::strchr("aeiou", what[0]) ? "an " : "a ") +
                        what + ", not a string");
  }
  const detail::Offsets offset(toml_text);
  std::string out(toml_text);
  const std::size_t begin = offset(leaf->source().begin), end = offset(leaf->source().end);
  out.replace(begin, end - begin, detail::toml_string(value));
  // Guard against a misread source region: the leaf must read back as written.
  const toml::table check = detail::parse_document(out, source);
  const toml::node* n = detail::at(detail::path_index(check), *canon);
  if (!n || !n->is_string() || n->as_string()->get() != value)
    throw std::logic_error(source + ": set_string: \"" + path + "\" did not read back");
  return out;
}

}  // namespace adrc::scenario

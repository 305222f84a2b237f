// Internal: the nodes of a parsed scenario document by path (the grammar is in
// include/adrc/scenario/scenario_paths.hpp), shared by scenario_paths.cpp,
// sweep_spec.cpp and uncertainty_spec.cpp.
#pragma once

#include <toml++/toml.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace adrc::scenario::detail {

// One node of the document and its canonical path.
struct PathEntry {
  std::string path;
  const toml::node* node;
};

// Every table, array and value below root, in document order (by source
// position); the top-level `sweep` table is left out (a sweep does not vary itself).
std::vector<PathEntry> path_index(const toml::table& root);

// The canonical spelling of a path (a."b" -> a.b, x["n"] -> x[n]), or nullopt
// with why = "bad path \"...\": <what> at position k (0-based)".
std::optional<std::string> canonical_path(std::string_view path, std::string& why);

// The numeric leaf a path names, or nullptr with why: a syntax error, an
// unknown path (listing the paths that exist), or a table, array, string, ...
const toml::node* find_numeric(const std::vector<PathEntry>& index, std::string_view path, std::string& why);

// The first of items (each with a .key) whose key names no number of the
// document, or a number an earlier item names: its index and the message
// ("path \"k\" is <verb> twice: by <noun> j (\"...\") and <noun> k").
template <typename Item>
std::optional<std::pair<std::size_t, std::string>> key_problem(const std::vector<Item>& items,
                                                               const std::vector<PathEntry>& index,
                                                               const std::string& noun, const std::string& verb) {
  std::vector<const toml::node*> leaves;
  for (std::size_t k = 0; k < items.size(); ++k) {
    std::string why;
    const toml::node* n = find_numeric(index, items[k].key, why);
    if (!n) return std::pair{k, why};
    const auto j = static_cast<std::size_t>(std::find(leaves.begin(), leaves.end(), n) - leaves.begin());
    if (j < leaves.size())
      return std::pair{k, "path \"" + items[k].key + "\" is " + verb + " twice: by " + noun + " " + std::to_string(j) +
                              " (\"" + items[j].key + "\") and " + noun + " " + std::to_string(k)};
    leaves.push_back(n);
  }
  return std::nullopt;
}

}  // namespace adrc::scenario::detail

// Internal: the nodes of a parsed scenario document by path (the grammar is in
// include/adrc/io/scenario_paths.hpp), shared by scenario_paths.cpp and
// sweep_spec.cpp.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace adrc::io::detail {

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

}  // namespace adrc::io::detail

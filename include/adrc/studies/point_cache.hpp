// Resuming a study (`adrc sweep --cache DIR`, `adrc robust --cache DIR`):
// each finished point's rows are kept in a folder, keyed by a content hash of
// everything the rows depend on: the point's resolved scenario text (the
// file with the point's numbers set), the options that shape the rows (the
// Gamma case, the disturbance case, analysis and simulation on or off), the
// base scenario's text when the controller is fixed (adrc robust designs it
// from there), and adrc's version. A re-run after a crash, or a run that
// shares points with an earlier one, reads those rows instead of computing
// them: the table is the same, byte for byte, as a run without the cache.
//
// The key is a name-based UUID (RFC 4122 version 5: SHA-1 of the content,
// Boost.Uuid's name_generator_sha1). Entries are <DIR>/<first 2 hex>/<key>.json,
// written atomically (scenario/text_file.hpp); an entry that cannot be read, or
// whose columns are not the run's, is computed again and replaced.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

class PointCache {
 public:
  // Creates dir (and its parents) if needed; an scenario::ScenarioError naming it otherwise.
  explicit PointCache(std::string dir);

  std::string key(std::string_view content) const;

  // The rows stored under key, if they have exactly the columns of `columns`
  // (names and kinds) and `rows` rows; false otherwise (nothing is thrown).
  bool load(const std::string& key, const ResultTable& columns, std::size_t rows, ResultTable& out) const;
  void store(const std::string& key, const ResultTable& rows) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string path(const std::string& key) const;
  std::string dir_;
};

}  // namespace adrc::studies

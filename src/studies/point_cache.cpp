#include "adrc/studies/point_cache.hpp"

#include <boost/uuid/name_generator_sha1.hpp>
#include <boost/uuid/uuid_io.hpp>

#include <filesystem>
#include <system_error>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"

namespace adrc::studies {
namespace {

// The namespace of the name-based UUIDs: itself the version-5 UUID of
// "adrc point cache" in the URL namespace, fixed here.
const boost::uuids::uuid& cache_namespace() {
  static const boost::uuids::uuid ns = boost::uuids::name_generator_sha1(boost::uuids::ns::url())("adrc point cache");
  return ns;
}

}  // namespace

PointCache::PointCache(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw scenario::ScenarioError("--cache \"" + dir_ + "\": cannot create the folder" +
                            (ec ? ": " + ec.message() : std::string(": it is not a folder")));
}

std::string PointCache::key(std::string_view content) const {
  return boost::uuids::to_string(
      boost::uuids::name_generator_sha1(cache_namespace())(content.data(), content.size()));
}

std::string PointCache::path(const std::string& key) const { return dir_ + "/" + key.substr(0, 2) + "/" + key + ".json"; }

bool PointCache::load(const std::string& key, const ResultTable& columns, std::size_t rows, ResultTable& out) const {
  const std::string p = path(key);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return false;
  try {
    ResultTable t = read_table(scenario::read_text_file(p, "cache entry"), p);
    if (t.rows() != rows || t.columns() != columns.columns()) return false;
    for (std::size_t c = 0; c < t.columns(); ++c) {
      const Column &a = t.column(c), &b = columns.column(c);
      if (a.name != b.name || a.kind != b.kind) return false;
    }
    out = std::move(t);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void PointCache::store(const std::string& key, const ResultTable& rows) const {
  const std::string p = path(key);
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(p).parent_path(), ec);
  scenario::write_text_file(p, to_json(rows).dump() + "\n");
}

}  // namespace adrc::studies

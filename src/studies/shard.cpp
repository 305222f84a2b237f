#include "adrc/studies/shard.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <system_error>

namespace adrc::studies {
namespace {

bool whole_size(std::string_view s, std::size_t& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

struct Range {
  std::size_t table = 0, first = 0, last = 0;
  bool known = false;  // from meta, or from a non-empty point column
};

Range range_of(const ResultTable& t, std::size_t i, const std::string& source) {
  Range r;
  r.table = i;
  const auto& m = t.meta;
  if (m.is_object() && m.contains("first") && m.contains("last") && m["first"].is_number_unsigned() &&
      m["last"].is_number_unsigned()) {
    r.first = m["first"].get<std::size_t>();
    r.last = m["last"].get<std::size_t>();
    r.known = true;
    return r;
  }
  // a sweep's "point", or a Monte Carlo's "sample" (robust.hpp)
  const Column* p = t.columns() ? &t.column(0) : nullptr;
  if (!p || (p->name != "point" && p->name != "sample") || p->kind != Column::Kind::number)
    throw TableError(source + ": no \"point\" or \"sample\" column first: not a table of adrc sweep or adrc robust");
  if (t.rows() == 0) return r;
  double lo = p->numbers.front(), hi = p->numbers.front();
  for (double v : p->numbers) {
    if (!(v >= 0) || v != std::floor(v)) throw TableError(source + ": a point index " + number_text(v) + " is not one");
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  r.first = static_cast<std::size_t>(lo);
  r.last = static_cast<std::size_t>(hi) + 1;
  r.known = true;
  return r;
}

std::string points_text(std::size_t a, std::size_t b) {
  return b == a + 1 ? "point " + std::to_string(a) : "points [" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

}  // namespace

Shard parse_shard(std::string_view s) {
  const std::string where = "--shard \"" + std::string(s) + "\": ";
  const std::size_t slash = s.find('/');
  if (slash == std::string_view::npos) throw TableError(where + "expected K/N (shard K of N, K from 0), found no '/'");
  Shard sh;
  if (!whole_size(s.substr(0, slash), sh.index))
    throw TableError(where + "K \"" + std::string(s.substr(0, slash)) + "\" is not a whole number");
  if (!whole_size(s.substr(slash + 1), sh.count))
    throw TableError(where + "N \"" + std::string(s.substr(slash + 1)) + "\" is not a whole number");
  if (sh.count == 0) throw TableError(where + "N = 0, expected N >= 1");
  if (sh.count > kMaxShards)
    throw TableError(where + "N = " + std::to_string(sh.count) + ", expected N <= " + std::to_string(kMaxShards));
  if (sh.index >= sh.count)
    throw TableError(where + "K = " + std::to_string(sh.index) + ", expected 0 <= K < N = " + std::to_string(sh.count));
  return sh;
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t points, const Shard& s) {
  // floor(k P / N) = q k + floor(r k / N) with P = q N + r; r k < N^2 <= 2^64 (parse_shard caps N)
  const std::size_t q = points / s.count, r = points % s.count;
  const auto at = [&](std::size_t k) { return q * k + r * k / s.count; };
  return {at(s.index), at(s.index + 1)};
}

ResultTable merge_tables(const std::vector<ResultTable>& tables, const std::vector<std::string>& sources,
                         std::size_t points) {
  if (tables.empty()) throw TableError("merge: no tables");
  const auto src = [&](std::size_t i) { return i < sources.size() ? sources[i] : "table " + std::to_string(i + 1); };
  // the same sweep: columns, and the meta but for the range. The base is a
  // table with rows: an empty one read from CSV has every column as numbers.
  std::size_t base = 0;
  while (base + 1 < tables.size() && tables[base].rows() == 0) ++base;
  nlohmann::ordered_json common = tables[0].meta;
  for (const char* k : {"first", "last"}) common.erase(k);
  for (std::size_t i = 1; i < tables.size(); ++i) {
    const ResultTable& a = tables[i == base ? 0 : base];
    std::string why;
    if (a.columns() != tables[i].columns()) {
      why = std::to_string(a.columns()) + " and " + std::to_string(tables[i].columns()) + " columns";
    } else {
      for (std::size_t c = 0; c < a.columns() && why.empty(); ++c) {
        const Column &x = a.column(c), &y = tables[i].column(c);
        if (x.name != y.name)
          why = "column " + std::to_string(c + 1) + " is \"" + x.name + "\" in one and \"" + y.name + "\" in the other";
        else if (x.kind != y.kind && a.rows() && tables[i].rows())
          why = "column \"" + x.name + "\" holds numbers in one and text in the other";
      }
    }
    if (!why.empty())
      throw TableError(src(i) + " and " + src(i == base ? 0 : base) + " are not shards of one sweep: " + why);
    nlohmann::ordered_json m = tables[i].meta;
    for (const char* k : {"first", "last"}) m.erase(k);
    if (m != common) {
      std::string key = "meta";
      for (auto it = common.begin(); it != common.end(); ++it)
        if (!m.contains(it.key()) || m[it.key()] != it.value()) {
          key = "\"" + it.key() + "\"";
          break;
        }
      throw TableError(src(i) + " and " + src(0) + " are not shards of one sweep: their " + key + " differs");
    }
  }
  if (common.contains("points") && common["points"].is_number_unsigned()) {
    const std::size_t p = common["points"].get<std::size_t>();
    if (points && points != p)
      throw TableError("merge: --points " + std::to_string(points) + ", but the tables are of a sweep of " +
                       std::to_string(p) + " points");
    points = p;
  }
  std::vector<Range> ranges;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const Range r = range_of(tables[i], i, src(i));
    if (r.known && r.last > r.first) ranges.push_back(r);
  }
  std::stable_sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.first < b.first; });
  std::size_t next = 0;
  const Range* prev = nullptr;
  for (const Range& r : ranges) {
    if (r.first > next)
      throw TableError("merge: " + points_text(next, r.first) + " are in no table (" +
                       (prev ? src(prev->table) + " ends at " + std::to_string(next) + ", " : "") + src(r.table) +
                       " starts at " + std::to_string(r.first) + ")");
    if (r.first < next)
      throw TableError("merge: " + points_text(r.first, std::min(next, r.last)) + " are in two tables: " +
                       src(prev->table) + " and " + src(r.table));
    next = r.last;
    prev = &r;
  }
  if (points && next != points)
    throw TableError("merge: " + points_text(next, points) + " of the " + std::to_string(points) +
                     " are in no table");
  ResultTable out = tables[base].select({});
  out.meta = tables[0].meta;
  for (const Range& r : ranges) out.append(tables[r.table]);
  out.meta.erase("shards");  // the whole run's table
  if (out.meta.contains("first")) out.meta["first"] = 0;
  if (out.meta.contains("last")) out.meta["last"] = next;
  return out;
}

}  // namespace adrc::studies

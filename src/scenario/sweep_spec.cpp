// Sweep specifications (include/adrc/scenario/sweep_spec.hpp): the CLI's KEY=SPEC
// and the scenario's [sweep] table share range_values, so both spellings give
// the same values and the same errors; only the prefix saying where the spec
// came from differs.
#include "adrc/scenario/sweep_spec.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "adrc/scenario/scenario.hpp"
#include "from_chars.hpp"
#include "toml_paths.hpp"
#include "toml_reader.hpp"

namespace adrc::scenario {
namespace {

using detail::number_text;

const std::string kLimit = std::to_string(kMaxSweepPoints);

// A problem with a spec, without the prefix saying where the spec came from.
struct SpecError {
  std::string what;
};
[[noreturn]] void bad(std::string what) { throw SpecError{std::move(what)}; }

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (std::size_t at = 0;; ++at) {
    const std::size_t next = s.find(sep, at);
    out.push_back(s.substr(at, next == std::string_view::npos ? std::string_view::npos : next - at));
    if (next == std::string_view::npos) return out;
    at = next;
  }
}

// The whole token as a double (a leading + allowed, never nan); `what` names it.
double number(std::string_view token, const std::string& what) {
  std::string_view s = trim(token);
  const std::string quoted = what + " \"" + std::string(token) + "\"";
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  double v = 0;
  const auto r = detail::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size() || r.ec == std::errc::invalid_argument) bad(quoted + ": expected a number");
  if (r.ec == std::errc::result_out_of_range) bad(quoted + ": out of the range of a double");
  if (std::isnan(v)) bad(quoted + ": expected a number, got nan");
  return v;
}

std::uint64_t count(std::string_view token) {
  const std::string_view s = trim(token);
  std::uint64_t n = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    bad("N \"" + std::string(token) + "\": expected an integer N >= 1");
  return n;
}

// N values from lo to hi, linear or logarithmic, ends exact (sweep_spec.hpp).
std::vector<double> range_values(double lo, double hi, std::uint64_t n, bool log) {
  const std::string ends = "LO = " + number_text(lo) + ", HI = " + number_text(hi);
  if (!std::isfinite(lo) || !std::isfinite(hi)) bad("a range needs finite ends, got " + ends);
  if (n == 0) bad("empty range: N = 0, expected N >= 1");
  if (n > kMaxSweepPoints) bad("N = " + std::to_string(n) + ", more than the limit of " + kLimit + " values");
  if (n == 1 && lo != hi)
    bad("N = 1 with " + ends + ": one value needs LO == HI (or write it as a list, " + number_text(lo) + ")");
  if (log && !((lo > 0 && hi > 0) || (lo < 0 && hi < 0)))
    bad("log range through zero: " + ends + ", expected LO and HI both > 0 or both < 0");
  const long double a = log ? std::log10(std::fabs(static_cast<long double>(lo))) : lo;
  const long double b = log ? std::log10(std::fabs(static_cast<long double>(hi))) : hi;
  const long double sign = lo < 0 ? -1 : 1;
  std::vector<double> v(n);
  for (std::uint64_t k = 1; k + 1 < n; ++k) {
    const long double x = a + (b - a) * static_cast<long double>(k) / static_cast<long double>(n - 1);
    v[k] = static_cast<double>(log ? sign * std::pow(10.0L, x) : x);
  }
  v.front() = lo;
  v.back() = hi;
  return v;
}

std::string range_text(double lo, double hi, std::uint64_t n, bool log) {
  return fmt::format("{}..{}:{}{}", lo, hi, n, log ? ":log" : "");
}

std::vector<double> spec_values(std::string_view spec) {
  if (spec.empty()) bad("empty SPEC, expected LO..HI:N, LO..HI:N:log or a list v1,v2,...");
  const std::size_t dots = spec.find("..");
  if (dots == std::string_view::npos) {
    std::vector<double> v;
    for (std::string_view token : split(spec, ','))
      v.push_back(number(token, "list entry " + std::to_string(v.size())));
    return v;
  }
  const std::vector<std::string_view> parts = split(spec.substr(dots + 2), ':');
  if (parts.size() < 2 || parts.size() > 3)
    bad("range \"" + std::string(spec) + "\": expected LO..HI:N or LO..HI:N:log");
  if (parts.size() == 3 && trim(parts[2]) != "log")
    bad("\"" + std::string(parts[2]) + "\" after N: expected log (LO..HI:N:log)");
  const double lo = number(spec.substr(0, dots), "LO");
  const double hi = number(parts[0], "HI");
  return range_values(lo, hi, count(parts[1]), parts.size() == 3);
}

// [sweep] of root, its errors at the line of the offending key.
SweepSpec read_sweep(const detail::Reader& in, const toml::node& node, const toml::table& root) {
  using detail::describe;
  const std::string path = "[sweep]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"combine", "vary"});
  SweepSpec spec;
  if (const toml::node* c = t.get("combine"))
    spec.combine = in.enumeration<SweepSpec::Combine>(
        *c, "[sweep] combine", {{"product", SweepSpec::Combine::product}, {"zip", SweepSpec::Combine::zip}});
  const std::string expected = "an array of tables [[sweep.vary]], each with key and one of values, linspace, logspace";
  const toml::node& vary = in.required(t, "vary", path, expected);
  const auto* list = vary.as_array();
  if (!list || list->empty() || !list->is_array_of_tables())
    in.fail("[sweep] vary", &vary, "expected " + expected + " (at least one), got " + describe(vary));
  std::vector<const toml::node*> keys;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table& e = *list->get(i)->as_table();
    const std::string item = "[[sweep.vary]][" + std::to_string(i) + "]";
    in.check_keys(e, item, {"key", "values", "linspace", "logspace"});
    const toml::node& key = in.required(e, "key", item, "the numeric path to vary, e.g. \"lq.R[0][0]\"");
    SweepAxis axis;
    axis.key = in.string(key, item + " key");
    std::string given;
    for (const char* k : {"values", "linspace", "logspace"})
      if (e.contains(k)) given += (given.empty() ? "" : " and ") + std::string(k);
    if (given.empty() || given.find(" and ") != std::string::npos)
      in.fail(item, &e, "expected exactly one of values, linspace, logspace, got " + (given.empty() ? "none" : given));
    if (const toml::node* v = e.get("values")) {
      const design::Vector values = in.vector(*v, item + " values", true);
      axis.values.assign(values.begin(), values.end());
      axis.spec = fmt::format("{}", fmt::join(axis.values, ","));
    } else {
      const bool log = e.contains("logspace");
      const std::string rp = item + (log ? " logspace" : " linspace");
      const toml::node& r = *e.get(log ? "logspace" : "linspace");
      const auto* a = r.as_array();
      if (!a || a->size() != 3) in.fail(rp, &r, "expected [lo, hi, n], got " + describe(r));
      const double lo = in.number(*a->get(0), rp, false, "lo");
      const double hi = in.number(*a->get(1), rp, false, "hi");
      const auto* n = a->get(2)->as_integer();
      if (!n || n->get() < 0) in.fail(rp, a->get(2), "n: expected an integer N >= 1, got " + describe(*a->get(2)));
      try {
        axis.values = range_values(lo, hi, static_cast<std::uint64_t>(n->get()), log);
      } catch (const SpecError& err) {
        in.fail(rp, &r, err.what);
      }
      axis.spec = range_text(lo, hi, static_cast<std::uint64_t>(n->get()), log);
    }
    spec.axes.push_back(std::move(axis));
    keys.push_back(&key);
  }
  if (const auto problem = detail::key_problem(spec.axes, detail::path_index(root), "axis", "varied"))
    in.fail("[[sweep.vary]][" + std::to_string(problem->first) + "] key", keys[problem->first], problem->second);
  try {
    point_count(spec);
  } catch (const ScenarioError& err) {
    in.fail(path, &t, err.what());
  }
  return spec;
}

SweepPoint point_at(const SweepSpec& spec, std::size_t i) {
  SweepPoint p(spec.axes.size());
  for (std::size_t k = spec.axes.size(); k-- > 0;) {
    const std::vector<double>& v = spec.axes[k].values;
    std::size_t j = i;
    if (spec.combine == SweepSpec::Combine::product) {
      j = i % v.size();
      i /= v.size();
    }
    p[k] = {spec.axes[k].key, v[j]};
  }
  return p;
}

}  // namespace

namespace detail {

void parse_sweep(Context& c, const toml::node& node) { read_sweep(c.in, node, *c.root); }

}  // namespace detail

SweepAxis parse_vary(std::string_view key_equals_spec) {
  try {
    const std::size_t eq = key_equals_spec.rfind('=');
    if (eq == std::string_view::npos) bad("expected KEY=SPEC (e.g. lq.R[0][0]=1..1000:4:log), found no '='");
    SweepAxis axis;
    axis.key = std::string(key_equals_spec.substr(0, eq));
    axis.spec = std::string(trim(key_equals_spec.substr(eq + 1)));
    std::string why;
    if (!detail::canonical_path(axis.key, why)) bad(why);
    axis.values = spec_values(axis.spec);
    return axis;
  } catch (const SpecError& e) {
    throw ScenarioError("--vary \"" + std::string(key_equals_spec) + "\": " + e.what);
  }
}

SweepSpec parse_sweep_table(std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  const toml::node* node = root.get("sweep");
  if (!node) return {};
  const detail::Reader in(source);
  return read_sweep(in, *node, root);
}

void check_keys(const SweepSpec& spec, std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  if (const auto problem = detail::key_problem(spec.axes, detail::path_index(root), "axis", "varied"))
    throw ScenarioError(source + ": " + problem->second);
}

std::size_t point_count(const SweepSpec& spec) {
  std::string lengths;
  for (const SweepAxis& a : spec.axes) {
    if (a.values.empty()) throw ScenarioError("sweep axis \"" + a.key + "\" has no values");
    lengths += (lengths.empty() ? "" : ", ") + std::to_string(a.values.size()) + " (" + a.key + ")";
  }
  if (spec.axes.empty()) return 1;
  std::size_t n = spec.axes[0].values.size();
  if (spec.combine == SweepSpec::Combine::zip) {
    for (const SweepAxis& a : spec.axes)
      if (a.values.size() != n) throw ScenarioError("a zipped sweep needs axes of equal length, got " + lengths);
  } else {
    for (std::size_t k = 1; k < spec.axes.size(); ++k) {
      const std::size_t len = spec.axes[k].values.size();
      if (n > kMaxSweepPoints / len)
        n = kMaxSweepPoints + 1;  // no overflow; reported below
      else
        n *= len;
    }
  }
  if (n > kMaxSweepPoints)
    throw ScenarioError("a sweep of more than the limit of " + kLimit + " points, from the axes' lengths " + lengths);
  return n;
}

SweepPoint sweep_point(const SweepSpec& spec, std::size_t i) {
  const std::size_t n = point_count(spec);
  if (i >= n) throw std::out_of_range("sweep_point: point " + std::to_string(i) + " of " + std::to_string(n));
  return point_at(spec, i);
}

std::vector<SweepPoint> expand(const SweepSpec& spec) {
  const std::size_t n = point_count(spec);
  std::vector<SweepPoint> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(point_at(spec, i));
  return out;
}

}  // namespace adrc::scenario

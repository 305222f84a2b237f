// The [uncertainty] table (include/adrc/scenario/uncertainty_spec.hpp). The parser
// reads the TOML types; validate holds every other rule and serves both the
// parser (its errors at the offending node's line) and check_uncertainty (a
// spec built in code: the same messages, without lines).
#include "adrc/scenario/uncertainty_spec.hpp"

#include <boost/math/distributions/normal.hpp>

#include <cfloat>
#include <cmath>
#include <optional>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "toml_paths.hpp"
#include "toml_reader.hpp"

namespace adrc::scenario {
namespace {

using detail::describe;
using detail::number_text;

const char* const kKinds[] = {"uniform", "relative", "normal", "loguniform", "values"};  // the variant's order
const std::string kKindList = "uniform, relative, normal, loguniform, values";
const std::string kSamplesWhat = "an integer number of samples 1 <= N <= " + std::to_string(kMaxSweepPoints);
const std::string kSamples = "expected " + kSamplesWhat;

std::string item(std::size_t i) { return "[[uncertainty.parameter]][" + std::to_string(i) + "]"; }
std::string item(std::size_t i, const std::string& key) { return item(i) + " (" + key + ")"; }

// A broken rule of a distribution: the field it is about ("" the distribution
// itself; "std", "max" of a normal) and what was expected.
struct Problem {
  std::string field, what;
};

std::string ends(const char* a, double x, const char* b, double y) {
  return std::string(a) + " = " + number_text(x) + ", " + b + " = " + number_text(y);
}

// The rules of each distribution (uncertainty_spec.hpp); nominal is the file's number at the key.
std::optional<Problem> problem(const Distribution& dist, double nominal) {
  if (const auto* u = std::get_if<Uniform>(&dist)) {
    if (!(u->lo < u->hi) || !std::isfinite(u->hi - u->lo))
      return Problem{"", "expected lo < hi, hi - lo finite, got " + ends("lo", u->lo, "hi", u->hi)};
  } else if (const auto* r = std::get_if<Relative>(&dist)) {
    if (!(r->r > 0 && r->r < 1))
      return Problem{"", "expected a half width 0 < r < 1 (relative to the nominal, so the sign is kept), got " +
                             number_text(r->r)};
    if (!std::isfinite(nominal) || nominal == 0)
      return Problem{"", "the file's value there is " + number_text(nominal) +
                             ": a relative spread needs a finite nonzero nominal (give uniform = [lo, hi])"};
  } else if (const auto* g = std::get_if<Normal>(&dist)) {
    if (!std::isfinite(g->mean)) return Problem{"mean", "expected a finite mean, got " + number_text(g->mean)};
    if (!std::isfinite(g->std) || !(g->std > 0))
      return Problem{"std", "expected a finite std > 0, got " + number_text(g->std)};
    if (std::isnan(g->min) || std::isnan(g->max) || !(g->min < g->max))
      return Problem{std::isfinite(g->max) ? "max" : "min",
                     "expected min < max, got " + ends("min", g->min, "max", g->max)};
    const double mass = normal_mass(*g);
    if (!(mass >= DBL_MIN))
      return Problem{"", fmt::format("expected [min, max] within about 37.5 std of the mean (a mass of at least "
                                     "{:.3g}, the smallest normal double), got {}: {:.4g} to {:.4g} std from "
                                     "mean = {}, mass {:.3g}",
                                     DBL_MIN, ends("min", g->min, "max", g->max), (g->min - g->mean) / g->std,
                                     (g->max - g->mean) / g->std, g->mean, mass)};
  } else if (const auto* l = std::get_if<LogUniform>(&dist)) {
    if (!std::isfinite(l->lo) || !std::isfinite(l->hi) || !(l->lo > 0 && l->lo < l->hi))
      return Problem{"", "expected finite 0 < lo < hi (a log scale), got " + ends("lo", l->lo, "hi", l->hi)};
  } else {
    const auto& v = std::get<Discrete>(dist).values;
    if (v.empty()) return Problem{"", "expected a non-empty list of values"};
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]))
        return Problem{"", "entry " + std::to_string(k) + ": expected a finite number, got " + number_text(v[k])};
  }
  return std::nullopt;
}

// The nodes of a parsed table, for the lines of its errors (all null for a spec built in code).
struct Nodes {
  const toml::node* samples = nullptr;
  const toml::node* parameters = nullptr;
  std::vector<const toml::node*> keys, kinds;  // per parameter
  const toml::node* key(std::size_t i) const { return i < keys.size() ? keys[i] : nullptr; }
  const toml::node* field(std::size_t i, const std::string& name) const {
    if (i >= kinds.size()) return nullptr;
    const toml::table* t = kinds[i]->as_table();
    return name.empty() || !t ? kinds[i] : t->get(name);
  }
};

// Every rule but the TOML types, against the document root.
void validate(const detail::Reader& in, const UncertaintySpec& spec, const toml::table& root, const Nodes& at) {
  if (spec.samples < 1 || spec.samples > kMaxSweepPoints)
    in.fail("[uncertainty] samples", at.samples, kSamples + ", got " + std::to_string(spec.samples));
  const std::size_t d = spec.parameters.size();
  if (d == 0) in.fail("[uncertainty] parameter", at.parameters, "expected at least one [[uncertainty.parameter]]");
  if (spec.method == UncertaintySpec::Method::sobol && d > kMaxSobolDimension)
    in.fail("[uncertainty] parameter", at.parameters,
            "method \"sobol\" takes at most " + std::to_string(kMaxSobolDimension) + " parameters, got " +
                std::to_string(d));
  const std::vector<detail::PathEntry> index = detail::path_index(root);
  if (const auto p = detail::key_problem(spec.parameters, index, "parameter", "sampled"))
    in.fail(item(p->first) + " key", at.key(p->first), p->second);
  for (std::size_t i = 0; i < d; ++i) {
    const UncertainParameter& param = spec.parameters[i];
    std::string why;
    const std::string canon = detail::canonical_path(param.key, why).value_or("");
    if (canon == "uncertainty" || canon.rfind("uncertainty.", 0) == 0 || canon.rfind("uncertainty[", 0) == 0)
      in.fail(item(i) + " key", at.key(i),
              "path \"" + param.key + "\" is a number of the [uncertainty] table itself, not of the scenario");
    const toml::node& leaf = *detail::find_numeric(index, param.key, why);
    const double nominal =
        leaf.is_integer() ? static_cast<double>(leaf.as_integer()->get()) : leaf.as_floating_point()->get();
    if (const auto p = problem(param.distribution, nominal))
      in.fail(item(i, param.key) + " " + kind_name(param.distribution) + (p->field.empty() ? "" : " " + p->field),
              at.field(i, p->field), p->what);
  }
}

// [lo, hi] of uniform or loguniform.
std::pair<double, double> interval(const detail::Reader& in, const toml::node& n, const std::string& path) {
  const auto* a = n.as_array();
  if (!a || a->size() != 2) in.fail(path, &n, "expected [lo, hi], got " + describe(n));
  return {in.number(*a->get(0), path, false, "lo"), in.number(*a->get(1), path, false, "hi")};
}

Normal normal(const detail::Reader& in, const toml::node& n, const std::string& path) {
  const toml::table& t = in.table(n, path);
  in.check_keys(t, path, {"mean", "std", "min", "max"});
  Normal g;
  g.mean = in.number(in.required(t, "mean", path, "a finite number"), path + " mean");
  g.std = in.number(in.required(t, "std", path, "a finite number > 0"), path + " std");
  if (const toml::node* lo = t.get("min")) g.min = in.number(*lo, path + " min");
  if (const toml::node* hi = t.get("max")) g.max = in.number(*hi, path + " max");
  return g;
}

Distribution distribution(const detail::Reader& in, const char* kind, const toml::node& n, const std::string& path) {
  const std::string_view k = kind;
  if (k == "uniform") {
    const auto [lo, hi] = interval(in, n, path);
    return Uniform{lo, hi};
  }
  if (k == "relative") return Relative{in.number(n, path)};
  if (k == "normal") return normal(in, n, path);
  if (k == "loguniform") {
    const auto [lo, hi] = interval(in, n, path);
    return LogUniform{lo, hi};
  }
  const design::Vector v = in.vector(n, path);
  return Discrete{{v.begin(), v.end()}};
}

// [uncertainty] of root, its errors at the line of the offending key.
UncertaintySpec read_uncertainty(const detail::Reader& in, const toml::node& node, const toml::table& root) {
  const std::string path = "[uncertainty]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"samples", "method", "seed", "parameter"});
  UncertaintySpec spec;
  Nodes at;
  at.samples = &in.required(t, "samples", path, kSamplesWhat);
  const auto* n = at.samples->as_integer();
  if (!n || n->get() < 1 || static_cast<std::uint64_t>(n->get()) > kMaxSweepPoints)
    in.fail(path + " samples", at.samples, kSamples + ", got " + describe(*at.samples));
  spec.samples = static_cast<std::size_t>(n->get());
  if (const toml::node* m = t.get("method"))
    spec.method = in.enumeration(*m, path + " method", kSamplingMethods);
  if (const toml::node* s = t.get("seed")) {
    const auto* i = s->as_integer();
    if (!i || i->get() < 0) in.fail(path + " seed", s, "expected an integer >= 0, got " + describe(*s));
    spec.seed = static_cast<std::uint64_t>(i->get());
  }
  const std::string expected = "an array of tables [[uncertainty.parameter]], each with key and one of " + kKindList;
  at.parameters = &in.required(t, "parameter", path, expected);
  const auto* list = at.parameters->as_array();
  if (!list || list->empty() || !list->is_array_of_tables())
    in.fail(path + " parameter", at.parameters,
            "expected " + expected + " (at least one), got " + describe(*at.parameters));
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table& e = *list->get(i)->as_table();
    in.check_keys(e, item(i), {"key", "uniform", "relative", "normal", "loguniform", "values"});
    const toml::node& key = in.required(e, "key", item(i), "the numeric path to sample, e.g. \"plant.parameters.b\"");
    UncertainParameter param;
    param.key = in.string(key, item(i) + " key");
    std::string given;
    const char* kind = nullptr;
    for (const char* k : kKinds)
      if (e.contains(k)) {
        given += (given.empty() ? "" : " and ") + std::string(k);
        kind = k;
      }
    if (given.empty() || given.find(" and ") != std::string::npos)
      in.fail(item(i, param.key), &e,
              "expected exactly one of " + kKindList + ", got " + (given.empty() ? "none" : given));
    const toml::node& dist = *e.get(kind);
    param.distribution = distribution(in, kind, dist, item(i, param.key) + " " + kind);
    spec.parameters.push_back(std::move(param));
    at.keys.push_back(&key);
    at.kinds.push_back(&dist);
  }
  validate(in, spec, root, at);
  return spec;
}

}  // namespace

double normal_mass(const Normal& d) {
  const boost::math::normal z;
  const double a = (d.min - d.mean) / d.std, b = (d.max - d.mean) / d.std;
  if (a >= 0) return cdf(complement(z, a)) - cdf(complement(z, b));
  return cdf(z, b) - cdf(z, a);
}

const char* kind_name(const Distribution& d) { return kKinds[d.index()]; }

namespace detail {

// [uncertainty] (parse_scenario's kSections): validated, not stored.
void parse_uncertainty(Context& c, const toml::node& node) { read_uncertainty(c.in, node, *c.root); }

}  // namespace detail

UncertaintySpec parse_uncertainty_table(std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parse_document(toml_text, source);
  const toml::node* node = root.get("uncertainty");
  if (!node) return {};
  return read_uncertainty(detail::Reader(source), *node, root);
}

void check_uncertainty(const UncertaintySpec& spec, std::string_view toml_text, const std::string& source) {
  validate(detail::Reader(source), spec, detail::parse_document(toml_text, source), {});
}

}  // namespace adrc::scenario

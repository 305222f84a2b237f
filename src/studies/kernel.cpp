#include "adrc/studies/kernel.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "adrc/scenario/scenario.hpp"
#include "adrc/studies/points.hpp"

namespace adrc::studies {
namespace {

using Type = StudyParameter::Type;

std::string_view expected(Type t) {
  switch (t) {
    case Type::count: return "an integer >= 1";
    case Type::integer: return "an integer >= 0";
    case Type::text: return "a text";
    case Type::texts: return "a list of texts";
  }
  return "";
}

// An integer >= low (JSON keeps a non-negative integer signed or unsigned).
bool integer_from(const nlohmann::json& v, std::uint64_t low) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() >= low;
  return v.is_number_integer() && v.get<std::int64_t>() >= 0 && static_cast<std::uint64_t>(v.get<std::int64_t>()) >= low;
}

bool of_type(const nlohmann::json& v, Type t) {
  switch (t) {
    case Type::count: return integer_from(v, 1);
    case Type::integer: return integer_from(v, 0);
    case Type::text: return v.is_string();
    case Type::texts: return v.is_array() && std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_string(); });
  }
  return false;
}

}  // namespace

bool StudyArgs::given(std::string_view name) const { return values_.contains(std::string(name)); }

std::optional<std::uint64_t> StudyArgs::number(std::string_view name) const {
  if (!given(name)) return std::nullopt;
  return values_.at(std::string(name)).get<std::uint64_t>();
}

std::string StudyArgs::text(std::string_view name, std::string_view absent) const {
  return given(name) ? values_.at(std::string(name)).get<std::string>() : std::string(absent);
}

std::vector<std::string> StudyArgs::texts(std::string_view name) const {
  return given(name) ? values_.at(std::string(name)).get<std::vector<std::string>>() : std::vector<std::string>{};
}

void check_args(const StudyKernel& k, const StudyArgs& args) {
  if (!args.values().is_object())
    throw scenario::ScenarioError(fmt::format("{}: the parameters must be named values, got {}", k.name,
                                              args.values().dump()));
  for (auto it = args.values().begin(); it != args.values().end(); ++it) {
    const auto p = std::find_if(k.parameters.begin(), k.parameters.end(),
                                [&](const StudyParameter& q) { return q.name == it.key(); });
    if (p == k.parameters.end()) {
      std::string known;
      for (const StudyParameter& q : k.parameters) known += (known.empty() ? "" : ", ") + std::string(q.name);
      throw scenario::ScenarioError(fmt::format("{}: unknown parameter \"{}\"; its parameters are {}", k.name, it.key(),
                                                known.empty() ? "none" : known));
    }
    if (!of_type(it.value(), p->type))
      throw scenario::ScenarioError(fmt::format("{}: parameter {} = {}: expected {}", k.name, it.key(),
                                                it.value().dump(), expected(p->type)));
  }
}

std::string study_failed(const StudyKernel& k, const ResultTable& t) {
  std::size_t failed = 0;
  std::string why;
  for (const FailureCount& f : failures(t)) {
    if (!k.failing.empty() && std::find(k.failing.begin(), k.failing.end(), f.status) == k.failing.end()) continue;
    failed += f.rows;
    why += fmt::format("; {}: {} rows, e.g. {}", f.status, f.rows, f.first_reason);
  }
  if (t.rows() == 0 || failed < t.rows()) return "";
  if (k.failing.empty()) return fmt::format("every row of the {} failed (reasons above)", k.what);
  return fmt::format("no {} of the {} could be evaluated{}", k.index, k.what, why);
}

}  // namespace adrc::studies

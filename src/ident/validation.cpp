// Estimation and validation data: the --validate-by spec and the samples it
// leaves to the estimation (ident/identify.hpp).
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/error.hpp"
#include "internal.hpp"

namespace adrc::ident {
namespace {

double number(const std::string& spec, const std::string& s) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
    throw DataError("--validate-by \"" + spec + "\": \"" + s + "\": expected a finite number");
  return v;
}

}  // namespace

Validation parse_validation(const std::string& text) {
  Validation v;
  if (text.rfind("experiment:", 0) == 0 && text.size() > 11) {
    v.kind = Validation::Kind::experiment;
    v.experiment = text.substr(11);
    return v;
  }
  if (text.rfind("time:", 0) == 0) {
    const std::string range = text.substr(5);
    const std::size_t dots = range.find("..");
    if (dots == std::string::npos)
      throw DataError("--validate-by \"" + text + "\": expected time:A..B, the validation samples' time range");
    v.kind = Validation::Kind::time;
    v.from = number(text, range.substr(0, dots));
    v.to = number(text, range.substr(dots + 2));
    if (!(v.from < v.to))
      throw DataError("--validate-by \"" + text + "\": expected A < B, got A = " + text::precise(v.from) +
                      ", B = " + text::precise(v.to));
    return v;
  }
  throw DataError("--validate-by \"" + text +
                  "\": expected experiment:K (an experiment's name or 0-based index) or time:A..B");
}

namespace detail {

std::vector<std::vector<bool>> estimation_masks(const std::vector<Experiment>& data, const Validation& v) {
  std::vector<std::vector<bool>> masks;
  for (const Experiment& e : data) masks.emplace_back(e.t.size(), true);
  if (v.kind == Validation::Kind::experiment) {
    std::size_t index = data.size();
    for (std::size_t i = 0; i < data.size(); ++i)
      if (data[i].name == v.experiment || std::to_string(i) == v.experiment) index = i;
    if (index == data.size()) {
      std::string names;
      for (std::size_t i = 0; i < data.size(); ++i) names += (i ? ", " : "") + std::to_string(i) + " = " + data[i].name;
      throw DataError("--validate-by experiment:" + v.experiment + ": no such experiment; the experiments are " + names);
    }
    if (data.size() < 2)
      throw DataError("--validate-by experiment:" + v.experiment +
                      ": the only experiment cannot be both estimation and validation data; give another "
                      "file or an experiment column, or split by time:A..B");
    masks[index].clear();
  } else if (v.kind == Validation::Kind::time) {
    std::size_t validating = 0;
    for (std::size_t i = 0; i < data.size(); ++i)
      for (std::size_t k = 0; k < data[i].t.size(); ++k)
        if (data[i].t[k] >= v.from && data[i].t[k] <= v.to) {
          masks[i][k] = false;
          ++validating;
        }
    if (validating == 0)
      throw DataError("--validate-by time:" + text::precise(v.from) + ".." + text::precise(v.to) +
                      ": no sample in that range; the data span " + text::precise(data.front().t.front()) + ".." +
                      text::precise(data.front().t.back()));
  }
  return masks;
}

}  // namespace detail
}  // namespace adrc::ident

// Text and JSON of an identification (ident/report.hpp).
#include "adrc/ident/report.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/scenario_text.hpp"

namespace adrc::ident {
namespace {

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s + " ";
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json estimate_json(const Estimate& e) {
  return {{"name", e.name},         {"value", e.value},           {"std_error", number(e.std_error)},
          {"ci95", {number(e.ci95_low()), number(e.ci95_high())}}, {"lower", number(e.lower)},
          {"upper", number(e.upper)}, {"at_bound", e.at_bound},   {"meaning", e.meaning}};
}

std::string lags(const std::vector<int>& v, const char* range) {
  if (v.empty()) return std::string("within at lags ") + range;
  std::string s = "OUTSIDE at lag(s)";
  for (const int k : v) s += " " + std::to_string(k);
  return s;
}

}  // namespace

std::string identify_text(const IdentifyResult& r) {
  std::string s = "model " + model_name(r.model) + ": " + model_formula(r.model) + "\n";
  s += "estimation: N = " + std::to_string(r.samples) + " samples, p = " + std::to_string(r.parameter_count) +
       " parameters, SSR = " + text::general(r.ssr) + ", sigma^2 = SSR/(N - p) = " + text::general(r.sigma2) + "; " +
       std::to_string(r.iterations) + " iterations from " + std::to_string(r.starts) + " start(s)\n\n";
  s += pad("parameter", 10) + pad("value", 14) + pad("std error", 12) + pad("95% interval", 28) + "meaning\n";
  for (const Estimate& e : r.parameters)
    s += pad(e.name, 10) + pad(text::general(e.value, 8), 14) + pad(text::general(e.std_error, 3), 12) +
         pad("[" + text::general(e.ci95_low()) + ", " + text::general(e.ci95_high()) + "]", 28) + e.meaning +
         (e.at_bound ? " (AT A BOUND)" : "") + "\n";
  s += "\nexperiments:\n";
  for (const ExperimentFit& e : r.experiments) {
    s += "  " + e.name + " (" + std::to_string(e.t.size()) + " samples" + (e.validation ? ", validation" : "") +
         "): fit " + text::general(e.fit_percent, 4) + "%;";
    for (const Estimate& i : e.initial) s += " " + i.name + " = " + text::general(i.value) + " +- " + text::general(i.std_error, 3);
    s += "\n";
  }
  s += "\nfit: " + text::general(r.fit_percent, 4) + "% on the " + (r.validated ? "validation" : "estimation") +
       " data (compare: 100 (1 - |y - yhat| / |y - mean(y)|))\n";
  const Residuals& q = r.residuals;
  s += "resid (N = " + std::to_string(q.samples) + ", 99% bound +-" + text::general(q.bound, 3) +
       "): autocorrelation " + lags(q.auto_outside, "1..") +
       (q.auto_outside.empty() ? std::to_string(q.autocorrelation.size() - 1) : "") + "; cross-correlation with " +
       r.input_name + " " + lags(q.cross_outside, "0..") +
       (q.cross_outside.empty() ? std::to_string(q.crosscorrelation.size() - 1) : "") + "\n";
  const ChainModel c = chain_model(r);
  s += "ADRC design model: y^(" + std::to_string(c.order) + ") = b0 u + f, b0 = " + text::general(c.b0) + "\n";
  for (const std::string& w : r.warnings) s += "WARNING (poor fit): " + w + "\n";
  return s;
}

nlohmann::json identify_json(const IdentifyResult& r) {
  nlohmann::json j;
  j["model"] = model_name(r.model);
  j["formula"] = model_formula(r.model);
  j["input"] = r.input_name;
  j["output"] = r.output_name;
  j["parameters"] = nlohmann::json::array();
  for (const Estimate& e : r.parameters) j["parameters"].push_back(estimate_json(e));
  nlohmann::json cov = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.covariance.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index k = 0; k < r.covariance.cols(); ++k) row.push_back(number(r.covariance(i, k)));
    cov.push_back(row);
  }
  j["covariance"] = cov;
  j["experiments"] = nlohmann::json::array();
  for (const ExperimentFit& e : r.experiments) {
    nlohmann::json x{{"name", e.name}, {"samples", e.t.size()}, {"validation", e.validation},
                     {"fit_percent", e.fit_percent}, {"initial", nlohmann::json::array()}};
    for (const Estimate& i : e.initial) x["initial"].push_back(estimate_json(i));
    j["experiments"].push_back(x);
  }
  j["fit_percent"] = r.fit_percent;
  j["validated"] = r.validated;
  j["samples"] = r.samples;
  j["parameter_count"] = r.parameter_count;
  j["ssr"] = r.ssr;
  j["sigma2"] = r.sigma2;
  const Residuals& q = r.residuals;
  j["residuals"] = {{"autocorrelation", q.autocorrelation}, {"crosscorrelation", q.crosscorrelation},
                    {"bound", q.bound}, {"samples", q.samples}, {"auto_outside", q.auto_outside},
                    {"cross_outside", q.cross_outside}};
  const ChainModel c = chain_model(r);
  j["b0"] = c.b0;
  j["chain_order"] = c.order;
  j["delay"] = r.lti.delay;
  j["iterations"] = r.iterations;
  j["starts"] = r.starts;
  j["termination"] = r.termination;
  j["warnings"] = r.warnings;
  j["poor_fit"] = !r.warnings.empty();
  return j;
}

}  // namespace adrc::ident

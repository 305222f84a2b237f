// An identified model written as a scenario (ident/scenario_text.hpp).
#include "adrc/ident/scenario_text.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/bandwidth.hpp"
#include "adrc/design/text.hpp"
#include "adrc/ident/error.hpp"

namespace adrc::ident {
namespace {

// A TOML float that reads back bit for bit.
std::string num(double v) {
  std::string s = text::general(v, 17);
  if (s.find_first_of(".eni") == std::string::npos) s += ".0";
  return s;
}

std::string matrix(const design::Matrix& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    s += i ? ", [" : "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? ", " : "") + num(M(i, j));
    s += "]";
  }
  return s + "]";
}

double value(const IdentifyResult& r, const std::string& name) {
  for (const Estimate& e : r.parameters)
    if (e.name == name) return e.value;
  return 0;
}

// The fitted model as [simulation.plant.equations], input u + d.
std::string equations(const IdentifyResult& r) {
  const ModelSpec& m = r.model;
  std::vector<std::string> states, dx, params;
  std::string y = "x1";
  for (const Estimate& e : r.parameters)
    if (e.name != "Td") params.push_back(e.name);
  if (m.kind == ModelSpec::Kind::chain) {
    std::string last = "b0*(u + d)";
    for (int i = 0; i < m.order; ++i) {
      states.push_back("x" + std::to_string(i + 1));
      if (i + 1 < m.order) dx.push_back("x" + std::to_string(i + 2));
      if (m.estimate_poles) last += " - a" + std::to_string(i) + "*x" + std::to_string(i + 1);
      else if (m.known_poles.size() > 0)
        last += " - (" + num(-r.lti.A(m.order - 1, i)) + ")*x" + std::to_string(i + 1);
    }
    dx.push_back(last);
  } else if (m.order == 1 && !m.integrating) {
    states = {"x1"};
    dx = {"(Kp*(u + d) - x1)/Tp1"};
  } else {
    states = {"x1", "x2"};
    if (m.integrating) dx = {"x2", "(Kp*(u + d) - x2)/Tp1"};
    else if (m.underdamped) dx = {"x2", "(Kp*(u + d) - x1 - 2*Zeta*Tw*x2)/(Tw*Tw)"};
    else dx = {"x2", "(Kp*(u + d) - x1 - (Tp1 + Tp2)*x2)/(Tp1*Tp2)"};
    if (m.zero) y = "x1 + Tz*x2";
  }
  const auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
    return s + "]";
  };
  std::string s = "[simulation.plant]  # the fitted model, the truth of the simulation\n";
  for (const std::string& p : params) s += p + " = " + num(value(r, p)) + "\n";
  s += "\n[simulation.plant.equations]\nstates = " + list(states) + "\ninputs = [\"u\"]\ndisturbances = [\"d\"]\n";
  s += "parameters = " + list(params) + "\ndx = " + list(dx) + "\ny = [\"" + y + "\"]\n";
  return s;
}

}  // namespace

ChainModel chain_model(const IdentifyResult& r) {
  const ModelSpec& m = r.model;
  if (m.kind == ModelSpec::Kind::chain) return {m.order, value(r, "b0")};
  const double K = value(r, "Kp");
  if (m.order == 1 && !m.integrating) return {1, K / value(r, "Tp1")};
  if (m.integrating) return {2, K / value(r, "Tp1")};
  if (m.underdamped) return {2, K / (value(r, "Tw") * value(r, "Tw"))};
  return {2, K / (value(r, "Tp1") * value(r, "Tp2"))};
}

std::string scenario_text(const IdentifyResult& r, const ScenarioChoices& c) {
  const ChainModel chain = chain_model(r);
  double span = 0, ymin = 0, ymax = 0, umin = 0, umax = 0;
  bool first = true;
  for (const ExperimentFit& e : r.experiments) {
    span = std::max(span, e.t.back() - e.t.front());
    for (std::size_t k = 0; k < e.t.size(); ++k) {
      ymin = first ? e.y[k] : std::min(ymin, e.y[k]);
      ymax = first ? e.y[k] : std::max(ymax, e.y[k]);
      umin = first ? e.u[k] : std::min(umin, e.u[k]);
      umax = first ? e.u[k] : std::max(umax, e.u[k]);
      first = false;
    }
  }
  double lag = 0;
  for (const char* name : {"Tp1", "Tp2", "Tw"}) lag += value(r, name);
  const double Td = value(r, "Td");
  double wc = c.omega_c;
  if (wc == 0) wc = r.model.kind == ModelSpec::Kind::chain ? 10 / span : 1 / (lag + 2 * Td);
  const double wo = c.omega_o == 0 ? 4 * wc : c.omega_o;
  const design::BandwidthWeights w = design::bandwidth_weights(chain.order, chain.b0, wc);
  const design::PlantModel plant = design::integrator_chain(chain.order, chain.b0);
  const double Ts = r.median_step, T = std::max(span, 20 / wc);

  std::string s = "# Identified by adrc identify from";
  for (const std::string& d : c.data) s += " " + d;
  s += "\n# model " + model_name(r.model) + ": " + model_formula(r.model) + "\n#";
  for (const Estimate& e : r.parameters) s += " " + e.name + " = " + text::general(e.value) + " +- " + text::general(e.std_error);
  s += "\n# fit " + text::general(r.fit_percent, 4) + "% on the " + (r.validated ? "validation" : "estimation") +
       " data; deviations from rest: u - u(t0), y - y0\n";
  if (Td > 0)
    s += "# The dead time Td is in the simulation (input_delay) and the sampled loop analysis, not in the design "
         "model:\n# the scenario format has no delay in [plant].\n";
  for (const std::string& warning : r.warnings) s += "# WARNING (poor fit): " + warning + "\n";
  s += "name = \"" + c.name + "\"\n";
  s += "description = \"" + model_name(r.model) + " fitted to measured data, bandwidth design at omega_c = " +
       text::general(wc) + "\"\n\n";
  s += "[plant]  # ADRC's design model: y^(" + std::to_string(chain.order) + ") = b0 u + f, b0 = " +
       text::general(chain.b0) + "\nA = " + matrix(plant.A) + "\nB_u = " + matrix(plant.Bu) + "\nC = " +
       matrix(plant.C) + "\nB_f = " + matrix(plant.Bf) + "\n\n";
  s += "[lq]  # Gao's bandwidth parameterization: every controller pole at -omega_c = -" + text::general(wc) +
       "\nQ = " + matrix(w.Q) + "\nR = " + matrix(w.R) + "\n\n";
  s += "[observer]\nbandwidth = " + num(wo) + "  # omega_o\n\n";
  s += "[compensator]\n[[compensator.Gamma]]\nname = \"conventional\"\nvalue = " +
       matrix(design::Matrix::Zero(chain.order, chain.order)) + "\n\n";
  s += "[sampling]\nTs = " + num(Ts) + "  # the data's median step\n\n";
  s += "[simulation]\nT = " + num(T) + "\nh = " + num(Ts / 10) + "\ncontroller = \"sampled\"\n";
  if (r.model.delay) s += "input_delay = " + num(Td) + "  # Td\n";
  s += "\n" + equations(r);
  s += "\n[simulation.reference]\nterms = [{kind = \"step\", amp = " + num(0.5 * (ymax - ymin > 0 ? ymax - ymin : 1)) +
       ", t0 = 0.0}]\n";
  s += "\n[[simulation.disturbance]]\nname = \"input step\"\nterms = [{kind = \"step\", amp = " +
       num(0.2 * (umax - umin > 0 ? umax - umin : 1)) + ", t0 = " + num(T / 2) + "}]\n";

  s += "\n[uncertainty]  # the 95% intervals' normal laws, drawn independently\nsamples = " +
       std::to_string(c.samples) + "\nmethod = \"lhs\"\nseed = 1\n";
  int written = 0;
  for (const Estimate& e : r.parameters) {
    const std::string key = e.name == "Td" ? "simulation.input_delay" : "simulation.plant." + e.name;
    if (!(e.std_error > 0) || !std::isfinite(e.std_error)) {
      s += "# " + e.name + ": no uncertainty (standard error " + text::general(e.std_error) + ")\n";
      continue;
    }
    s += "\n[[uncertainty.parameter]]\nkey = \"" + key + "\"\nnormal = {mean = " + num(e.value) +
         ", std = " + num(e.std_error);
    if (std::isfinite(e.lower)) s += ", min = " + num(e.lower);
    if (std::isfinite(e.upper) && e.name != "Td") s += ", max = " + num(e.upper);
    s += "}\n";
    ++written;
  }
  if (written == 0) throw DataError("identify --out: no parameter has a finite, positive standard error to write as [uncertainty]");
  return s;
}

}  // namespace adrc::ident

#include "adrc/sim/dynamic_plant.hpp"

#include "dynamic_dispatch.hpp"

namespace adrc::sim {

namespace detail {

void keep_columns(std::vector<double>& v, std::size_t& ncols, const std::vector<std::size_t>& cols) {
  if (ncols == 0) return;
  const std::size_t rows = v.size() / ncols;
  std::vector<double> out;
  out.reserve(rows * cols.size());
  for (std::size_t k = 0; k < rows; ++k)
    for (std::size_t c : cols) out.push_back(v[k * ncols + c]);
  v.swap(out);
  ncols = cols.size();
}

std::vector<std::size_t> first_columns(std::size_t k) {
  std::vector<std::size_t> c(k);
  for (std::size_t i = 0; i < k; ++i) c[i] = i;
  return c;
}

void check_disturbance_count(const SimOptions& o, std::size_t p) {
  if (!o.disturbance.empty() && o.disturbance.size() != p)
    throw SimError("simulation: disturbance has " + std::to_string(o.disturbance.size()) +
                   " channels, the plant has " + std::to_string(p) + " disturbance inputs");
}

namespace {

// The sizes of a plant and its design, checked against the limits.
struct Sizes {
  unsigned n, q, m, r;  // the design's
};

void check_limit(unsigned value, unsigned limit, const char* what) {
  if (value > limit)
    throw SimError("simulation: " + std::string(what) + " = " + std::to_string(value) + " exceeds the limit " +
                   std::to_string(limit) + " of run-time plants (include/adrc/sim/dynamic_plant.hpp)");
}

Sizes check_sizes(const DynamicModel& model, const design::Design& d) {
  const auto n = static_cast<unsigned>(d.lq.K.cols()), m = static_cast<unsigned>(d.lq.K.rows()),
             r = static_cast<unsigned>(d.aug.C.rows());
  const auto q = static_cast<unsigned>(d.aug.A.rows()) - n;
  if (model.m != m || model.r != r)
    throw SimError("simulation: the plant has n = " + std::to_string(model.n) + " states, m = " +
                   std::to_string(model.m) + " inputs, r = " + std::to_string(model.r) +
                   " outputs; the design has n = " + std::to_string(n) + ", m = " + std::to_string(m) +
                   ", r = " + std::to_string(r) + " (m and r must agree)");
  check_limit(model.n, kDynamicMaxN, "the plant's n (states)");
  check_limit(n, kDynamicMaxN, "the design's n (states)");
  check_limit(q, kDynamicMaxQ, "the design's q (extended states)");
  check_limit(m, kDynamicMaxM, "m (inputs)");
  check_limit(r, kDynamicMaxR, "r (outputs)");
  check_limit(model.p, kDynamicMaxP, "p (disturbance inputs)");
  if (d.G.size() > 0 && model.n != n)
    throw SimError("simulation: the design feeds back the measured state (Gamma acts on the measured state), "
                   "so the plant must have the design's n = " + std::to_string(n) + " states; it has n = " +
                   std::to_string(model.n));
  return {n, q, m, r};
}

}  // namespace
}  // namespace detail

Result simulate_dynamic(const DynamicModel& model, const design::Design& d, const SimOptions& o) {
  using namespace detail;
  const Sizes s = check_sizes(model, d);
  const bool fixed = model.n == s.n && s.n <= kFixedMaxN && s.q >= 1 && s.q <= s.n && s.m <= kFixedMaxM &&
                     s.r <= kFixedMaxR && model.p <= kFixedMaxP;
  if (!fixed) return simulate_padded(model, d, o);
  const DynamicCall c{model, d, o, s.q, s.m, s.r};
  if constexpr (kFixedMaxN >= 1)
    if (s.n == 1) return dynamic_n1(c);
  if constexpr (kFixedMaxN >= 2)
    if (s.n == 2) return dynamic_n2(c);
  if constexpr (kFixedMaxN >= 3)
    if (s.n == 3) return dynamic_n3(c);
  if constexpr (kFixedMaxN >= 4) return dynamic_n4(c);
  return simulate_padded(model, d, o);  // not reached: `fixed` holds n <= kFixedMaxN
}

Result simulate_dynamic_padded(const DynamicModel& model, const design::Design& d, const SimOptions& o) {
  detail::check_sizes(model, d);
  return detail::simulate_padded(model, d, o);
}

PlantInfo dynamic_plant_info(std::shared_ptr<const DynamicModel> model, std::string name, std::string description) {
  PlantInfo info;
  info.name = std::move(name);
  info.description = std::move(description);
  const auto channels = [](const char* prefix, unsigned k) {
    std::vector<Channel> v;
    for (unsigned i = 0; i < k; ++i) v.push_back({prefix + std::to_string(i + 1), "", ""});
    return v;
  };
  info.states = channels("x", model->n);
  info.inputs = channels("u", model->m);
  info.outputs = channels("y", model->r);
  info.disturbances = channels("d", model->p);
  info.measured = info.states;
  info.simulate = [model](const ParameterValues&, const design::Design& d, const SimOptions& o) {
    return simulate_dynamic(*model, d, o);
  };
  info.f = [model](const ParameterValues&, double t, const double* x, const double* u, const double* d,
                   double* dx) { model->clone()->f(t, x, u, d, dx); };
  info.h = [model](const ParameterValues&, const double* x, double* y) { model->clone()->h(x, y); };
  return info;
}

}  // namespace adrc::sim

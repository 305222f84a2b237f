// The run-time-size path of simulate_dynamic: one Simulator instantiation at
// the limits of dynamic_plant.hpp (n = 12, q = 4, m = r = 4, p = 8) for every
// run-time plant the fixed sizes do not cover. The plant's state, inputs,
// outputs and disturbances and the design's gains are zero-padded: a padded
// state starts at 0 and has derivative 0, a padded gain is 0 (design::pad_design),
// so the real channels are computed with the same operations as at their own
// sizes plus exact zero terms. The trace and the metrics are cut back to the
// real channels.
#include "adrc/design/to_gains.hpp"
#include "dynamic_dispatch.hpp"

namespace adrc::sim::detail {

namespace {

constexpr unsigned kN = kDynamicMaxN, kQ = kDynamicMaxQ, kM = kDynamicMaxM, kR = kDynamicMaxR, kP = kDynamicMaxP;
using PaddedPlant = DynamicPlant<kN, kM, kR, kP>;
using PaddedSimulator = Simulator<PaddedPlant, kN, kQ>;

// v (empty, or k entries, as SimInputs expects them) to `size` entries, entry i at at[i].
template <class T>
void pad_entries(std::vector<T>& v, std::size_t k, const std::vector<std::size_t>& at, std::size_t size,
                 const char* name, const char* unit) {
  if (v.empty()) return;
  if (v.size() != k)
    throw SimError(std::string("simulation: ") + name + " has " + std::to_string(v.size()) + " " + unit +
                   ", expected " + std::to_string(k));
  std::vector<T> out(size);
  for (std::size_t i = 0; i < k; ++i) out[at[i]] = v[i];
  v.swap(out);
}

}  // namespace

Result simulate_padded(const DynamicModel& model, const design::Design& d, const SimOptions& o) {
  const auto n = static_cast<unsigned>(d.lq.K.cols()), m = static_cast<unsigned>(d.lq.K.rows()),
             r = static_cast<unsigned>(d.aug.C.rows());
  const auto ne = static_cast<unsigned>(d.aug.A.rows());
  std::vector<std::size_t> eso(ne);
  for (unsigned i = 0; i < ne; ++i) eso[i] = design::padded_eso_index(i, n, kN);
  const std::vector<std::size_t> xs = first_columns(model.n), us = first_columns(m), ys = first_columns(r),
                                 ds = first_columns(model.p);
  SimOptions po = o;
  pad_entries(po.x0, model.n, xs, kN, "x0", "entries");
  pad_entries(po.xhat0, ne, eso, kN + kQ, "xhat0", "entries");
  check_disturbance_count(po, model.p);
  pad_entries(po.disturbance, model.p, ds, kP, "disturbance", "channels");
  pad_entries(po.output_noise, r, ys, kR, "output_noise", "channels");
  pad_entries(po.reference, r, ys, kR, "reference", "channels");
  pad_entries(po.state_noise, model.n, xs, kN, "state_noise", "channels");

  const design::Design pd = design::pad_design(d, {kN, kQ, kM, kR});
  Result res = PaddedSimulator(PaddedPlant(model), pd, po).run();

  Trace& tr = res.trace;
  keep_columns(tr.x, tr.nx, xs);  // no-ops without a trace (no columns)
  std::size_t nv = tr.ny;  // the reference's columns, as y's
  keep_columns(tr.v, nv, ys);
  keep_columns(tr.y, tr.ny, ys);
  keep_columns(tr.ehat, tr.ne, eso);
  keep_columns(tr.u, tr.nu, us);
  keep_columns(tr.d, tr.nd, ds);
  for (std::size_t k = 0; k < kMetricCount; ++k) {
    if (kMetrics[k].of == MetricOf::output) res.metrics.value[k].resize(r);
    if (kMetrics[k].of == MetricOf::input) res.metrics.value[k].resize(m);
  }
  return res;
}

}  // namespace adrc::sim::detail

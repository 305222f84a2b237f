#include "adrc/sim/metrics.hpp"

#include <stdexcept>

namespace adrc::sim {

std::string metric_name_list() {
  std::string s;
  for (const MetricInfo& m : kMetrics) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

const MetricInfo& metric_info(std::string_view name) {
  const std::size_t k = metric_index(name);
  if (k == kMetricCount)
    throw std::invalid_argument("unknown metric \"" + std::string(name) + "\"; the metrics: " + metric_name_list());
  return kMetrics[k];
}

const std::vector<double>& Metrics::operator[](std::string_view name) const {
  const MetricInfo& m = metric_info(name);
  return value[static_cast<std::size_t>(&m - kMetrics)];
}

std::vector<double>& Metrics::operator[](std::string_view name) {
  const MetricInfo& m = metric_info(name);
  return value[static_cast<std::size_t>(&m - kMetrics)];
}

}  // namespace adrc::sim

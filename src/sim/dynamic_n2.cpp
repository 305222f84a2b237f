#include "dynamic_dispatch.hpp"

namespace adrc::sim::detail {

Result dynamic_n2(const DynamicCall& c) { return dynamic_q<2>(c); }

}  // namespace adrc::sim::detail

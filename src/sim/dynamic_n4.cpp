#include "dynamic_dispatch.hpp"

namespace adrc::sim::detail {

Result dynamic_n4(const DynamicCall& c) { return dynamic_q<4>(c); }

}  // namespace adrc::sim::detail

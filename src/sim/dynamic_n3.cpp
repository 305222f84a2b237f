#include "dynamic_dispatch.hpp"

namespace adrc::sim::detail {

Result dynamic_n3(const DynamicCall& c) { return dynamic_q<3>(c); }

}  // namespace adrc::sim::detail

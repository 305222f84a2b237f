#include "dynamic_dispatch.hpp"

namespace adrc::sim::detail {

Result dynamic_n1(const DynamicCall& c) { return dynamic_q<1>(c); }

}  // namespace adrc::sim::detail

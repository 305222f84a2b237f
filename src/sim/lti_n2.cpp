#include "lti_dispatch.hpp"

namespace adrc::sim::detail {

Result lti_n2(const LtiCall& c) { return lti_q<2>(c); }

}  // namespace adrc::sim::detail

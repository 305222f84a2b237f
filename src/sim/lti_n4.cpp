#include "lti_dispatch.hpp"

namespace adrc::sim::detail {

Result lti_n4(const LtiCall& c) { return lti_q<4>(c); }

}  // namespace adrc::sim::detail

#include "lti_dispatch.hpp"

namespace adrc::sim::detail {

Result lti_n3(const LtiCall& c) { return lti_q<3>(c); }

}  // namespace adrc::sim::detail

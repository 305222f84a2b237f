#include "lti_dispatch.hpp"

namespace adrc::sim::detail {

Result lti_n1(const LtiCall& c) { return lti_q<1>(c); }

}  // namespace adrc::sim::detail

// Status of one controller step: bit flags, 0 = nominal. The runtime core
// reports faults this way and never throws.
#pragma once

namespace adrc {
namespace core {

using Status = unsigned char;

enum StatusBits : unsigned char {
  kOk = 0,
  kSaturated = 1u << 0,    // at least one input hit its limit (not a fault)
  kInputFault = 1u << 1,   // a measurement was non-finite or out of its range
  kStateFault = 1u << 2,   // the update would have made the state or u non-finite
  kRateLimited = 1u << 3,  // at least one input was held to its rate limit (not a fault)
  kDisengaged = 1u << 4,   // step() while handed back to manual: u held, state untouched
};

inline bool is_fault(Status s) { return (s & (kInputFault | kStateFault)) != 0; }

}  // namespace core
}  // namespace adrc

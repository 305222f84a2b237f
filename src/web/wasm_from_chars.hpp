// Force-included (src/web/CMakeLists.txt) into the studies library's
// result-table reader when it is compiled into the WebAssembly module:
// emscripten 3.1.6's libc++ has no std::from_chars for double, which
// studies::parse_number calls, and src/io/from_chars.hpp has the same
// contract from strtod. Goes away when result_table.cpp calls
// io::detail::from_chars, as io/sweep_spec.cpp does.
#pragma once

#include <charconv>

#include "../io/from_chars.hpp"

#if defined(__EMSCRIPTEN__)
namespace std {
inline from_chars_result from_chars(const char* first, const char* last, double& v) {
  return adrc::io::detail::from_chars(first, last, v);
}
}  // namespace std
#endif

// std::from_chars for double, and where the standard library lacks it
// (emscripten 3.1.6's libc++, the web tuner's build) the same contract from
// strtod in the C locale: no leading space or '+', no hex ("0x1" stops after
// the 0), a result out of range is std::errc::result_out_of_range; a subnormal
// result (strtod sets ERANGE for it, std::from_chars does not) is a value.
#pragma once

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace adrc::scenario::detail {

inline std::from_chars_result from_chars(const char* first, const char* last, double& v) {
#if defined(__EMSCRIPTEN__)
  if (first == last || *first == '+' || *first == ' ' || *first == '\t' || *first == '\n' || *first == '\r' ||
      *first == '\f' || *first == '\v')
    return {first, std::errc::invalid_argument};
  std::string s(first, last);
  const char* p = s.c_str();
  const std::size_t sign = *p == '-' ? 1 : 0;
  if (s.size() > sign + 1 && p[sign] == '0' && (p[sign + 1] == 'x' || p[sign + 1] == 'X')) {
    v = sign ? -0.0 : 0.0;
    return {first + sign + 1, std::errc()};
  }
  char* end = nullptr;
  errno = 0;
  const double r = std::strtod(p, &end);
  if (end == p) return {first, std::errc::invalid_argument};
  const char* ptr = first + (end - p);
  if (errno == ERANGE && !(std::isfinite(r) && r != 0)) return {ptr, std::errc::result_out_of_range};
  v = r;
  return {ptr, std::errc()};
#else
  return std::from_chars(first, last, v);
#endif
}

}  // namespace adrc::scenario::detail

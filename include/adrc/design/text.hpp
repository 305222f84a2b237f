// Numbers as text, for every message and report above the runtime core: one
// place for the spellings (NaN, -0, infinities) and the precisions.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace adrc::text {

// printf's %.<digits>g with -0 written as 0 and any NaN as "nan" (never
// "-nan"); infinities are "inf" / "-inf".
inline std::string general(double v, int digits = 6) {
  if (std::isnan(v)) return "nan";
  if (v == 0) v = 0;  // -0 -> 0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Nine significant digits: the numbers an error message quotes back.
inline std::string precise(double v) { return general(v, 9); }

// A table cell: "-" for NaN (undefined), else general(v, digits).
inline std::string or_dash(double v, int digits = 6) { return std::isnan(v) ? "-" : general(v, digits); }

}  // namespace adrc::text

// Measured-data CSV (ident/data.hpp): every input is read with the default
// columns and with named ones; what parses must hold finite, increasing
// times and one length per column. Faults must be DataErrors.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "adrc/ident/data.hpp"
#include "adrc/ident/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  adrc::ident::DataColumns named;
  named.input = "u";
  named.output = "y";
  for (const adrc::ident::DataColumns& columns : {adrc::ident::DataColumns{}, named}) {
    try {
      for (const adrc::ident::Experiment& e : adrc::ident::read_data_csv(text, "fuzz.csv", columns)) {
        if (e.t.empty() || e.t.size() != e.u.size() || e.t.size() != e.y.size() || e.t.size() != e.line.size())
          std::abort();
        for (std::size_t k = 0; k < e.t.size(); ++k) {
          if (!std::isfinite(e.t[k]) || !std::isfinite(e.u[k]) || !std::isfinite(e.y[k])) std::abort();
          if (k > 0 && !(e.t[k] > e.t[k - 1])) std::abort();
        }
      }
    } catch (const adrc::ident::DataError&) {
    }
  }
  return 0;
}

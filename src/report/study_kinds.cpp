#include "adrc/report/study_kinds.hpp"

#include <stdexcept>

// Each kind's kernel (src/studies/<kind>.cpp) and report (src/report/<kind>_report.cpp).
namespace adrc::studies {
const StudyKernel& sweep_kernel();
const StudyKernel& robust_kernel();
}  // namespace adrc::studies

namespace adrc::report {

StudyReport sweep_report(const studies::ResultTable& t, const studies::StudyArgs& args);
StudyReport robust_report(const studies::ResultTable& t, const studies::StudyArgs& args);

const std::vector<StudyKind>& study_kinds() {
  static const std::vector<StudyKind> all = {
      {studies::sweep_kernel(), &sweep_report},
      {studies::robust_kernel(), &robust_report},
  };
  return all;
}

const StudyKind& study_kind(std::string_view name) {
  std::string known;
  for (const StudyKind& k : study_kinds()) {
    if (k.name() == name) return k;
    known += (known.empty() ? "" : ", ") + std::string(k.name());
  }
  throw std::invalid_argument("unknown study kind \"" + std::string(name) + "\"; the kinds are " + known);
}

}  // namespace adrc::report

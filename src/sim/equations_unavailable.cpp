// EquationSystem without muparser (ADRC_WITH_MUPARSER=OFF, the WebAssembly
// build of the web tuner): every equation plant is refused when it is
// compiled, with a message saying where it runs. equations.cpp is the real one.
#include "adrc/sim/equations.hpp"

namespace adrc::sim {

struct EquationSystem::Impl {};

EquationSystem::EquationSystem(const EquationSpec& spec) {
  throw EquationError(spec.where + ": equation plants need muparser, which this build (the web tuner's "
                      "WebAssembly) does not have; run the scenario with the adrc command-line tool, or write "
                      "the plant as matrices or a builtin");
}
EquationSystem::EquationSystem(const EquationSystem& other) : EquationSystem(other.spec()) {}
EquationSystem& EquationSystem::operator=(const EquationSystem& other) {
  *this = EquationSystem(other);
  return *this;
}
EquationSystem::EquationSystem(EquationSystem&&) noexcept = default;
EquationSystem& EquationSystem::operator=(EquationSystem&&) noexcept = default;
EquationSystem::~EquationSystem() = default;

// No object is ever constructed, so none of these is reached.
unsigned EquationSystem::n() const { return 0; }
unsigned EquationSystem::m() const { return 0; }
unsigned EquationSystem::p() const { return 0; }
unsigned EquationSystem::r() const { return 0; }
const EquationSpec& EquationSystem::spec() const {
  static const EquationSpec none;
  return none;
}
void EquationSystem::set_parameter(std::string_view, double) {}
void EquationSystem::derivative(double, const double*, const double*, const double*, double*) const {}
void EquationSystem::output(const double*, double*) const {}

}  // namespace adrc::sim

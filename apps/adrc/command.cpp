#include "command.hpp"

#include <algorithm>
#include <iostream>

#include "study_command.hpp"

namespace cli {
namespace {

std::vector<CommandInfo>& registry() {
  static std::vector<CommandInfo> all;  // filled at static initialization, before main
  return all;
}

}  // namespace

bool register_command(const CommandInfo& info) {
  registry().push_back(info);
  return true;
}

std::vector<CommandInfo> commands() {
  constexpr int kStudyRank = 60;  // after plants, before merge
  std::vector<CommandInfo> out = registry();
  for (const adrc::report::StudyKind& k : adrc::report::study_kinds()) {
    const std::string name(k.name());
    if (std::none_of(out.begin(), out.end(), [&](const CommandInfo& c) { return c.name == name; }))
      out.push_back({name, std::string(k.kernel.description), kStudyRank,
                     [&k]() -> std::unique_ptr<Command> { return std::make_unique<StudyCommand>(k); }});
  }
  std::stable_sort(out.begin(), out.end(), [](const CommandInfo& a, const CommandInfo& b) { return a.rank < b.rank; });
  return out;
}

void print(const std::string& text) {
  std::cout << text << std::flush;
  if (!std::cout) throw Failure("cannot write to stdout", kUnexpected);
}

int error(const std::string& message, int code) {
  std::cout.flush();
  std::cerr << "adrc: error: " << message << "\n";
  return code;
}

}  // namespace cli

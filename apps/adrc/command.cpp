#include "command.hpp"

#include <algorithm>
#include <iostream>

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
  std::vector<CommandInfo> out = registry();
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

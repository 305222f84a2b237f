#include "adrc/scenario/text_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario {

std::string read_text_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ScenarioError(path + ": cannot open " + what + ": no such file");
  if (fs::is_directory(path, ec)) throw ScenarioError(path + ": cannot open " + what + ": is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ScenarioError(path + ": cannot open " + what + " for reading");
  std::ostringstream text;
  text << f.rdbuf();
  if (f.bad()) throw ScenarioError(path + ": error reading the " + what);
  return text.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw ScenarioError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    f << text;
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw ScenarioError(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw ScenarioError(path + ": cannot replace the file (" + why + ")");
  }
}

}  // namespace adrc::scenario

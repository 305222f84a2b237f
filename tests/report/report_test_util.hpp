// Helpers shared by the report-layer tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace adrc::report_test {

// An empty folder of its own below the build tree's tests/report_work.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(ADRC_BINARY_DIR) / "tests" / "report_work" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// The whole file, bytes as they are.
inline std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace adrc::report_test

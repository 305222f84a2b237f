#include "adrc/report/staged_dir.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>

namespace adrc::report {
namespace fs = std::filesystem;
namespace {

fs::path sibling(const fs::path& target, const char* tag) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() / (target.filename().string() + "." + tag + "-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++));
}

}  // namespace

StagedDir::StagedDir(fs::path target) : target_(fs::absolute(std::move(target)).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw OutputError("output folder " + target_.string() + ": its parent folder " + parent.string() +
                      " does not exist");
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw OutputError("output folder " + target_.string() + ": exists and is not a folder");
  staging_ = sibling(target_, "tmp");
  if (!fs::create_directory(staging_, ec) || ec)
    throw OutputError("output folder " + target_.string() + ": cannot create the staging folder " +
                      staging_.string() + ": " + (ec ? ec.message() : std::string("it exists")));
}

StagedDir::~StagedDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDir::write(const std::string& relative, const std::string& content) const {
  const fs::path p = staging_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw OutputError("cannot create folder " + p.parent_path().string() + ": " + ec.message());
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (!f) throw OutputError("cannot open " + p.string() + " for writing");
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  f.close();
  if (!f) throw OutputError("error writing " + p.string());
}

void StagedDir::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = sibling(target_, "old");
    fs::rename(target_, old, ec);
    if (ec) throw OutputError("cannot replace " + target_.string() + ": " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ec2;
    if (!old.empty()) fs::rename(old, target_, ec2);  // put the previous report back
    throw OutputError("cannot move the report into " + target_.string() + ": " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace adrc::report

// A report folder written atomically: every file goes into a staging folder
// next to the target (<target>.tmp-<pid>-<k>), and commit() swaps it into
// place. Until then the target is untouched; if anything fails (or commit()
// is never reached) the destructor removes the staging folder, so no
// half-written report is ever left behind.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace adrc::report {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StagedDir {
 public:
  // Throws OutputError if the target's parent does not exist or is not
  // writable, or the target exists and is not a directory.
  explicit StagedDir(std::filesystem::path target);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  // Writes a file below the staging folder (creating subfolders); throws
  // OutputError naming the file on any failure.
  void write(const std::string& relative, const std::string& content) const;

  // Replaces the target by the staging folder (an existing target is
  // renamed aside first, then removed).
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace adrc::report

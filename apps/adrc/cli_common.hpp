// What the study commands of apps/adrc share (study_command.hpp, robust): writing a
// result table, progress on stderr, and stopping on a signal.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

#include "adrc/studies/result_table.hpp"
#include "adrc/studies/kernel.hpp"

namespace cli {

// Writes the table as CSV and/or JSON, atomically; a path "-" is returned
// instead, for stdout.
std::string write_table(const adrc::studies::ResultTable& t, const std::string& csv, const std::string& json);

// One line per simulation on stderr (adrc run, reproduce): stdout stays the report.
void simulation_progress(std::size_t done, std::size_t total, const std::string& what);

// "1200/5000 points, 640 points/s, ETA 5.9 s" on stderr, at most once a second
// and at the end; `what` names the command and its unit ("sweep", "points").
std::function<void(std::size_t, std::size_t)> progress(const std::string& command, const std::string& unit);

// Set by SIGINT or SIGTERM once watch_signals() has run.
const std::atomic<bool>& cancel_flag();
void watch_signals();

// Runs a study of `points` points with o: only shard "K/N"'s range when
// `shard` is not empty, progress on stderr unless quiet, stopped by a signal
// (a Failure with kInterrupted: no result written).
struct StudyRun {
  const adrc::studies::StudyKernel& kind;  // its name and unit name the progress
  std::string shard;
  bool analysis = true, simulation = true, quiet = false;
};
adrc::studies::ResultTable run_study(
    const StudyRun& how, std::size_t points, adrc::studies::StudyOptions& o,
    const std::function<adrc::studies::ResultTable(const adrc::studies::StudyOptions&)>& run);

}  // namespace cli

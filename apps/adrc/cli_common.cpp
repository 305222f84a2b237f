#include "cli_common.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <utility>

#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/shard.hpp"
#include "command.hpp"

namespace cli {
namespace {

std::atomic<bool> g_cancel{false};
extern "C" void on_signal(int) { g_cancel.store(true); }

}  // namespace

std::string write_table(const adrc::studies::ResultTable& t, const std::string& csv, const std::string& json) {
  std::string out;
  for (const auto& [path, as_json] : {std::pair{csv, false}, std::pair{json, true}}) {
    if (path.empty()) continue;
    const std::string body = as_json ? adrc::studies::to_json(t).dump(2) + "\n" : adrc::studies::to_csv(t);
    if (path == "-")
      out += body;
    else
      adrc::scenario::write_text_file(path, body);
  }
  return out;
}

void simulation_progress(std::size_t done, std::size_t total, const std::string& what) {
  if (what == "done")
    std::cerr << "adrc: " << total << " simulations done\n";
  else
    std::cerr << "adrc: [" << done + 1 << "/" << total << "] " << what << "\n";
}

std::function<void(std::size_t, std::size_t)> progress(const std::string& command, const std::string& unit) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last = start;
  return [start, last, command, unit](std::size_t done, std::size_t total) mutable {
    const auto now = clock::now();
    if (done != total && now - last < std::chrono::seconds(1)) return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const char* u = unit.c_str();
    char buf[200];
    if (done == total)
      std::snprintf(buf, sizeof buf, "adrc: %s: %zu %s in %.3g s (%.4g %s/s)\n", command.c_str(), total, u, elapsed,
                    rate, u);
    else
      std::snprintf(buf, sizeof buf, "adrc: %s: %zu/%zu %s, %.4g %s/s, ETA %.3g s\n", command.c_str(), done, total, u,
                    rate, u, rate > 0 ? static_cast<double>(total - done) / rate : 0.0);
    std::cerr << buf << std::flush;
  };
}

const std::atomic<bool>& cancel_flag() { return g_cancel; }

void watch_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

adrc::studies::ResultTable run_study(
    const StudyRun& how, std::size_t points, adrc::studies::StudyOptions& o,
    const std::function<adrc::studies::ResultTable(const adrc::studies::StudyOptions&)>& run) {
  if (!how.shard.empty()) {
    const adrc::studies::Shard shard = adrc::studies::parse_shard(how.shard);
    const auto [first, last] = adrc::studies::shard_range(points, shard);
    o.shards = shard.count;
    o.first = first;
    o.last = last;
  }
  o.analysis = how.analysis;
  o.simulation = how.simulation;
  if (!how.quiet) o.progress = progress(std::string(how.kind.name), std::string(how.kind.unit));
  o.cancel = &cancel_flag();
  watch_signals();
  try {
    return run(o);
  } catch (const adrc::studies::StudyCancelled& e) {
    throw Failure(std::string(e.what()) + "; no result written", kInterrupted);
  }
}

}  // namespace cli

// The options every study over points shares (sweep, robust, tune, the worst
// case; the study engine of docs/architecture.md): which cases run, what is
// computed, the threads, the point range (a shard), progress, interruption and
// the cache of finished points.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace adrc::studies {

struct StudyOptions {
  std::string case_name;    // only this Gamma case ("": every case)
  std::string disturbance;  // only this disturbance case ("": every one)
  bool analysis = true;     // the loop columns
  bool simulation = true;   // the metric columns (needs [simulation])
  std::size_t jobs = 0;     // threads; 0: std::thread::hardware_concurrency()
  std::size_t first = 0, last = static_cast<std::size_t>(-1);  // the points [first, last) to run
  // Called after each point, serialized, with (points done, points to run).
  std::function<void(std::size_t, std::size_t)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set: stop; the study throws StudyCancelled
  std::string cache;  // a folder of finished points (point_cache.hpp): "" none
  // > 0: the run is one of this many shards (shard.hpp); the meta's "shards"
  // says so, and merge_tables refuses shards of different counts.
  std::size_t shards = 0;
};

class StudyCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace adrc::studies

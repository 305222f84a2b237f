// The study engine's one thread pool: adrc run's cells, a sweep's or a Monte
// Carlo's points. Each task is independent and deterministic, so the results
// do not depend on the threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace adrc::studies {

struct PoolRun {
  std::size_t jobs = 0;                       // threads; 0: std::thread::hardware_concurrency()
  const std::atomic<bool>* cancel = nullptr;  // set: no new task starts
  // Called after each task, serialized, with (tasks done, tasks).
  std::function<void(std::size_t, std::size_t)> progress;
};

// task(i) for every i < count on min(count, jobs) threads (the calling thread
// among them). An exception of a task does not stop the others; the one of
// the lowest i is rethrown after all have finished. Returns the tasks done
// (fewer than count only when cancelled).
std::size_t parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, const PoolRun& how = {});

}  // namespace adrc::studies

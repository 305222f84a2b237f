#include "adrc/studies/pool.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace adrc::studies {

std::size_t parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, const PoolRun& how) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto cancelled = [&] { return how.cancel && how.cancel->load(std::memory_order_relaxed); };
  const auto worker = [&] {
    for (std::size_t i; !cancelled() && (i = next.fetch_add(1)) < count;) {
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (how.progress) how.progress(done, count);
    }
  };
  const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = std::min(std::max<std::size_t>(count, 1), how.jobs ? how.jobs : hw);
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < jobs; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return done;
}

}  // namespace adrc::studies

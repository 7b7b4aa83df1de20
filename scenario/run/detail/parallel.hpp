#pragma once
// Scenario-layer internal: the one thread pool of suites and sweeps. Work items are
// indices taken in turn, so a slow item does not hold up the others, and each writes its
// result at its own index: the results do not depend on the thread count.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace quadsim::detail {

// Runs fn(k) for k in [0, count) on up to `jobs` threads (the caller's among them). After
// an exception no new index starts, and the one of the lowest index is rethrown.
template <class Fn>
void for_each_index(std::uint64_t count, int jobs, Fn&& fn) {
  std::atomic<std::uint64_t> next{0};
  std::mutex mutex;
  std::uint64_t failed_at = count;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::uint64_t k = next++; k < count; k = next++) {
      try {
        fn(k);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (k < failed_at) {
          failed_at = k;
          error = std::current_exception();
        }
        next = count;
      }
    }
  };
  const auto threads = static_cast<std::uint64_t>(std::max(1, jobs));
  std::vector<std::jthread> pool;
  for (std::uint64_t t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
  work();
  pool.clear();  // joins
  if (error) std::rethrow_exception(error);
}

}  // namespace quadsim::detail

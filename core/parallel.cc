#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace ingress {

namespace {

std::atomic<int> worker_override{0};

}  // namespace

int DefaultWorkerCount() {
  const int set = worker_override.load(std::memory_order_relaxed);
  if (set > 0) return set;
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
}

void SetDefaultWorkerCount(int workers) {
  worker_override.store(std::max(workers, 0), std::memory_order_relaxed);
}

void ParallelForRanges(int count, const std::function<void(int, int)>& fn, int workers) {
  if (count <= 0) return;
  const int threads = std::min(workers > 0 ? workers : DefaultWorkerCount(), count);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(fn, count * t / threads, count * (t + 1) / threads);
  }
  fn(0, count / threads);
  for (std::thread& worker : pool) worker.join();
}

}  // namespace ingress

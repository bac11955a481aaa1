#include "core/parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace ingress {

int DefaultWorkerCount() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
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

// Splits an index range over the machine's cores. Each slice is contiguous and the split depends
// only on the count and the number of workers, so callers that give each index its own state (a
// seed per row, a voxel per index) get results that do not depend on the thread count.
#ifndef INGRESS_CORE_PARALLEL_H_
#define INGRESS_CORE_PARALLEL_H_

#include <functional>

namespace ingress {

// The workers ParallelForRanges uses: the hardware's threads, at least 1 and at most 8, unless
// SetDefaultWorkerCount said otherwise.
int DefaultWorkerCount();

// Sets what DefaultWorkerCount returns for the whole process (0: the hardware's again). For a
// test that checks a result does not depend on the number of cores, and for a caller that was
// given fewer cores than the machine has.
void SetDefaultWorkerCount(int workers);

// Runs fn(begin, end) over [0, count) in `workers` contiguous slices (workers <= 0: the default),
// the first on the calling thread; returns when all are done.
void ParallelForRanges(int count, const std::function<void(int, int)>& fn, int workers = 0);

}  // namespace ingress

#endif  // INGRESS_CORE_PARALLEL_H_

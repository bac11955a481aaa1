// Elapsed time for the timing fields of the results (never asserted in tests).
#ifndef INGRESS_CORE_STOPWATCH_H_
#define INGRESS_CORE_STOPWATCH_H_

#include <chrono>

namespace ingress {

using Clock = std::chrono::steady_clock;

inline double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace ingress

#endif  // INGRESS_CORE_STOPWATCH_H_

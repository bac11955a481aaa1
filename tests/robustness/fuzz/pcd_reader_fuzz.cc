// Fuzzes the PCD reader (our header check, then PCL's reader) with arbitrary file contents.
#include <pcl/common/point_tests.h>

#include "perception/cloud_io.h"
#include "tests/robustness/fuzz/fuzz_target.h"

INGRESS_FUZZ_TARGET(PcdReader) {
  const std::string path = InputAsFile(data, size, ".pcd");
  for (const bool drop : {true, false}) {
    auto xyz = perception::ReadPcdXyz(path, {drop});
    if (xyz.ok() && drop) {
      for (const auto& p : xyz.value().cloud) {
        if (!pcl::isFinite(p)) __builtin_trap();  // dropping non-finite points is the contract
      }
    }
  }
  (void)perception::ReadPcdXyzi(path);
  (void)perception::ReadPcdXyzl(path);
}

// The work of the whole scene perception grows at most linearly with the cloud: counted, not timed.
// The work probe (work_probe.cc) perceives the synthetic scene made 1, 3 and 9 times denser;
// callgrind counts the instructions executed inside PerceiveOnce, a count that is the same on every
// run of the same binary whatever else the machine is doing. The fixed costs (the rotated tables,
// the particle filters' iterations) are most of a small scene's work, so the test compares what the
// points add: from 3 to 9 copies (6 more) against from 1 to 3 (2 more) is 3 for linear work, a
// little more for n log n (sorting, k-d trees), and 9 for a quadratic step (a radius search whose
// neighbours grow with the density, a pairwise loop).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <regex>
#include <string>

#include "tests/support/temp_dir.h"

#ifndef INGRESS_WORK_PROBE
#error "the linear-work test needs INGRESS_WORK_PROBE"
#endif

namespace ingress {
namespace {

// Linear work gives 3; n log n over these sizes about 3.3; quadratic 9.
constexpr double kMostAdditionRatio = 4.0;

struct Count {
  std::uint64_t instructions = 0;
  std::string output;
};

// Instructions executed in PerceiveOnce for a scene `copies` times denser. One thread for
// FLANN's OpenMP, which otherwise spins a varying number of instructions while it waits.
Count Work(int copies) {
  testing::TempDir dir;
  const std::string command =
      "OMP_NUM_THREADS=1 valgrind --tool=callgrind --collect-atstart=no "
      "'--toggle-collect=*PerceiveOnce*' --callgrind-out-file=" +
      dir.File("callgrind.out") + " " + INGRESS_WORK_PROBE + " " + std::to_string(copies) + " >" +
      dir.File("out") + " 2>" + dir.File("err");
  const int status = std::system(command.c_str());
  Count count;
  count.output = testing::ReadFile(dir.File("out"));
  EXPECT_EQ(status, 0) << testing::ReadFile(dir.File("err"));
  std::smatch totals;
  const std::string profile = testing::ReadFile(dir.File("callgrind.out"));
  if (std::regex_search(profile, totals, std::regex(R"(\ntotals: (\d+))"))) {
    count.instructions = std::stoull(totals[1]);
  }
  EXPECT_GT(count.instructions, 0u) << "no totals in the callgrind profile";
  return count;
}

TEST(LinearWork, ThePerceptionOfADenserSceneCostsAtMostProportionallyMore) {
  const Count one = Work(1), three = Work(3), nine = Work(9);
  for (const Count* run : {&one, &three, &nine}) {
    EXPECT_NE(run->output.find("floor found"), std::string::npos) << run->output;
  }
  const auto count = [](const Count& c) { return static_cast<double>(c.instructions); };
  const double first_added = count(three) - count(one);  // 2 more copies
  const double then_added = count(nine) - count(three);  // 6 more copies
  std::printf(
      "instructions: 1 copy %.0f, 3 copies %.0f, 9 copies %.0f; "
      "added per copy %.0f then %.0f (ratio of the additions %.2f, linear 3)\n",
      count(one), count(three), count(nine), first_added / 2, then_added / 6,
      then_added / first_added);
  EXPECT_GT(first_added, 0);
  EXPECT_LE(then_added / first_added, kMostAdditionRatio);
  EXPECT_LE(count(nine), 9 * count(one));
}

}  // namespace
}  // namespace ingress

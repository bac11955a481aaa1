// `ingress submit` on a real Slurm (tests/support/local_slurm.h: munged, slurmctld and slurmd
// on loopback): a 4-scene scenario as 2 array tasks and a merge job whose merged metrics.csv is
// the local unsharded run's (timings aside), and a resubmission after one shard's scene was
// deleted that reruns that scene alone. Then `ingress tune --tasks` on the same cluster: the
// captures as one array, the (value, scene) pairs as another after it, and the sweep's report;
// the default value's table is the local run's.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/ingress_command.h"
#include "tests/support/local_slurm.h"
#include "tests/support/temp_dir.h"
#include "tests/support/untimed_csv.h"

namespace ingress {
namespace {

namespace fs = std::filesystem;
using testing::Ingress;
using testing::ReadFile;
using testing::UntimedCsv;

// Four golf-cart scenes with one Hokuyo view each, and a gate for the merge job to check. What is
// compared is the tables, not their accuracy: 20 frames make a rough model (its rectangle 3 to
// 16 cm off, each of the four found) at 4.3 CPU-s a capture against 7.6 with 40 frames, and the
// test takes 13 captures.
constexpr char kScenario[] = R"(name: slurm
seed: 12
count: 4
vehicles: [golf_cart]
pose: {x: [-0.5, 0.5], y: [-0.5, 0.5], yaw_deg: [0, 360]}
walkaround: {frames: 20}
sensors: [hokuyo]
views: {presets: [DriverSteering]}
gates:
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 0.5}
)";

// The merge job's id from `ingress submit`'s first line ("... merge job 7 after it").
std::string MergeJob(const std::string& printed) {
  std::smatch match;
  return std::regex_search(printed, match, std::regex("merge job ([0-9]+)")) ? match[1].str() : "";
}

TEST(SlurmSubmit, ShardsAndSweepsOnSlurmMergeIntoTheLocalTablesAndResubmitRunsOnlyWhatIsMissing) {
  testing::TempDir dir;
  const std::string scenario = dir.Write("slurm.yaml", kScenario);
  const std::string local = dir.File("local"), cluster = dir.File("cluster");
  const auto run = Ingress("run " + scenario + " --out " + local + " --workers 2", 900);
  ASSERT_EQ(run.exit_code, 0) << run.err;

  testing::LocalSlurm slurm;
  const std::string started = slurm.Start(/*cpus=*/2, /*memory_mb=*/4000);
  ASSERT_EQ(started, "");
  const std::string submit = "submit " + scenario + " --out " + cluster +
                             " --tasks 2 --cpus-per-task 1 --mem 1500 --time 30";
  const auto first = Ingress(submit, 60);
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  EXPECT_NE(first.out.find("tasks 1-2 of 2"), std::string::npos) << first.out;
  const std::string merge = MergeJob(first.out);
  ASSERT_FALSE(merge.empty()) << first.out;
  ASSERT_TRUE(slurm.WaitFor(merge, 900)) << slurm.Tail("slurmctld.log");
  const std::string merge_log = cluster + "/slurm/logs/merge.log";
  ASSERT_TRUE(fs::exists(cluster + "/metrics.csv"))
      << ReadFile(merge_log) << ReadFile(cluster + "/slurm/logs/shard-1.log");
  EXPECT_EQ(UntimedCsv(cluster + "/metrics.csv"), UntimedCsv(local + "/metrics.csv"));
  EXPECT_NE(ReadFile(merge_log).find("all 1 gates passed"), std::string::npos)
      << ReadFile(merge_log);
  EXPECT_FALSE(fs::exists(cluster + "/slurm/failed.txt"));

  // Shard 2 holds scenes 1 and 3 (index mod 2 = 1). Without scene 1, only task 2 runs, and only
  // scene 1 in it: the other scenes' results stay byte for byte.
  const std::string kept = ReadFile(cluster + "/shards/2/scenes/scene_0003/results.json");
  const std::string other = ReadFile(cluster + "/shards/1/scenes/scene_0000/results.json");
  fs::remove_all(cluster + "/shards/2/scenes/scene_0001");
  const auto again = Ingress(submit, 60);
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("tasks 2 of 2"), std::string::npos) << again.out;
  ASSERT_TRUE(slurm.WaitFor(MergeJob(again.out), 900));
  EXPECT_NE(ReadFile(cluster + "/slurm/logs/shard-2.log").find("1 finished before, 1 run now"),
            std::string::npos)
      << ReadFile(cluster + "/slurm/logs/shard-2.log");
  EXPECT_EQ(ReadFile(cluster + "/shards/2/scenes/scene_0003/results.json"), kept);
  EXPECT_EQ(ReadFile(cluster + "/shards/1/scenes/scene_0000/results.json"), other);
  EXPECT_EQ(UntimedCsv(cluster + "/metrics.csv"), UntimedCsv(local + "/metrics.csv"));

  // A sweep of two values (0.50 m is floor.z_max's default) over the 4 scenes: 3 capture tasks
  // (scenes 0 and 3, 1, 2), then 8 pairs over 3 tasks, each perceiving a block of them from the
  // shared captures, then the report.
  const std::string tuned = dir.File("tuned");
  const auto tune = Ingress("tune " + scenario + " --out " + tuned +
                                " --sweep floor.z_max=0.32,0.50 --tasks 3 --cpus-per-task 1 "
                                "--mem 1500 --time 30",
                            60);
  ASSERT_EQ(tune.exit_code, 0) << tune.out << tune.err;
  EXPECT_NE(tune.out.find("capture array job"), std::string::npos) << tune.out;
  EXPECT_NE(tune.out.find("then perceive array job"), std::string::npos) << tune.out;
  ASSERT_TRUE(slurm.WaitFor(MergeJob(tune.out), 900)) << slurm.Tail("slurmctld.log");
  const std::string tune_log = ReadFile(tuned + "/slurm/logs/merge.log");
  ASSERT_TRUE(fs::exists(tuned + "/tune.csv"))
      << tune_log << ReadFile(tuned + "/slurm/logs/capture-1.log")
      << ReadFile(tuned + "/slurm/logs/perceive-1.log");
  EXPECT_NE(tune_log.find("4 scenes: 4 finished before, 0 run now"), std::string::npos) << tune_log;
  EXPECT_NE(ReadFile(tuned + "/slurm/logs/perceive-2.log")
                .find("3 pairs: 0 finished before, 3 run now, 0 failed (captures read back, not "
                      "taken again: 2)"),
            std::string::npos)
      << ReadFile(tuned + "/slurm/logs/perceive-2.log");
  EXPECT_EQ(UntimedCsv(tuned + "/floor.z_max=0.5/metrics.csv"), UntimedCsv(local + "/metrics.csv"));
  EXPECT_EQ(UntimedCsv(tuned + "/floor.z_max=0.32/metrics.csv").size(),
            UntimedCsv(local + "/metrics.csv").size());
}

}  // namespace
}  // namespace ingress

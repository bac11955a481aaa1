// The Slurm scripts of `ingress submit` and `ingress tune --tasks`, run by bash outside Slurm
// (their #SBATCH lines are comments to it): the array task runs the shard it is given and records
// its exit status, and the merge job lists every task that failed or left no status, with its log,
// before merging anything. The binary they run is a recording script, so that each command line can
// be checked word for word; tests/tools/slurm_submit_test.cc runs them on a real Slurm.
#include "tools/slurm_scripts.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace ingress::tools {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::TempDir;

// A stand-in for the ingress binary that appends its arguments, one per line, to `log` and exits
// with `code`.
std::string Recorder(const TempDir& dir, const std::string& log, int code) {
  const std::string path = dir.Write(
      "recorder.sh", "#!/bin/bash\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> '" + log +
                         "'\necho --- >> '" + log + "'\nexit " + std::to_string(code) + "\n");
  chmod(path.c_str(), 0755);
  return path;
}

// Two arrays, as a tuning sweep submits: 3 shards of captures, then 2 of pairs.
SlurmJob Job(const TempDir& dir) {
  SlurmJob job;
  job.name = "cli";
  job.out = dir.File("batch");
  job.ingress = "/nonexistent/ingress";
  job.catalog = "/nonexistent/catalog";
  SlurmArray& first = job.arrays.emplace_back();
  first.stem = "capture";
  first.what = "shard K";
  first.tasks = 3;
  first.pending = {1, 2, 3};
  first.task_arguments = {"run",     "/s/it's.yaml", "--out", job.out + "/shards/{K}",
                          "--shard", "{K}/3"};
  first.cpus_per_task = 2;
  first.memory_mb = 3000;
  first.time_minutes = 61;
  SlurmArray& second = job.arrays.emplace_back();
  second.stem = "perceive";
  second.tasks = 2;
  second.pending = {1, 2};
  second.task_arguments = {"tune", "--shard", "{K}/2"};
  job.merge_commands = {{"report", job.out + "/shards/1", "--out", job.out}, {"gate", "x y"}};
  job.partition = "short";
  job.extra_options = {"--qos=low"};
  fs::create_directories(fs::path(job.out) / "slurm" / "status");
  fs::create_directories(fs::path(job.out) / "slurm" / "logs");
  return job;
}

// bash SCRIPT with the environment `env` (assignments), exit status.
int Bash(const std::string& env, const std::string& script, const std::string& output) {
  const std::string command = env + " bash " + script + " >" + output + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SlurmScripts, ArraySpecsAndQuoting) {
  EXPECT_EQ(ArraySpec({1, 2, 3}), "1-3");
  EXPECT_EQ(ArraySpec({2}), "2");
  EXPECT_EQ(ArraySpec({1, 3, 4, 5, 7, 9, 10}), "1,3-5,7,9-10");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote(""), "''");
}

TEST(SlurmScripts, TheArrayScriptAsksForWhatItWasGiven) {
  TempDir dir;
  SlurmJob job = Job(dir);
  job.arrays[0].pending = {1, 3};
  const std::string script = ArrayScript(job, job.arrays[0]);
  for (const std::string& line : std::vector<std::string>{
           "#SBATCH --array=1,3\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --mem=3000M\n",
           "#SBATCH --time=01:01:00\n", "#SBATCH --partition=short\n", "#SBATCH --qos=low\n",
           "#SBATCH --job-name=ingress-cli-capture\n",
           "#SBATCH --output=" + job.out + "/slurm/logs/capture-%a.log\n"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << script;
  }
  EXPECT_EQ(script.find("--account"), std::string::npos);
  EXPECT_EQ(ArrayScriptFile(job, job.arrays[0]), job.out + "/slurm/capture.sh");
  EXPECT_NE(ArrayScript(job, job.arrays[1]).find("#SBATCH --time=01:00:00\n"), std::string::npos);
}

TEST(SlurmScripts, ATaskRunsItsShardAndRecordsItsStatus) {
  TempDir dir;
  const SlurmJob job = Job(dir);
  const SlurmArray& array = job.arrays[0];
  const std::string script = dir.Write("array.sh", ArrayScript(job, array));
  const std::string log = dir.File("calls");
  EXPECT_EQ(Bash("SLURM_ARRAY_TASK_ID=2 INGRESS=" + Recorder(dir, log, 0), script, dir.File("out")),
            0)
      << ReadFile(dir.File("out"));
  EXPECT_EQ(ReadFile(log),
            "run\n/s/it's.yaml\n--out\n" + job.out + "/shards/2\n--shard\n2/3\n---\n");
  EXPECT_EQ(ReadFile(TaskStatusFile(job, array, 2)), "0\n");
  // A failing task records its status and exits with it.
  EXPECT_EQ(Bash("SLURM_ARRAY_TASK_ID=3 INGRESS=" + Recorder(dir, dir.File("calls3"), 7), script,
                 dir.File("out")),
            7);
  EXPECT_EQ(ReadFile(TaskStatusFile(job, array, 3)), "7\n");
}

TEST(SlurmScripts, TheMergeJobNamesEveryFailedTaskAndMergesNothing) {
  TempDir dir;
  const SlurmJob job = Job(dir);
  const SlurmArray &capture = job.arrays[0], &perceive = job.arrays[1];
  const std::string script = dir.Write("merge.sh", MergeScript(job));
  const std::string log = dir.File("calls");
  std::ofstream(TaskStatusFile(job, capture, 1)) << "0\n";
  std::ofstream(TaskStatusFile(job, capture, 2)) << "1\n";  // capture task 3: none (killed)
  std::ofstream(TaskStatusFile(job, perceive, 1)) << "0\n";
  std::ofstream(TaskStatusFile(job, perceive, 2)) << "2\n";
  EXPECT_EQ(Bash("INGRESS=" + Recorder(dir, log, 0), script, dir.File("out")), 1);
  const std::string failed = ReadFile(FailureRecord(job));
  EXPECT_EQ(failed.find("capture task 1"), std::string::npos) << failed;
  EXPECT_EQ(failed.find("perceive task 1"), std::string::npos) << failed;
  EXPECT_NE(failed.find("capture task 2: exit status 1; log " + TaskLog(job, capture, 2)),
            std::string::npos)
      << failed;
  EXPECT_NE(failed.find("capture task 3: no exit status"), std::string::npos) << failed;
  EXPECT_NE(failed.find(TaskLog(job, capture, 3)), std::string::npos) << failed;
  EXPECT_NE(failed.find("perceive task 2: exit status 2; log " + TaskLog(job, perceive, 2)),
            std::string::npos)
      << failed;
  EXPECT_NE(ReadFile(dir.File("out")).find("3 of 5 tasks failed"), std::string::npos)
      << ReadFile(dir.File("out"));
  EXPECT_FALSE(fs::exists(log));  // nothing merged

  // Once every task succeeded: the record goes, the merge commands run in order.
  std::ofstream(TaskStatusFile(job, capture, 2)) << "0\n";
  std::ofstream(TaskStatusFile(job, capture, 3)) << "0\n";
  std::ofstream(TaskStatusFile(job, perceive, 2)) << "0\n";
  EXPECT_EQ(Bash("INGRESS=" + Recorder(dir, log, 0), script, dir.File("out")), 0)
      << ReadFile(dir.File("out"));
  EXPECT_FALSE(fs::exists(FailureRecord(job)));
  EXPECT_EQ(ReadFile(log),
            "report\n" + job.out + "/shards/1\n--out\n" + job.out + "\n---\ngate\nx y\n---\n");
  // A merge command that fails fails the job, and the next one does not run.
  fs::remove(log);
  EXPECT_EQ(Bash("INGRESS=" + Recorder(dir, log, 1), script, dir.File("out")), 1);
  EXPECT_EQ(ReadFile(log).find("gate"), std::string::npos);
}

}  // namespace
}  // namespace ingress::tools

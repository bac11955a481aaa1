// `ingress run | report | gate | tune` as a user and a CI script see them: a real batch of
// simulated scenes, stopped with SIGINT (as Ctrl-C) and run again, and killed with SIGKILL and
// run again; the report's files; a gate that passes at the measured value and fails, naming the
// metric, when tightened past it, and a seat gate that a seat detector 10 cm off misses; a tuning
// sweep; and bad scenario files and options refused with their exit codes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/gates.h"
#include "scenarios/metrics_table.h"
#include "tests/support/ingress_command.h"
#include "tests/support/temp_dir.h"
#include "tests/support/untimed_csv.h"

namespace ingress {
namespace {

namespace fs = std::filesystem;
using testing::CommandRun;
using testing::Ingress;
using testing::TempDir;
using testing::UntimedCsv;

// Three golf-cart scenes with one Hokuyo view each: small enough for a test, real all the way.
constexpr char kScenario[] = R"(name: cli
seed: 8
count: 3
vehicles: [golf_cart]
pose: {x: [-0.5, 0.5], y: [-0.5, 0.5], yaw_deg: [0, 360]}
walkaround: {frames: 40}
sensors: [hokuyo]
views: {presets: [DriverSteering]}
gates:
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 1}
)";

// `ingress run SCENARIO --out OUT --workers 1` as a child process, its output in `log`.
pid_t StartRun(const std::string& scenario, const std::string& out, const std::string& log) {
  const pid_t child = fork();
  if (child == 0) {
    if (freopen(log.c_str(), "w", stdout) == nullptr ||
        freopen(log.c_str(), "a", stderr) == nullptr) {
      _exit(127);
    }
    execl(INGRESS_BINARY, INGRESS_BINARY, "run", scenario.c_str(), "--out", out.c_str(),
          "--workers", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  return child;
}

TEST(IngressRunTest, AStoppedRunResumesAndReportsAndGates) {
  TempDir dir;
  const std::string scenario = dir.Write("cli.yaml", kScenario);
  const std::string out = dir.File("batch");
  // Started as a child, stopped with SIGINT once its first scene is finished.
  const pid_t child = StartRun(scenario, out, dir.File("first.log"));
  ASSERT_GE(child, 0);
  const fs::path first = fs::path(out) / "scenes" / "scene_0000" / "results.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(first)) << testing::ReadFile(dir.File("first.log"));
  kill(child, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << testing::ReadFile(dir.File("first.log"));
  EXPECT_NE(testing::ReadFile(dir.File("first.log")).find("run the same command again"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(out) / "scenes" / "scene_0002" / "results.json"));
  const std::string finished = testing::ReadFile(first.string());

  const CommandRun again = Ingress("run " + scenario + " --out " + out);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("3 scenes: "), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("0 finished before"), std::string::npos) << again.out;
  EXPECT_EQ(testing::ReadFile(first.string()), finished);  // not redone
  for (const char* file : {"report.md", "metrics.csv", "batch.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  }
  EXPECT_TRUE(fs::exists(fs::path(out) / "scenes" / "scene_0001" / "figures" / "model.png"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "scenes" / "scene_0001" / "figures" /
                         "DriverSteering_hokuyo.png"));
  const std::string report = testing::ReadFile(out + "/report.md");
  EXPECT_NE(report.find("## Summary\n\n**Gates: 1 of 1 passed.**"), std::string::npos) << report;
  EXPECT_NE(report.find("| Steering wheel: centre error, mm |"), std::string::npos) << report;
  EXPECT_NE(testing::ReadFile(out + "/report.md").find("## Accuracy per part and sensor"),
            std::string::npos);

  // The gate from the scenario passes; each gate tightened past the measured value fails.
  const CommandRun gate = Ingress("gate " + out);
  EXPECT_EQ(gate.exit_code, 0) << gate.out << gate.err;
  auto collected = scenarios::CollectRows({out});
  ASSERT_TRUE(collected.ok());
  const double height = scenarios::Compute(
      scenarios::Statistic::kMax,
      scenarios::SelectValues(collected.value().rows, scenarios::Metric::kFloorHeightError,
                              scenarios::SensorFilter("any")));
  ASSERT_TRUE(std::isfinite(height));
  // Every digit the margin needs: std::to_string keeps six decimals, which rounds a floor error
  // of a few tenths of a millimetre by more than 0.01 % of it.
  auto exact = [](double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
  };
  const std::string at = exact(height * 1.0001), past = exact(height * 0.9);
  const std::string passes = dir.Write(
      "pass.yaml", "gates:\n  - {metric: floor_height_error_m, statistic: max, max: " + at + "}\n");
  const std::string fails =
      dir.Write("fail.yaml",
                "gates:\n  - {metric: vehicle_found, statistic: rate, min: 1}\n"
                "  - {metric: floor_height_error_m, statistic: max, max: " +
                    past + "}\n");
  EXPECT_EQ(Ingress("gate " + out + " --gates " + passes).exit_code, 0);
  const CommandRun missed = Ingress("gate " + out + " --gates " + fails);
  EXPECT_EQ(missed.exit_code, 1);
  EXPECT_NE(missed.out.find("MISS  max floor_height_error_m"), std::string::npos) << missed.out;
  EXPECT_NE(missed.out.find("pass  rate vehicle_found"), std::string::npos) << missed.out;
  EXPECT_NE(missed.err.find("1 of 2 gates missed"), std::string::npos) << missed.err;

  // A seat detector broken by 10 cm: the same batch with every row's seat front 0.1 m further
  // from the truth (what such a detector grades as) misses the seat's gate, naming it, and no
  // other.
  const std::string broken = dir.File("broken");
  fs::copy(out, broken, fs::copy_options::recursive);
  int shifted = 0;
  for (const auto& scene : fs::directory_iterator(fs::path(broken) / "scenes")) {
    const fs::path file = scene.path() / "results.json";
    nlohmann::json doc = nlohmann::json::parse(testing::ReadFile(file.string()));
    for (nlohmann::json& row : doc["rows"]) {
      nlohmann::json& metrics = row["metrics"];
      if (!metrics.contains("seat_front_error_m")) continue;
      metrics["seat_front_error_m"] = metrics["seat_front_error_m"].get<double>() + 0.1;
      ++shifted;
    }
    std::ofstream(file) << doc.dump(2);
  }
  ASSERT_GT(shifted, 0);
  const double seat_front = scenarios::Compute(
      scenarios::Statistic::kMedian,
      scenarios::SelectValues(collected.value().rows, scenarios::Metric::kSeatFrontError,
                              scenarios::SensorFilter("any")));
  const std::string seat_gates = dir.Write(
      "seat.yaml", "gates:\n  - {metric: seat_front_error_m, statistic: median, max: " +
                       exact(seat_front * 1.5 + 0.01) + "}\n" +
                       "  - {metric: floor_height_error_m, statistic: max, max: " + at + "}\n");
  EXPECT_EQ(Ingress("gate " + out + " --gates " + seat_gates).exit_code, 0);
  const CommandRun seat_missed = Ingress("gate " + broken + " --gates " + seat_gates);
  EXPECT_EQ(seat_missed.exit_code, 1);
  EXPECT_NE(seat_missed.out.find("MISS  median seat_front_error_m"), std::string::npos)
      << seat_missed.out;
  EXPECT_NE(seat_missed.out.find("pass  max floor_height_error_m"), std::string::npos)
      << seat_missed.out;

  // A report merged from the batch equals the batch's own table.
  const CommandRun merged = Ingress("report " + out + " --out " + dir.File("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(testing::ReadFile(dir.File("merged/metrics.csv")),
            testing::ReadFile(out + "/metrics.csv"));

  // Killed outright (SIGKILL: no chance to stop cleanly) at a moment drawn with a fixed seed,
  // inside the first or the second scene, then run again: the same table, timings aside.
  const std::string killed = dir.File("killed");
  std::mt19937 rng(5);
  const int delay_ms = std::uniform_int_distribution<int>(2000, 12000)(rng);
  const pid_t victim = StartRun(scenario, killed, dir.File("killed.log"));
  ASSERT_GE(victim, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(victim, SIGKILL);
  ASSERT_EQ(waitpid(victim, &status, 0), victim);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill, after " << delay_ms << " ms";
  const CommandRun after_kill = Ingress("run " + scenario + " --out " + killed);
  ASSERT_EQ(after_kill.exit_code, 0) << after_kill.err;
  EXPECT_EQ(UntimedCsv(killed + "/metrics.csv"), UntimedCsv(out + "/metrics.csv"));
}

TEST(IngressRunTest, ATuningSweepMarksTheBestValue) {
  TempDir dir;
  const std::string scenario = dir.Write(
      "one.yaml",
      std::string(kScenario).replace(std::string(kScenario).find("count: 3"), 8, "count: 1"));
  const std::string command = "tune " + scenario + " --out " + dir.File("tune") +
                              " --sweep floor.z_max=0.20,0.40 --objective floor_found:rate";
  const CommandRun tune = Ingress(command);
  ASSERT_EQ(tune.exit_code, 0) << tune.err;
  const std::string csv = testing::ReadFile(dir.File("tune/tune.csv"));
  EXPECT_EQ(csv.rfind("floor.z_max,objective,", 0), 0u) << csv;
  EXPECT_NE(csv.find(",best\n"), std::string::npos) << csv;
  // A slice up to 0.20 m cannot hold the golf cart's floor at 0.28 m: 0.40 is best.
  EXPECT_NE(csv.find("\n0.4,1,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(dir.File("tune/tune.png")));
  EXPECT_TRUE(fs::exists(dir.File("tune/floor.z_max=0.2/metrics.csv")));
  // One capture, perceived with both values.
  EXPECT_TRUE(fs::exists(dir.File("tune/captures/scenes/scene_0000/clouds/walkaround.pcd")));
  // Its results deleted, a value is perceived again from the capture, not captured again.
  const auto table = UntimedCsv(dir.File("tune/tune.csv"));
  const auto value_table = UntimedCsv(dir.File("tune/floor.z_max=0.2/metrics.csv"));
  const std::string capture = dir.File("tune/captures/scenes/scene_0000/clouds/walkaround.pcd");
  const auto captured_at = fs::last_write_time(capture);
  fs::remove(dir.File("tune/floor.z_max=0.2/scenes/scene_0000/results.json"));
  const CommandRun again = Ingress(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("1 run now, 0 failed (captures read back, not taken again: 1)"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(fs::last_write_time(capture), captured_at);
  EXPECT_EQ(UntimedCsv(dir.File("tune/tune.csv")), table);
  EXPECT_EQ(UntimedCsv(dir.File("tune/floor.z_max=0.2/metrics.csv")), value_table);

  // In stages, as a cluster runs it: the captures, then each (value, scene) pair from them, then
  // the report: the same table. Perceiving before the captures fails and writes nothing.
  const std::string staged = "tune " + scenario + " --out " + dir.File("staged") +
                             " --sweep floor.z_max=0.20,0.40 --objective floor_found:rate";
  const CommandRun early = Ingress(staged + " --stage perceive --shard 1/2");
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_NE(early.err.find("no whole capture"), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(dir.File("staged/floor.z_max=0.2/scenes/scene_0000/results.json")));
  const CommandRun captured = Ingress(staged + " --stage capture");
  ASSERT_EQ(captured.exit_code, 0) << captured.err;
  EXPECT_TRUE(fs::exists(dir.File("staged/captures/scenes/scene_0000/capture.json")));
  EXPECT_FALSE(fs::exists(dir.File("staged/floor.z_max=0.2/scenes/scene_0000/results.json")));
  for (const char* shard : {"1/2", "2/2"}) {
    const CommandRun pair = Ingress(staged + " --stage perceive --shard " + shard);
    ASSERT_EQ(pair.exit_code, 0) << pair.err;
    EXPECT_NE(pair.out.find("1 pairs: 0 finished before, 1 run now"), std::string::npos)
        << pair.out;
  }
  const CommandRun report = Ingress(staged);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_NE(report.out.find("1 scenes: 1 finished before, 0 run now"), std::string::npos)
      << report.out;
  EXPECT_EQ(UntimedCsv(dir.File("staged/tune.csv")), UntimedCsv(dir.File("tune/tune.csv")));
  for (const char* value : {"floor.z_max=0.2", "floor.z_max=0.4"}) {
    EXPECT_EQ(UntimedCsv(dir.File("staged/") + value + "/metrics.csv"),
              UntimedCsv(dir.File("tune/") + value + "/metrics.csv"))
        << value;
  }

  EXPECT_EQ(
      Ingress("tune " + scenario + " --out " + dir.File("t2") + " --sweep floor.z_max=x").exit_code,
      2);
  EXPECT_EQ(Ingress("tune " + scenario + " --out " + dir.File("t2") + " --sweep no.such_key=1,2")
                .exit_code,
            2);
}

// The bytes of every file in `folder`/clouds, by name.
std::map<std::string, std::string> Clouds(const fs::path& folder) {
  std::map<std::string, std::string> clouds;
  for (const auto& entry : fs::directory_iterator(folder / "clouds")) {
    if (entry.path().extension() != ".pcd") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    clouds[entry.path().filename().string()] = bytes.str();
  }
  return clouds;
}

// `ingress capture` is the runner's capture alone: a scene of a scenario file, and the same scene
// described on the command line, give the same bytes as `ingress run` wrote for it.
TEST(IngressRunTest, CaptureAndRunGiveTheSameClouds) {
  TempDir dir;
  const std::string scenario = dir.Write("one.yaml", R"(name: one
seed: 21
count: 1
vehicles: [golf_cart]
walkaround: {frames: 12}
sensors: [xtion, hokuyo]
views: {presets: [DriverSteering]}
)");
  const CommandRun run = Ingress("run " + scenario + " --out " + dir.File("run") + " --workers 1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandRun from_file = Ingress("capture --scenario " + scenario +
                                       " --scene 0 --walkaround --out " + dir.File("file"));
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  const CommandRun from_line = Ingress(
      "capture golf_cart --seed 21 --view DS --sensor both --walkaround --frames 12 --out " +
      dir.File("line"));
  ASSERT_EQ(from_line.exit_code, 0) << from_line.err;

  const auto ran = Clouds(fs::path(dir.File("run")) / "scenes" / "scene_0000");
  ASSERT_EQ(ran.size(), 5u);  // the walkaround, and each sensor's cloud and labels
  for (const char* folder : {"file", "line"}) {
    SCOPED_TRACE(folder);
    const auto captured = Clouds(dir.File(folder));
    // The capture also writes each view's noise-free cloud.
    EXPECT_EQ(captured.size(), ran.size() + 2);
    for (const auto& [name, bytes] : ran) {
      ASSERT_EQ(captured.count(name), 1u) << name;
      EXPECT_TRUE(captured.at(name) == bytes) << name << " differs";
    }
  }
  // A simulation key on the command line reaches the sensors: in sunlight the Xtion sees nothing.
  const CommandRun sunny = Ingress(
      "capture golf_cart --seed 21 --view DS --sensor xtion --set "
      "xtion.sunlight=true --out " +
      dir.File("sun"));
  ASSERT_EQ(sunny.exit_code, 0) << sunny.err;
  EXPECT_NE(Clouds(dir.File("sun")).at("DriverSteering_xtion.pcd"),
            Clouds(dir.File("line")).at("DriverSteering_xtion.pcd"));
  const CommandRun bad = Ingress("capture golf_cart --set floor.z_max=0.3 --out " + dir.File("x"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("not a setting of the simulated sensors"), std::string::npos) << bad.err;
}

TEST(IngressRunTest, BadScenariosAndOptionsAreRefused) {
  for (const char* help :
       {"run --help", "report --help", "gate --help", "tune --help", "submit --help"}) {
    const CommandRun run = Ingress(help);
    EXPECT_EQ(run.exit_code, 0) << help;
    EXPECT_NE(run.out.find("Usage:"), std::string::npos) << help;
  }
  EXPECT_EQ(Ingress("run").exit_code, 2);  // no scenario, no --out
  TempDir dir;
  const std::string typo = dir.Write("typo.yaml", "name: x\ncount: 2\nvehicle: [golf_cart]\n");
  const CommandRun run = Ingress("run " + typo + " --out " + dir.File("o"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(typo + ":3: unknown key 'vehicle'"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir.File("o")));
  const std::string perception = dir.Write("p.yaml", "name: x\nperception: {floor.z_max: high}\n");
  const CommandRun bad_set = Ingress("run " + perception + " --out " + dir.File("o"));
  EXPECT_EQ(bad_set.exit_code, 1);
  EXPECT_NE(bad_set.err.find(perception + ": perception: "), std::string::npos) << bad_set.err;
  const std::string missing = dir.Write("missing.yaml", "name: x\nvehicles: [carts/mine.yaml]\n");
  const CommandRun no_vehicle = Ingress("run " + missing + " --out " + dir.File("o"));
  EXPECT_EQ(no_vehicle.exit_code, 1);
  EXPECT_NE(no_vehicle.err.find("vehicles: '" + dir.File("carts/mine.yaml") + "' is not a file"),
            std::string::npos)
      << no_vehicle.err;
  EXPECT_EQ(no_vehicle.err.find("not a batch folder"), std::string::npos) << no_vehicle.err;
  const std::string ok = dir.Write("ok.yaml", kScenario);
  EXPECT_EQ(Ingress("run " + ok + " --out " + dir.File("o") + " --shard 3/2").exit_code, 2);
  EXPECT_EQ(Ingress("run " + ok + " --out " + dir.File("o") + " --shard x").exit_code, 2);
  // Slurm: more tasks than scenes, and Slurm options without --tasks (tune would run here).
  const CommandRun too_many = Ingress("submit " + ok + " --out " + dir.File("o") + " --tasks 4");
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_NE(too_many.err.find("has 3 scenes"), std::string::npos) << too_many.err;
  EXPECT_EQ(Ingress("tune " + ok + " --out " + dir.File("o") + " --sweep floor.z_max=0.4 --dry-run")
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(dir.File("o")));
  EXPECT_EQ(Ingress("run " + dir.File("none.yaml") + " --out " + dir.File("o")).exit_code, 1);
  EXPECT_EQ(Ingress("gate " + dir.path().string()).exit_code, 2);    // no batch.json: --gates
  EXPECT_EQ(Ingress("report " + dir.path().string()).exit_code, 1);  // not a batch folder
}

}  // namespace
}  // namespace ingress

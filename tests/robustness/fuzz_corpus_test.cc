// Every fuzz target run on every file of its corpus (tests/robustness/corpus/NAME/): the seeds a
// fuzzing run starts from, and each input a fuzzer once crashed on, kept as a regression test
// (tools/run fuzz tells where it saved one). A target has no result to compare: the test is that
// it returns, under the sanitizer pass without an invalid access, leak or undefined behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

#ifndef INGRESS_SOURCE_DIR
#error "the corpus test needs INGRESS_SOURCE_DIR"
#endif

namespace ingress::fuzz {
void PcdReader(const std::uint8_t* data, std::size_t size);
void ConfigYaml(const std::uint8_t* data, std::size_t size);
void ScenarioYaml(const std::uint8_t* data, std::size_t size);
void VehicleYaml(const std::uint8_t* data, std::size_t size);
void TruthJson(const std::uint8_t* data, std::size_t size);
void Perception(const std::uint8_t* data, std::size_t size);
void ViewRegistration(const std::uint8_t* data, std::size_t size);

namespace {

struct Target {
  const char* corpus;
  void (*run)(const std::uint8_t*, std::size_t);
};

class FuzzCorpus : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzCorpus, EveryInputReturns) {
  const std::filesystem::path folder =
      std::filesystem::path(INGRESS_SOURCE_DIR) / "tests/robustness/corpus" / GetParam().corpus;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << folder << " holds no seed";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::string bytes = testing::ReadFile(file.string());
    ASSERT_FALSE(bytes.empty());
    GetParam().run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Targets, FuzzCorpus,
    ::testing::Values(Target{"pcd_reader", PcdReader}, Target{"config_yaml", ConfigYaml},
                      Target{"scenario_yaml", ScenarioYaml}, Target{"vehicle_yaml", VehicleYaml},
                      Target{"truth_json", TruthJson}, Target{"perception", Perception},
                      Target{"view_registration", ViewRegistration}),
    [](const auto& target) { return std::string(target.param.corpus); });

}  // namespace
}  // namespace ingress::fuzz

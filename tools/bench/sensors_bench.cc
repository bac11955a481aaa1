// The simulated sensors at the paper's settings, on the golf cart, and its walkaround model:
//   tools/run bench --benchmark_filter=Xtion
#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

#include "models/vehicle_truth.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/tsdf_volume.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
#include "sim/depth_renderer.h"
#include "tools/bench/golf_cart_scene.h"

namespace {

using namespace ingress;

// Beside the cart on the passenger side at head height, looking down at the floor.
const Eigen::Isometry3d kPassengerSidePose =
    Eigen::Translation3d(0.2, -1.6, 1.3) *
    Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
    Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY());

void BM_DepthRender(benchmark::State& state) {
  bench::GolfCartScene& s = bench::SharedGolfCartScene();
  s.world->SetSensorPose(kPassengerSidePose);
  for (auto _ : state) {
    auto image = s.renderer->Render();
    benchmark::DoNotOptimize(image.value().depth.data());
  }
}
BENCHMARK(BM_DepthRender)->Unit(benchmark::kMillisecond);

void BM_XtionFrameAllEffects(benchmark::State& state) {
  bench::GolfCartScene& s = bench::SharedGolfCartScene();
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto frame = xtion.Capture(*s.world, *s.renderer, kPassengerSidePose, seed++);
    benchmark::DoNotOptimize(frame.value().cloud.points.data());
  }
}
BENCHMARK(BM_XtionFrameAllEffects)->Unit(benchmark::kMillisecond);

// One full sweep (-45 to +45 deg at 10 deg/s peak: 566 scans of 721 kept beams) with noise and
// mixed pixels, from beside the cart.
void BM_HokuyoSweepAllEffects(benchmark::State& state) {
  bench::GolfCartScene& s = bench::SharedGolfCartScene();
  const sensors_sim::HokuyoSimulator hokuyo{sensors_sim::HokuyoConfig{}};
  const Eigen::Isometry3d head = Eigen::Translation3d(0.2, -1.8, 1.3) *
                                 Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  std::uint64_t seed = 0;
  std::size_t beams = 0;
  for (auto _ : state) {
    const sensors_sim::HokuyoSweep sweep = hokuyo.Sweep(*s.world, head, seed++);
    beams += sweep.beams_cast;
    benchmark::DoNotOptimize(sweep.cloud.points.data());
  }
  state.counters["beams_per_second"] =
      benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HokuyoSweepAllEffects)->Unit(benchmark::kMillisecond);

// One walkaround frame fused into a volume of the walkaround's size (the cart's footprint and the
// walkaround's margin around it, its voxels and truncation), and the fused surface extracted: the
// two volume passes the walkaround makes for each frame (TsdfVolume::Integrate, ExtractSurface).
struct FusedFrame {
  FusedFrame() {
    bench::GolfCartScene& s = bench::SharedGolfCartScene();
    const sensors_sim::WalkaroundConfig config;
    pose = sensors_sim::WalkaroundPath(s.truth, s.scene.placement, config)[10];
    const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
    depth = sensors_sim::DepthFromOrganizedCloud(
        xtion.Capture(*s.world, *s.renderer, pose, 3).value().cloud);
    camera = s.renderer->camera();
    bounds = sensors_sim::FusionBounds(*s.world, s.truth, s.scene.placement, config);
    tsdf = config.tsdf;
  }
  Eigen::Isometry3d pose;
  std::vector<float> depth;
  sim::PinholeCamera camera;
  sensors_sim::VolumeBounds bounds;
  sensors_sim::TsdfConfig tsdf;
};

void BM_TsdfIntegrate(benchmark::State& state) {
  static const FusedFrame frame;
  auto volume = sensors_sim::TsdfVolume::Create(frame.bounds, frame.tsdf);
  for (auto _ : state) volume.value().Integrate(frame.depth, frame.camera, frame.pose);
  state.counters["voxels"] =
      static_cast<double>(volume.value().nx()) * volume.value().ny() * volume.value().nz();
}
BENCHMARK(BM_TsdfIntegrate)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_TsdfExtractSurface(benchmark::State& state) {
  static const FusedFrame frame;
  auto volume = sensors_sim::TsdfVolume::Create(frame.bounds, frame.tsdf);
  for (int k = 0; k < 3; ++k) volume.value().Integrate(frame.depth, frame.camera, frame.pose);
  std::size_t points = 0;
  for (auto _ : state) points = volume.value().ExtractSurface(1).size();
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_TsdfExtractSurface)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

// The walkaround model of the golf cart at the defaults (100 frames: render, Xtion noise, ICP
// tracking, TSDF fusion, the pose graph, final extraction), in CPU seconds of the whole process
// (its loops run on every core), with its stages' wall-clock milliseconds (WalkaroundTiming) as
// counters. Issue 35's target for a whole scene: 5 CPU-s.
void BM_Walkaround100Frames(benchmark::State& state) {
  bench::GolfCartScene& s = bench::SharedGolfCartScene();
  const models::VehicleTruth& truth = s.truth;
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  const sensors_sim::WalkaroundConfig config;
  std::uint64_t seed = 0;
  double drift = 0;
  for (auto _ : state) {
    auto model = sensors_sim::CaptureWalkaround(
        *s.world, sensors_sim::XtionDepthCamera(xtion, *s.world, *s.renderer), truth,
        s.scene.placement, config, seed++);
    drift = sensors_sim::FinalDrift(model.value().frames).tracked;
    const sensors_sim::WalkaroundTiming& t = model.value().timing;
    state.counters["frames_ms"] = t.frames_ms;
    state.counters["surface_ms"] = t.surface_ms;
    state.counters["tracking_ms"] = t.tracking_ms;
    state.counters["fusion_ms"] = t.fusion_ms;
    state.counters["pose_graph_ms"] = t.pose_graph_ms;
    state.counters["output_ms"] = t.output_ms;
    benchmark::DoNotOptimize(model.value().cloud.points.data());
  }
  state.counters["final_drift_mm"] = drift * 1000;
}
BENCHMARK(BM_Walkaround100Frames)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

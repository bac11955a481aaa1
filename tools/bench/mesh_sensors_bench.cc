// The Hokuyo on a mesh vehicle (the golf cart triangulated, more than 100,000 triangles) through
// Embree's BVH, and the same rays through MuJoCo's mj_ray on the mesh for comparison:
//   tools/run bench --benchmark_filter=Mesh
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <numbers>
#include <random>

#include "models/catalog.h"
#include "models/mesh_export.h"
#include "sensors_sim/hokuyo.h"
#include "sim/sim_world.h"

namespace {

using namespace ingress;

// The golf cart with `segments` facets around every round part, in its own world; null (and the
// benchmark skipped with the reason) when it cannot be made.
std::unique_ptr<sim::SimWorld> MeshGolfCart(int segments, benchmark::State& state) {
  auto catalog = models::LoadCatalog(models::DefaultCatalogDirectory());
  if (!catalog.ok()) {
    state.SkipWithError(catalog.error().Message().c_str());
    return nullptr;
  }
  sim::SceneDescription scene;
  scene.vehicle = models::TriangulatedVehicle(
      models::BuildVehicle(models::FindVehicle(catalog.value(), "golf_cart").value().spec),
      segments);
  auto world = sim::SimWorld::Create(scene);
  if (!world.ok()) {
    state.SkipWithError(world.error().Message().c_str());
    return nullptr;
  }
  return std::move(world).value();
}

const Eigen::Isometry3d kHead = Eigen::Translation3d(0.2, -1.8, 1.3) *
                                Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());

// A full sweep (566 scans of 721 kept beams, noise and mixed pixels), as BM_HokuyoSweepAllEffects
// on the parametric cart.
void BM_HokuyoSweepMeshVehicle(benchmark::State& state) {
  const auto world = MeshGolfCart(static_cast<int>(state.range(0)), state);
  if (!world) return;
  const sensors_sim::HokuyoSimulator hokuyo{sensors_sim::HokuyoConfig{}};
  std::uint64_t seed = 0;
  std::size_t beams = 0;
  for (auto _ : state) {
    const sensors_sim::HokuyoSweep sweep = hokuyo.Sweep(*world, kHead, seed++);
    beams += sweep.beams_cast;
    benchmark::DoNotOptimize(sweep.cloud.points.data());
  }
  state.counters["triangles"] = static_cast<double>(world->mesh_triangles());
  state.counters["beams_per_second"] =
      benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HokuyoSweepMeshVehicle)->Arg(48)->Arg(96)->Arg(160)->Unit(benchmark::kMillisecond);

// Rays from the laser's position at the vehicle, one per iteration: through Embree (CastRay) or
// through mj_ray on the mesh geoms (what the laser would cost without the BVH).
std::vector<Eigen::Vector3d> Directions() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 1024; ++k) {
    directions.push_back(
        (kHead.rotation() * Eigen::Vector3d(1, angle(rng), angle(rng) - 0.3)).normalized());
  }
  return directions;
}

void BM_MeshRayEmbree(benchmark::State& state) {
  const auto world = MeshGolfCart(static_cast<int>(state.range(0)), state);
  if (!world) return;
  const std::vector<Eigen::Vector3d> directions = Directions();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        world->CastRay(kHead.translation(), directions[k++ % directions.size()]).distance);
  }
  state.counters["triangles"] = static_cast<double>(world->mesh_triangles());
}
BENCHMARK(BM_MeshRayEmbree)->Arg(96);

void BM_MeshRayMujoco(benchmark::State& state) {
  const auto world = MeshGolfCart(static_cast<int>(state.range(0)), state);
  if (!world) return;
  const std::vector<Eigen::Vector3d> directions = Directions();
  const mjtByte meshes_only[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  std::size_t k = 0;
  int geom = -1;
  for (auto _ : state) {
    const Eigen::Vector3d& d = directions[k++ % directions.size()];
    benchmark::DoNotOptimize(mj_ray(world->model(), world->data(), kHead.translation().data(),
                                    d.data(), meshes_only, 1, -1, &geom));
  }
  state.counters["triangles"] = static_cast<double>(world->mesh_triangles());
}
BENCHMARK(BM_MeshRayMujoco)->Arg(96);

}  // namespace

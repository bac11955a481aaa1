// The benchmarks' scene: the catalog golf cart at the origin, rendered (MuJoCo, OSMesa), with its
// truth. Built once for every benchmark of the program (the first that needs it pays); a failure
// here is a broken install, so value() asserts.
#ifndef INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_
#define INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_

#include <memory>

#include "models/catalog.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "sim/depth_renderer.h"

namespace ingress::bench {

struct GolfCartScene {
  GolfCartScene() {
    auto catalog = models::LoadCatalog(models::DefaultCatalogDirectory());
    scene.vehicle =
        models::BuildVehicle(models::FindVehicle(catalog.value(), "golf_cart").value().spec);
    truth = models::ComputeTruth(scene.vehicle.spec);
    world = std::move(sim::SimWorld::Create(scene)).value();
    context = std::move(sim::OffscreenContext::Create(640, 480)).value();
    renderer = std::move(sim::DepthRenderer::Create(*world, *context)).value();
  }
  sim::SceneDescription scene;
  models::VehicleTruth truth;
  std::unique_ptr<sim::SimWorld> world;
  std::unique_ptr<sim::OffscreenContext> context;
  std::unique_ptr<sim::DepthRenderer> renderer;
};

inline GolfCartScene& SharedGolfCartScene() {
  static GolfCartScene scene;
  return scene;
}

}  // namespace ingress::bench

#endif  // INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_

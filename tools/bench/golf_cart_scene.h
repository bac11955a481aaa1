// The benchmarks' scene: the catalog golf cart at the origin, rendered (MuJoCo, OSMesa), with its
// truth. Built once for every benchmark of the program (the first that needs it pays); a failure
// here is a broken install, so value() asserts.
#ifndef INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_
#define INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_

#include <memory>
#include <optional>
#include <vector>

#include "models/catalog.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_truth.h"
#include "perception/ground.h"
#include "perception/scene_vehicle.h"
#include "perception/view_registration.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"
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

// The golf cart's 100-frame walkaround model, the vehicle found in it, and its four preset Xtion
// views rectified from the true head pose; built once.
struct GolfCartViews {
  GolfCartViews() {
    GolfCartScene& s = SharedGolfCartScene();
    const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
    const auto model = sensors_sim::CaptureWalkaround(*s.world, *s.renderer, xtion, s.truth,
                                                      s.scene.placement, {}, 1);
    found = perception::FindSceneVehicle(model.value().cloud, config).value();
    target = std::make_unique<perception::RegistrationTarget>(
        perception::RegistrationTarget::FromScene(*found, config).value());
    for (const sensors_sim::ViewPreset preset : sensors_sim::kAllViews) {
      const Eigen::Isometry3d head = sensors_sim::PresetPose(preset, s.truth, s.scene.placement);
      const auto frame = xtion.Capture(*s.world, *s.renderer, head, 7);
      const sensors_sim::HeadReport report = sensors_sim::ReportHead(head, {0, 0}, 1);
      views.push_back(perception::RectifyView(frame.value().cloud,
                                              {report.height, report.pitch, report.roll},
                                              config.ground)
                          .value());
    }
  }
  perception::Config config;
  std::optional<perception::SceneVehicle> found;
  std::unique_ptr<perception::RegistrationTarget> target;
  std::vector<perception::RectifiedCloud> views;
};

inline GolfCartViews& SharedGolfCartViews() {
  static GolfCartViews views;
  return views;
}

}  // namespace ingress::bench

#endif  // INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_

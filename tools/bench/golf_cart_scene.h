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
#include "perception/pipeline.h"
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

// The golf cart's 100-frame walkaround model perceived (perception::PerceiveModel), and its four
// preset Xtion views as captured (with the head report) and rectified from it; built once.
struct GolfCartViews {
  GolfCartViews() {
    GolfCartScene& s = SharedGolfCartScene();
    const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
    const auto walkaround = sensors_sim::CaptureWalkaround(
        *s.world, sensors_sim::XtionDepthCamera(xtion, *s.world, *s.renderer), s.truth,
        s.scene.placement, {}, 1);
    model = perception::PerceiveModel(walkaround.value().cloud, config).value();
    for (const sensors_sim::ViewPreset preset : sensors_sim::kAllViews) {
      const Eigen::Isometry3d head = sensors_sim::PresetPose(preset, s.truth, s.scene.placement);
      const auto frame = xtion.Capture(*s.world, *s.renderer, head, 7);
      const sensors_sim::HeadReport report = sensors_sim::ReportHead(head, {0, 0}, 1);
      clouds.push_back(frame.value().cloud);
      reports.push_back({report.height, report.pitch, report.roll});
      views.push_back(
          perception::RectifyView(clouds.back(), reports.back(), config.ground).value());
    }
  }
  perception::Config config;
  std::optional<perception::ModelPerception> model;
  const perception::RegistrationTarget& target() const { return *model->target; }
  std::vector<pcl::PointCloud<pcl::PointXYZ>> clouds;  // each view as the sensor gave it
  std::vector<perception::HeadReport> reports;
  std::vector<perception::RectifiedCloud> views;  // rectified, for the stages timed alone
};

inline GolfCartViews& SharedGolfCartViews() {
  static GolfCartViews views;
  return views;
}

}  // namespace ingress::bench

#endif  // INGRESS_TOOLS_BENCH_GOLF_CART_SCENE_H_

// Fuzzes the view path of the perception on arbitrary clouds: the input's first three floats are
// the head report (height, pitch, roll), the rest (x, y, z) triples in the sensor frame, NaN and
// Inf included. The view is rectified, registered to the synthetic scene's vehicle (built once)
// and, when registered, its parts are found with the model's as a prior, as a robot would.
#include <cstring>
#include <optional>

#include "perception/config.h"
#include "perception/ground.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "perception/view_registration.h"
#include "tests/robustness/fuzz/fuzz_target.h"
#include "tests/robustness/synthetic_scene.h"

namespace {

struct Model {
  ingress::perception::RegistrationTarget target;
  ingress::perception::VehicleParts parts;
};

const Model& TheModel(const ingress::perception::Config& config) {
  static const Model model = [&] {
    auto scene = ingress::perception::FindSceneVehicle(
        ingress::testing::SyntheticScene(ingress::testing::SceneLayout{}), config);
    if (!scene.ok()) __builtin_trap();
    auto target = ingress::perception::RegistrationTarget::FromScene(scene.value(), config);
    if (!target.ok()) __builtin_trap();
    const auto& r = scene.value().vehicle.rectangle;
    return Model{
        std::move(target).value(),
        ingress::perception::FindVehicleParts(
            ingress::perception::VehicleFramePoints(scene.value()), {r.length, r.width}, config)};
  }();
  return model;
}

}  // namespace

INGRESS_FUZZ_TARGET(ViewRegistration) {
  constexpr std::size_t kFloatBytes = sizeof(float), kPointBytes = 3 * kFloatBytes;
  if (size < kPointBytes) return;
  float head[3];
  std::memcpy(head, data, kPointBytes);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (std::size_t offset = kPointBytes; offset + kPointBytes <= size; offset += kPointBytes) {
    float xyz[3];
    std::memcpy(xyz, data + offset, kPointBytes);
    cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
  }
  static const perception::Config config;
  const Model& model = TheModel(config);
  auto view = perception::RectifyView(cloud, {head[0], head[1], head[2]}, config.ground);
  if (!view.ok()) return;
  const perception::ViewRegistration registration =
      perception::RegisterView(model.target, view.value().above_ground, config);
  if (registration.status == perception::RegistrationStatus::kNotRegistered) return;
  (void)perception::FindVehicleParts(
      registration.trimmed, {model.target.length(), model.target.width()}, config, &model.parts);
}

#include "perception/pipeline.h"

#include <utility>

#include "core/stopwatch.h"

namespace ingress::perception {

Result<ModelPerception> PerceiveModel(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const Config& config) {
  INGRESS_ASSIGN_OR_RETURN(SceneVehicle found, FindSceneVehicle(cloud, config));
  const VehicleRectangle& rectangle = found.vehicle.rectangle;
  const VehicleExtent extent{rectangle.length, rectangle.width};
  pcl::PointCloud<pcl::PointXYZ> points = VehicleFramePoints(found);
  VehicleParts parts = FindVehicleParts(points, extent, config);
  auto target = RegistrationTarget::FromScene(found, config);
  return ModelPerception{
      std::move(found),
      extent,
      std::move(points),
      std::move(parts),
      target.ok() ? std::optional<RegistrationTarget>(std::move(target).value()) : std::nullopt,
      target.ok() ? "" : target.error().Message()};
}

Result<ViewPerception> PerceiveView(const pcl::PointCloud<pcl::PointXYZ>& view,
                                    const HeadReport& head, const ModelPerception& model,
                                    const Config& config, SearchMethod method) {
  if (!model.target) return Error{"", "no registration target: " + model.target_error};
  ViewPerception out;
  const Clock::time_point start = Clock::now();
  INGRESS_ASSIGN_OR_RETURN(out.rectified, RectifyView(view, head, config.ground));
  out.timing.rectify_ms = MillisecondsSince(start);
  out.registration = RegisterView(*model.target, out.rectified.above_ground, config, method);
  if (!out.registered()) return out;
  out.sensor = SensorOfView(out.rectified, out.registration, config.ground);
  out.parts =
      FindVehicleParts(out.registration.trimmed, model.extent, config, &model.parts, &*out.sensor);
  return out;
}

}  // namespace ingress::perception

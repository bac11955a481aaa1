// The library's front door: the whole perception of a vehicle model and of each sensor view
// registered to it, in the order the method needs (Rasmussen et al. 2013, Sections III-IV).
//
// A robot calls PerceiveModel once on its fused walkaround model (or any scene cloud), then
// PerceiveView on every view it takes:
//
//   auto model = perception::PerceiveModel(walkaround_cloud, config);
//   if (!model.ok()) return model.error();          // no ground, no vehicle
//   auto view = perception::PerceiveView(view_cloud, head_report, model.value(), config);
//   if (view.ok() && view.value().parts) Plan(*view.value().parts);  // vehicle frame, +x front
//
// PerceiveModel, step by step:
//   1. ground and rectification: a RANSAC horizontal plane made z = 0, the ground removed
//      (ground.h, RectifyScene);
//   2. the scene heightmap and the vehicle rectangle R = (x, y, theta, l, w) by the particle filter
//      (scene_vehicle.h, vehicle_rectangle.h);
//   3. the parts of the whole vehicle in the rectangle's frame: floor, steering wheel, front/back
//      from their votes, then seat, dashboard, pedals, driver side (vehicle_parts.h);
//   4. the registration target: H_veh and ICP's target, built once for every view
//      (view_registration.h). A model without one still has its parts; its views then fail.
// PerceiveView, step by step:
//   1. rough rectification from the head's reported height, pitch and roll, refined by RANSAC on
//      the ground near z = 0, and the points beyond ground.view_max_range dropped (ground.h,
//      RectifyView);
//   2. registration to the model: the exact branch-and-bound correlative search over (x, y,
//      yaw), the second peak, the planar ICP, the six-degree tilt correction, the height offset,
//      and the view trimmed to the rectangle (view_registration.h);
//   3. where the view registered (or registered ambiguously): the sensor in the vehicle frame
//      (part_visibility.h) and the view's parts, informed by the model's (its front/back, floor
//      height and wheel), each missing part saying whether it was out of view or occluded.
// Every stage's output stays in the result with its status, reasons and timings. Nothing throws
// on bad data: what cannot be used is an Error saying which stage refused it and why.
#ifndef INGRESS_PERCEPTION_PIPELINE_H_
#define INGRESS_PERCEPTION_PIPELINE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>

#include "core/result.h"
#include "perception/config.h"
#include "perception/ground.h"
#include "perception/part_visibility.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "perception/view_registration.h"

namespace ingress::perception {

struct ModelPerception {
  SceneVehicle scene;                             // ground, heightmaps, the rectangle
  VehicleExtent extent;                           // the rectangle's length and width
  pcl::PointCloud<pcl::PointXYZ> vehicle_points;  // in the rectangle's frame (VehicleFramePoints)
  VehicleParts parts;                             // in the model's resolved frame
  std::optional<RegistrationTarget> target;       // what views register to
  std::string target_error;                       // why there is none
};

// Fails when the scene has no ground or no vehicle (FindSceneVehicle's error).
Result<ModelPerception> PerceiveModel(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const Config& config);

struct ViewPerception {
  RectifiedCloud rectified;       // the view rectified by its head report and its ground
  ViewRegistration registration;  // its status says whether the view registered
  // Only where the view registered (registered or ambiguous):
  std::optional<ViewSensor> sensor;   // the sensor in the rectangle's frame
  std::optional<VehicleParts> parts;  // the view's parts, in its own resolved frame
  // The rectification's wall time (registration's and the parts' are in their own results).
  struct Timing {
    double rectify_ms = 0;
  } timing;
  bool registered() const { return registration.status != RegistrationStatus::kNotRegistered; }
};

// Fails when the model has no registration target or the view cannot be rectified (no points
// above its ground, ...). A view that does not register is a result, not an error: its
// registration says why and it has no parts.
Result<ViewPerception> PerceiveView(const pcl::PointCloud<pcl::PointXYZ>& view,
                                    const HeadReport& head, const ModelPerception& model,
                                    const Config& config,
                                    SearchMethod method = SearchMethod::kBranchAndBound);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PIPELINE_H_

// Grading: perception's estimates against the truth the scene was built from (DESIGN.md, One
// scene end to end: the only place where estimates meet truth). Every estimate is taken into the
// truth's vehicle frame through the model's own rectification, rectangle and front/back decision,
// so errors of the rectangle and the registration count in the parts' errors.
//
// The grade of one source (the walkaround model, or one sensor view) is a row of named metrics:
// errors in metres and degrees as absolute values, 0/1 for found and correct, NaN where a metric
// does not apply (no wheel found: no diameter error). metrics.csv is these rows; the report and
// the gates read them by name.
#ifndef INGRESS_SCENARIOS_GRADING_H_
#define INGRESS_SCENARIOS_GRADING_H_

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "models/part_label.h"
#include "models/vehicle_truth.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "perception/view_registration.h"
#include "scenarios/metric.h"

namespace ingress::scenarios {

// One graded source: every metric of scenarios/metric.h, NaN where it does not apply.
struct MetricRow {
  std::string scene;    // "scene_0003"
  std::string vehicle;  // catalog name
  std::string source;   // "model" or the view's name
  std::string sensor;   // "walkaround", "xtion" or "hokuyo"
  std::array<double, kMetricCount> values = NanValues();

  double Get(Metric metric) const { return values[static_cast<std::size_t>(metric)]; }
  void Set(Metric metric, double value) { values[static_cast<std::size_t>(metric)] = value; }
  // By the name files use (metric.h's `name`); NaN for a name that is no metric.
  double Get(std::string_view name) const;

 private:
  static std::array<double, kMetricCount> NanValues() {
    std::array<double, kMetricCount> v;
    v.fill(NAN);
    return v;
  }
};

// The vehicle rectangle's frame (front and back not yet told apart; where a view is registered)
// seen from the truth's vehicle frame. `truth_from_input` is the truth frame from the frame the
// model cloud was given in.
Eigen::Isometry3d TruthFromRectangle(const Eigen::Isometry3d& truth_from_input,
                                     const perception::SceneVehicle& found);

// The frame a source's parts are reported in, seen from the truth's vehicle frame: the vehicle
// rectangle's, turned by 180 deg when the source's own front/back decision turned it. Each source
// (the model, every view) is graded in its own frame: a view that resolves front and back where
// the model did not is graded by its own decision, not mirrored by the model's.
Eigen::Isometry3d TruthFromParts(const Eigen::Isometry3d& truth_from_rectangle,
                                 const perception::VehicleParts& parts);

// The vehicle rectangle against the footprint: centre, heading (modulo 180 deg: front and back
// are the parts' business), length, width.
void GradeRectangle(const Eigen::Isometry3d& truth_from_input,
                    const perception::SceneVehicle& found, const models::VehicleTruth& truth,
                    MetricRow& row);

// Every part, into the truth frame by `truth_from_estimate` (TruthFromParts), and how front and
// back were decided: front_resolved (0/1), front_votes (the weight of every vote cast, either
// way), front_margin (|for - against|), front_correct only when resolved; driver_side_resolved
// (0/1) and driver_side_correct only when resolved.
//
// Pedals: the share of the true pedals found, the found pedals that stand on no true pad
// (pedals_false: a console base, clutter), and, where `pedals_seen` says which true pedals the
// source saw (a view: GradeVisibility), the share of those found; a pedal the source never saw is
// not a detector's miss.
void GradeParts(const perception::VehicleParts& parts, const Eigen::Isometry3d& truth_from_estimate,
                const models::VehicleTruth& truth, MetricRow& row,
                const std::vector<bool>* pedals_seen = nullptr);

// The registered sensor pose against the true one: ground-plane translation and yaw.
// `truth_from_sensor_estimate` is the estimate taken into the truth frame.
void GradeRegistration(const perception::ViewRegistration& registration,
                       const Eigen::Isometry3d& truth_from_sensor_estimate,
                       const Eigen::Isometry3d& truth_from_sensor, MetricRow& row);

// How much of the floor and the rim a view holds, from its labelled points (sensor frame, within
// `range` of the sensor): the share of the floor's 2 cm cells with a floor point, and the share
// of the rim's 10 deg sectors with a rim point. A detector is judged where the part was visible.
// Returns which of the truth's pedals the view sees (at least 10 pedal points on the pad: about
// what the floor's impingement clustering needs over its noise), and sets pedals_visible.
std::vector<bool> GradeVisibility(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                  const std::vector<models::PartLabel>& labels,
                                  const Eigen::Isometry3d& truth_from_sensor,
                                  const models::VehicleTruth& truth, double range, MetricRow& row);

// How much of the floor the fused walkaround holds, from its points alone (it has no labels): the
// share of the true floor's 2 cm cells with a point within 2 cm of the floor's top. A cab closed
// by doors can hide it from every pose of the walk. The rim counts as seen.
void GradeModelVisibility(const pcl::PointCloud<pcl::PointXYZ>& model,
                          const Eigen::Isometry3d& truth_from_model,
                          const models::VehicleTruth& truth, MetricRow& row);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_GRADING_H_

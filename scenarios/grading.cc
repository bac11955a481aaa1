#include "scenarios/grading.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "core/grid_cell.h"
#include "perception/vehicle_rectangle.h"

namespace ingress::scenarios {
namespace {

constexpr double kDegreesPerRadian = 180 / std::numbers::pi;
constexpr double kFloorCell = 0.02;  // m, the cells counted for the floor's visible share
// A model's point within this of the true floor's top is on it: the fused walkaround's noise is
// under 5 mm (docs/measurements.md), a floor mat's edge and a kick panel's foot 1-2 cm.
constexpr double kModelFloorBand = 0.02;
constexpr int kRimSectors = 36;      // 10 deg sectors of the rim
// A floor rectangle that reaches no further than this past the true floor is conservative: a
// foot placed inside it lands on floor (ours: about one heightmap cell and a half).
constexpr double kConservativeTolerance = 0.02;  // m
// A true pedal counts as found when a found pedal's centre lies this near its centre on the ground
// plane: on the pad (half a typical 8 cm pad, and a cell), well under the spacing of two pedals
// (0.12-0.25 m), so that one found pedal between two counts for neither.
constexpr double kPedalMatchDistance = 0.05;  // m
// A true pedal is seen when a view holds this many pedal points on its pad (grading.h).
constexpr int kPedalSeenPoints = 10;
// A pedal point belongs to the pad whose box, grown by this, holds it (the sensor's noise).
constexpr double kPedalPadMargin = 0.01;  // m

// The true floor's 2 cm cells.
double FloorCellCount(const models::VehicleTruth& truth) {
  const auto& f = truth.floor;
  return std::max(1.0, std::round((f.x_max - f.x_min) / kFloorCell) *
                           std::round((f.y_max - f.y_min) / kFloorCell));
}

// Wraps an angle to (-pi, pi].
double Wrap(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

double Yaw(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double Bool(bool b) { return b ? 1.0 : 0.0; }

struct Box2 {
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  void Add(const Eigen::Vector3d& p) {
    x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
  }
  double Area() const { return std::max(0.0, x_max - x_min) * std::max(0.0, y_max - y_min); }
};

double IntersectionOverUnion(const Box2& a, const Box2& b) {
  Box2 both{std::max(a.x_min, b.x_min), std::min(a.x_max, b.x_max), std::max(a.y_min, b.y_min),
            std::min(a.y_max, b.y_max)};
  const double intersection = both.Area();
  const double united = a.Area() + b.Area() - intersection;
  return united > 0 ? intersection / united : 0;
}

void GradeFloor(const perception::FloorEstimate& floor,
                const Eigen::Isometry3d& truth_from_estimate, const models::VehicleTruth& truth,
                MetricRow& row) {
  const bool found = floor.status == perception::PartStatus::kFound;
  row.Set(Metric::kFloorFound, Bool(found));
  if (!found) return;
  const perception::PartRectangle& r = floor.rectangle;
  Box2 estimate;
  for (const double x : {r.x_min, r.x_max}) {
    for (const double y : {r.y_min, r.y_max}) {
      estimate.Add(truth_from_estimate * Eigen::Vector3d(x, y, floor.height));
    }
  }
  const Eigen::Vector3d centre =
      truth_from_estimate * Eigen::Vector3d(r.CentreX(), r.CentreY(), floor.height);
  const auto& f = truth.floor;
  const Box2 true_floor{f.x_min, f.x_max, f.y_min, f.y_max};
  const double beyond = std::max({f.x_min - estimate.x_min, estimate.x_max - f.x_max,
                                  f.y_min - estimate.y_min, estimate.y_max - f.y_max, 0.0});
  row.Set(Metric::kFloorHeightError, std::abs(centre.z() - f.HeightAt(centre.x())));
  row.Set(Metric::kFloorBeyond, beyond);
  row.Set(Metric::kFloorEdgeError,
          std::max({std::abs(f.x_min - estimate.x_min), std::abs(estimate.x_max - f.x_max),
                    std::abs(f.y_min - estimate.y_min), std::abs(estimate.y_max - f.y_max)}));
  row.Set(Metric::kFloorIou, IntersectionOverUnion(estimate, true_floor));
  row.Set(Metric::kFloorConservative, Bool(beyond <= kConservativeTolerance));
  row.Set(Metric::kFloorComplete, Bool(floor.complete));
}

void GradeWheel(const perception::SteeringWheelEstimate& wheel,
                const Eigen::Isometry3d& truth_from_estimate, const models::VehicleTruth& truth,
                MetricRow& row) {
  const bool found = wheel.status == perception::PartStatus::kFound;
  row.Set(Metric::kWheelFound, Bool(found));
  if (!found) return;
  const auto& w = truth.steering_wheel;
  row.Set(Metric::kWheelDiameter, 2 * wheel.radius);
  row.Set(Metric::kWheelDiameterError, std::abs(2 * (wheel.radius - w.radius)));
  row.Set(Metric::kWheelCentreError, (truth_from_estimate * wheel.centre - w.centre).norm());
  row.Set(Metric::kWheelTiltError, std::abs(wheel.tilt - w.tilt) * kDegreesPerRadian);
  row.Set(Metric::kWheelTubeError, std::abs(wheel.tube_radius - w.tube_radius));
}

// The distance on the ground plane from `p` to the pad `box` (0 inside it).
double DistanceToPad(const Eigen::Vector3d& p, const models::AxisBox& box) {
  const Eigen::Vector2d outside = (box.min.head<2>() - p.head<2>())
                                      .cwiseMax(p.head<2>() - box.max.head<2>())
                                      .cwiseMax(Eigen::Vector2d::Zero());
  return outside.norm();
}

void GradePedals(const perception::PedalsEstimate& pedals,
                 const Eigen::Isometry3d& truth_from_estimate, const models::VehicleTruth& truth,
                 const std::vector<bool>* pedals_seen, MetricRow& row) {
  row.Set(Metric::kPedalsTrue, static_cast<double>(truth.pedals.size()));
  row.Set(Metric::kPedalsFound, static_cast<double>(pedals.pedals.size()));
  std::vector<Eigen::Vector3d> found;
  for (const perception::PartBox& box : pedals.pedals) {
    found.push_back(truth_from_estimate * ((box.min + box.max) / 2));
  }
  int false_pedals = 0;
  for (const Eigen::Vector3d& f : found) {
    double nearest = INFINITY;
    for (const models::AxisBox& t : truth.pedals) nearest = std::min(nearest, DistanceToPad(f, t));
    if (nearest > kPedalMatchDistance) ++false_pedals;
  }
  row.Set(Metric::kPedalsFalse, false_pedals);
  if (truth.pedals.empty()) return;
  // Which true pedals a found pedal stands on.
  int matched = 0, seen = 0, seen_matched = 0;
  for (std::size_t i = 0; i < truth.pedals.size(); ++i) {
    const models::AxisBox& t = truth.pedals[i];
    const Eigen::Vector2d centre = ((t.min + t.max) / 2).head<2>();
    const bool hit = std::any_of(found.begin(), found.end(), [&](const Eigen::Vector3d& f) {
      return (f.head<2>() - centre).norm() <= kPedalMatchDistance;
    });
    matched += hit;
    if (pedals_seen && i < pedals_seen->size() && (*pedals_seen)[i]) ++seen, seen_matched += hit;
  }
  row.Set(Metric::kPedalsFoundShare, matched / static_cast<double>(truth.pedals.size()));
  if (seen > 0) row.Set(Metric::kPedalsVisibleFoundShare, seen_matched / static_cast<double>(seen));
  if (found.empty()) return;
  // Each pedal found against the nearest true pedal, on the ground plane.
  double sum = 0;
  for (const Eigen::Vector3d& f : found) {
    double nearest = INFINITY;
    for (const models::AxisBox& t : truth.pedals) {
      nearest = std::min(nearest, ((t.min + t.max) / 2 - f).head<2>().norm());
    }
    sum += nearest;
  }
  row.Set(Metric::kPedalCentreError, sum / static_cast<double>(found.size()));
}

}  // namespace

double MetricRow::Get(std::string_view name) const {
  const std::optional<Metric> metric = MetricByName(name);
  return metric ? Get(*metric) : NAN;
}

Eigen::Isometry3d TruthFromRectangle(const Eigen::Isometry3d& truth_from_input,
                                     const perception::SceneVehicle& found) {
  return truth_from_input * found.ground.rectified_from_input.inverse() *
         perception::RectifiedFromVehicle(found.vehicle.rectangle);
}

Eigen::Isometry3d TruthFromParts(const Eigen::Isometry3d& truth_from_rectangle,
                                 const perception::VehicleParts& parts) {
  if (!parts.flipped) return truth_from_rectangle;
  return truth_from_rectangle * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ());
}

void GradeRectangle(const Eigen::Isometry3d& truth_from_input,
                    const perception::SceneVehicle& found, const models::VehicleTruth& truth,
                    MetricRow& row) {
  const Eigen::Isometry3d truth_from_vehicle = TruthFromRectangle(truth_from_input, found);
  const auto& f = truth.footprint;
  const Eigen::Vector3d centre = truth_from_vehicle.translation();
  row.Set(Metric::kVehicleFound, 1);
  row.Set(Metric::kRectCentreError, (centre.head<2>() - Eigen::Vector2d(f.x, f.y)).norm());
  // Modulo 180 deg: the rectangle has no front.
  const double heading = std::remainder(Yaw(truth_from_vehicle) - f.theta, std::numbers::pi);
  row.Set(Metric::kRectHeadingError, std::abs(heading) * kDegreesPerRadian);
  row.Set(Metric::kRectLengthError, std::abs(found.vehicle.rectangle.length - f.length));
  row.Set(Metric::kRectWidthError, std::abs(found.vehicle.rectangle.width - f.width));
}

void GradeParts(const perception::VehicleParts& parts, const Eigen::Isometry3d& truth_from_estimate,
                const models::VehicleTruth& truth, MetricRow& row,
                const std::vector<bool>* pedals_seen) {
  GradeFloor(parts.floor, truth_from_estimate, truth, row);
  GradeWheel(parts.wheel, truth_from_estimate, truth, row);
  auto x_in_truth = [&](double x) { return (truth_from_estimate * Eigen::Vector3d(x, 0, 0)).x(); };
  const bool seat = parts.seat.status == perception::PartStatus::kFound;
  row.Set(Metric::kSeatFound, Bool(seat));
  if (seat) {
    row.Set(Metric::kSeatHeightError, std::abs(parts.seat.height - truth.seat.height));
    row.Set(Metric::kSeatFrontError, std::abs(x_in_truth(parts.seat.front_x) - truth.seat.front_x));
  }
  const bool dash = parts.dashboard.status == perception::PartStatus::kFound;
  row.Set(Metric::kDashFound, Bool(dash));
  if (dash) {
    row.Set(Metric::kDashRearError,
            std::abs(x_in_truth(parts.dashboard.rear_x) - truth.dashboard.rear_x));
    row.Set(Metric::kDashTopError, std::abs(parts.dashboard.top_z - truth.dashboard.top_z));
  }
  GradePedals(parts.pedals, truth_from_estimate, truth, pedals_seen, row);
  row.Set(Metric::kFrontResolved, Bool(parts.front_resolved()));
  row.Set(Metric::kFrontVotes, parts.front_votes_cast);
  row.Set(Metric::kFrontMargin, std::abs(parts.front_votes));
  if (parts.front_resolved()) {
    row.Set(Metric::kFrontCorrect, Bool((truth_from_estimate.linear().col(0)).x() > 0));
  }
  const bool side_known = parts.driver_side != perception::DriverSide::kUnknown;
  row.Set(Metric::kDriverSideResolved, Bool(side_known));
  if (side_known) {
    const bool left = parts.driver_side == perception::DriverSide::kLeft;
    row.Set(Metric::kDriverSideCorrect, Bool(left == (truth.drive == models::DriveSide::kLeft)));
  }
  row.Set(Metric::kTimeFloor, parts.timing.floor_ms);
  row.Set(Metric::kTimeWheel, parts.timing.wheel_ms);
  row.Set(Metric::kTimePartsRest, parts.timing.rest_ms);
}

void GradeRegistration(const perception::ViewRegistration& registration,
                       const Eigen::Isometry3d& truth_from_sensor_estimate,
                       const Eigen::Isometry3d& truth_from_sensor, MetricRow& row) {
  const bool registered = registration.status != perception::RegistrationStatus::kNotRegistered;
  row.Set(Metric::kRegistered, Bool(registered));
  const auto& t = registration.timing;
  row.Set(Metric::kTimeRegistration,
          t.heightmap_ms + t.search_ms + t.second_peak_ms + t.icp_ms + t.tilt_icp_ms + t.trim_ms);
  row.Set(Metric::kTimeRegSearch, t.heightmap_ms + t.search_ms);
  // The second peak and the tilt correction where they ran (a view without either has no row).
  if (t.second_peak_ms > 0) row.Set(Metric::kTimeRegSecondPeak, t.second_peak_ms);
  row.Set(Metric::kTimeRegIcp, t.icp_ms);
  if (t.tilt_icp_ms > 0) row.Set(Metric::kTimeRegTilt, t.tilt_icp_ms);
  row.Set(Metric::kTimeRegTrim, t.trim_ms);
  if (!registered) return;
  row.Set(Metric::kRegTranslationError,
          (truth_from_sensor_estimate.translation() - truth_from_sensor.translation())
              .head<2>()
              .norm());
  row.Set(
      Metric::kRegYawError,
      std::abs(Wrap(Yaw(truth_from_sensor_estimate) - Yaw(truth_from_sensor))) * kDegreesPerRadian);
  row.Set(Metric::kRegPeakRatio, registration.peak_ratio);
}

void GradeModelVisibility(const pcl::PointCloud<pcl::PointXYZ>& model,
                          const Eigen::Isometry3d& truth_from_model,
                          const models::VehicleTruth& truth, MetricRow& row) {
  const auto& f = truth.floor;
  std::set<std::pair<int, int>> floor_cells;
  for (const auto& p : model) {
    if (!std::isfinite(p.x)) continue;
    const Eigen::Vector3d q = truth_from_model * p.getVector3fMap().cast<double>();
    if (q.x() < f.x_min || q.x() > f.x_max || q.y() < f.y_min || q.y() > f.y_max ||
        std::abs(q.z() - f.HeightAt(q.x())) > kModelFloorBand) {
      continue;
    }
    floor_cells.insert(
        {FloorToCell((q.x() - f.x_min) / kFloorCell), FloorToCell((q.y() - f.y_min) / kFloorCell)});
  }
  row.Set(Metric::kFloorVisible,
          std::min(1.0, static_cast<double>(floor_cells.size()) / FloorCellCount(truth)));
  row.Set(Metric::kRimVisible, 1);
}

std::vector<bool> GradeVisibility(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                  const std::vector<models::PartLabel>& labels,
                                  const Eigen::Isometry3d& truth_from_sensor,
                                  const models::VehicleTruth& truth, double range, MetricRow& row) {
  const auto& f = truth.floor;
  const auto& w = truth.steering_wheel;
  // Rim sectors are measured in the wheel's plane from its highest point.
  const Eigen::Vector3d u = (Eigen::Vector3d::UnitZ() - w.normal * w.normal.z()).normalized();
  const Eigen::Vector3d v = w.normal.cross(u);
  std::set<std::pair<int, int>> floor_cells;
  std::set<int> sectors;
  std::vector<int> pedal_points(truth.pedals.size(), 0);
  for (std::size_t i = 0; i < cloud.size() && i < labels.size(); ++i) {
    const auto& p = cloud[i];
    if (!std::isfinite(p.x) || p.getVector3fMap().norm() > range) continue;
    const Eigen::Vector3d q = truth_from_sensor * p.getVector3fMap().cast<double>();
    if (labels[i] == models::PartLabel::kFloor) {
      floor_cells.insert({FloorToCell((q.x() - f.x_min) / kFloorCell),
                          FloorToCell((q.y() - f.y_min) / kFloorCell)});
    } else if (labels[i] == models::PartLabel::kSteeringRim) {
      const Eigen::Vector3d d = q - w.centre;
      const double angle = std::atan2(d.dot(v), d.dot(u)) + std::numbers::pi;
      sectors.insert(static_cast<int>(angle / (2 * std::numbers::pi) * kRimSectors) % kRimSectors);
    } else if (labels[i] == models::PartLabel::kPedal) {
      const Eigen::Vector3d margin = Eigen::Vector3d::Constant(kPedalPadMargin);
      for (std::size_t k = 0; k < truth.pedals.size(); ++k) {
        const models::AxisBox& pad = truth.pedals[k];
        if (((q - pad.min).array() >= -margin.array()).all() &&
            ((pad.max - q).array() >= -margin.array()).all()) {
          ++pedal_points[k];
          break;
        }
      }
    }
  }
  row.Set(Metric::kFloorVisible,
          std::min(1.0, static_cast<double>(floor_cells.size()) / FloorCellCount(truth)));
  row.Set(Metric::kRimVisible, static_cast<double>(sectors.size()) / kRimSectors);
  std::vector<bool> pedals_seen;
  for (int n : pedal_points) pedals_seen.push_back(n >= kPedalSeenPoints);
  row.Set(Metric::kPedalsVisible,
          static_cast<double>(std::count(pedals_seen.begin(), pedals_seen.end(), true)));
  return pedals_seen;
}

}  // namespace ingress::scenarios

// The part detectors on simulated scenes graded against their truth (issue 7): every catalog
// vehicle at a random pose with clutter, its 100-frame walkaround model, and the paper's four
// views with the Xtion and the tilting Hokuyo, each registered to the model and trimmed. The parts
// are found on the fused model (front and back decided by the parts) and on each view (front and
// back as the model has them), taken into the truth's vehicle frame through the model's own
// rectification and rectangle, and graded there: so rectangle and registration errors count.
// The rectangle itself is graded on each scene first (testing::ExpectRectangleMatchesTheTruth).
//
// How much of a part a view holds comes from the simulated labels (scenarios::GradeVisibility):
// the share of the true floor's 2 cm cells with a floor point, and of the rim's 10 deg sectors
// with a rim point.
// Each model and view prints a table row (vehicle, view, floor visible, found, height error,
// overshoot beyond the true floor, worst edge error; rim visible, found, diameter, centre and
// tilt errors; seat height and front, dashboard rear and top errors, in mm and deg; pedals).
#include <gtest/gtest.h>
#include <pcl/common/io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "perception/ground.h"
#include "perception/scene_vehicle.h"
#include "perception/vehicle_parts.h"
#include "perception/view_registration.h"
#include "scenarios/grading.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/xtion.h"
#include "tests/support/walkaround_scene.h"

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// Gates: the targets where they are reached, else what is reached (issue 7's note), so
// that no change makes them worse.
constexpr double kFloorHeightGate = 0.01;          // m (issue 7), models and views >= 30 % floor
constexpr double kFloorVisibleShare = 0.3;         // (issue 7)
constexpr double kModelFloorBeyondGate = 0.03;     // m (issue 7)
constexpr double kViewFloorBeyondGate = 0.05;      // m (reached: 4.6 cm; the issue asks 3 cm)
constexpr double kModelWheelDiameterGate = 0.015;  // m (reached: 8.6 mm; the issue asks 5 mm)
constexpr double kWheelCentreGate = 0.03;          // m, models (issue 7 asks 2 cm)
constexpr double kWheelTiltGate = 3 * kDeg;        // models (issue 7)
// m, per scene (reached: 25 mm on bobcat_4200, whose model has no wheel to bound its views)
constexpr double kViewDiameterMedianGate = 0.03;

using models::PartLabel;
using testing::CatalogCase;

struct Grade {
  std::string name;
  double floor_visible = 1, rim_visible = 1;
  bool floor_found = false, wheel_found = false;
  double floor_height_error = NAN, floor_beyond = NAN, floor_edge_error = NAN;
  double wheel_diameter_error = NAN, wheel_centre_error = NAN, wheel_tilt_error = NAN;
  double seat_height_error = NAN, seat_front_error = NAN, dash_rear_error = NAN,
         dash_top_error = NAN;
  int pedals = 0;
};

Grade GradeParts(const VehicleParts& p, const Eigen::Isometry3d& truth_from_estimate,
                 const models::VehicleTruth& truth) {
  Grade g;
  if (p.floor.status == PartStatus::kFound) {
    g.floor_found = true;
    const PartRectangle& r = p.floor.rectangle;
    double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
    for (const double x : {r.x_min, r.x_max}) {
      for (const double y : {r.y_min, r.y_max}) {
        const Eigen::Vector3d q = truth_from_estimate * Eigen::Vector3d(x, y, p.floor.height);
        x_min = std::min(x_min, q.x()), x_max = std::max(x_max, q.x());
        y_min = std::min(y_min, q.y()), y_max = std::max(y_max, q.y());
      }
    }
    const Eigen::Vector3d centre =
        truth_from_estimate * Eigen::Vector3d(r.CentreX(), r.CentreY(), p.floor.height);
    const auto& f = truth.floor;
    g.floor_height_error = centre.z() - f.height;
    g.floor_beyond =
        std::max({f.x_min - x_min, x_max - f.x_max, f.y_min - y_min, y_max - f.y_max, 0.0});
    g.floor_edge_error = std::max({std::abs(f.x_min - x_min), std::abs(x_max - f.x_max),
                                   std::abs(f.y_min - y_min), std::abs(y_max - f.y_max)});
  }
  if (p.wheel.status == PartStatus::kFound) {
    g.wheel_found = true;
    const auto& w = truth.steering_wheel;
    g.wheel_diameter_error = 2 * (p.wheel.radius - w.radius);
    g.wheel_centre_error = (truth_from_estimate * p.wheel.centre - w.centre).norm();
    g.wheel_tilt_error = (p.wheel.tilt - w.tilt) / kDeg;
  }
  auto x_in_truth = [&](double x) { return (truth_from_estimate * Eigen::Vector3d(x, 0, 0)).x(); };
  if (p.seat.status == PartStatus::kFound) {
    g.seat_height_error = p.seat.height - truth.seat.height;
    g.seat_front_error = x_in_truth(p.seat.front_x) - truth.seat.front_x;
  }
  if (p.dashboard.status == PartStatus::kFound) {
    g.dash_rear_error = x_in_truth(p.dashboard.rear_x) - truth.dashboard.rear_x;
    g.dash_top_error = p.dashboard.top_z - truth.dashboard.top_z;
  }
  g.pedals = static_cast<int>(p.pedals.pedals.size());
  return g;
}

void PrintRow(const std::string& vehicle, const Grade& g) {
  std::printf(
      "| %-20s | %-9s | %3.0f%% | %-3s | %5.1f | %5.1f | %5.1f | %3.0f%% | %-3s | %5.1f | %5.1f | "
      "%5.1f "
      "| %5.1f | %5.1f | %5.1f | %5.1f | %d |\n",
      vehicle.c_str(), g.name.c_str(), 100 * g.floor_visible, g.floor_found ? "yes" : "no",
      g.floor_height_error * 1000, g.floor_beyond * 1000, g.floor_edge_error * 1000,
      100 * g.rim_visible, g.wheel_found ? "yes" : "no", g.wheel_diameter_error * 1000,
      g.wheel_centre_error * 1000, g.wheel_tilt_error, g.seat_height_error * 1000,
      g.seat_front_error * 1000, g.dash_rear_error * 1000, g.dash_top_error * 1000, g.pedals);
}

class VehiclePartsAccuracyTest : public ::testing::TestWithParam<CatalogCase> {};

TEST_P(VehiclePartsAccuracyTest, PartsLandOnTheTruth) {
  const CatalogCase& c = GetParam();
  std::mt19937_64 rng(c.seed);
  testing::WalkaroundScene s;
  ASSERT_NO_FATAL_FAILURE(testing::MakeWalkaroundScene(c, rng, s));
  testing::ExpectRectangleMatchesTheTruth(c, s);
  const Config& config = s.config;
  const models::VehicleTruth& truth = s.truth;
  const VehicleRectangle& rectangle = s.found->vehicle.rectangle;
  const VehicleExtent extent{rectangle.length, rectangle.width};

  // The fused model: front and back, driver side, and the parts.
  const VehicleParts model = FindVehicleParts(VehicleFramePoints(*s.found), extent, config);
  ASSERT_TRUE(model.front_resolved) << model.front_evidence;
  const Eigen::Isometry3d truth_from_world = s.scene.placement.WorldFromVehicle().inverse();
  const Eigen::Isometry3d truth_from_model =
      scenarios::TruthFromModel(truth_from_world, *s.found, model);
  EXPECT_GT((truth_from_model.linear() * Eigen::Vector3d::UnitX()).x(), 0)
      << "front and back swapped: " << model.front_evidence;
  const DriverSide drive =
      truth.drive == models::DriveSide::kLeft ? DriverSide::kLeft : DriverSide::kRight;
  Grade model_grade = GradeParts(model, truth_from_model, truth);
  model_grade.name = "model";
  PrintRow(c.vehicle, model_grade);
  EXPECT_TRUE(model_grade.floor_found) << model.floor.reason;
  if (model_grade.floor_found) {
    EXPECT_LT(std::abs(model_grade.floor_height_error), kFloorHeightGate);
    EXPECT_LT(model_grade.floor_beyond, kModelFloorBeyondGate);
  }
  // Found in 7 of the 8 models (measured); where it is, it must be right.
  if (model_grade.wheel_found) {
    EXPECT_EQ(model.driver_side, drive);
    EXPECT_LT(std::abs(model_grade.wheel_diameter_error), kModelWheelDiameterGate);
    EXPECT_LT(model_grade.wheel_centre_error, kWheelCentreGate);
    EXPECT_LT(std::abs(model_grade.wheel_tilt_error), kWheelTiltGate / kDeg);
  } else {
    std::printf("%s: no wheel in the model: %s\n", c.vehicle.c_str(), model.wheel.reason.c_str());
  }

  // The paper's four views with both sensors.
  auto target = RegistrationTarget::FromScene(*s.found, config);
  ASSERT_TRUE(target.ok()) << target.error().Message();
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  int stream = 0;
  std::vector<double> diameter_errors;
  for (const sensors_sim::ViewPreset preset : sensors_sim::kAllViews) {
    const Eigen::Isometry3d head = sensors_sim::PresetPose(preset, truth, s.scene.placement);
    for (const bool laser : {false, true}) {
      pcl::PointCloud<pcl::PointXYZ> cloud;
      std::vector<PartLabel> labels;
      const std::uint64_t seed = c.seed * 1000 + stream++;
      if (laser) {
        const sensors_sim::HokuyoSweep sweep = sensors_sim::HokuyoSimulator{
            sensors_sim::HokuyoConfig{}}.Sweep(*s.rendered.world, head, seed);
        pcl::copyPointCloud(sweep.cloud, cloud);
        labels = sweep.labels;
      } else {
        auto frame = xtion.Capture(*s.rendered.world, *s.rendered.renderer, head, seed);
        ASSERT_TRUE(frame.ok()) << frame.error().Message();
        cloud = frame.value().cloud;
        labels = frame.value().labels;
      }
      Grade g;
      g.name = std::string(sensors_sim::ViewShortName(preset)) + (laser ? " hok" : " xtion");
      scenarios::MetricRow visibility;
      scenarios::GradeVisibility(cloud, labels, truth_from_world * head, truth,
                                 config.ground.view_max_range, visibility);
      g.floor_visible = visibility.Get("floor_visible");
      g.rim_visible = visibility.Get("rim_visible");
      const sensors_sim::HeadReport report =
          sensors_sim::ReportHead(head, sensors_sim::HeadReportError{}, seed + 500);
      auto view = RectifyView(cloud, {report.height, report.pitch, report.roll}, config.ground);
      ASSERT_TRUE(view.ok()) << view.error().Message();
      const ViewRegistration r = RegisterView(target.value(), view.value().above_ground, config);
      if (r.status == RegistrationStatus::kNotRegistered) {
        std::printf("| %-20s | %-9s | not registered: %s |\n", c.vehicle.c_str(), g.name.c_str(),
                    r.reason.c_str());
        continue;
      }
      const VehicleParts parts = FindVehicleParts(r.trimmed, extent, config, &model);
      Grade graded = GradeParts(parts, truth_from_model, truth);
      graded.name = g.name;
      graded.floor_visible = g.floor_visible;
      graded.rim_visible = g.rim_visible;
      PrintRow(c.vehicle, graded);
      if (graded.floor_visible >= kFloorVisibleShare) {
        EXPECT_TRUE(graded.floor_found) << g.name << ": " << parts.floor.reason;
        if (graded.floor_found) {
          EXPECT_LT(std::abs(graded.floor_height_error), kFloorHeightGate) << g.name;
        }
      }
      if (graded.floor_found) {
        EXPECT_LT(graded.floor_beyond, kViewFloorBeyondGate) << g.name;
      }
      if (graded.rim_visible == 0) {
        EXPECT_FALSE(graded.wheel_found) << g.name << ": a false wheel";
      }
      if (graded.wheel_found) diameter_errors.push_back(std::abs(graded.wheel_diameter_error));
    }
  }
  if (!diameter_errors.empty()) {
    std::sort(diameter_errors.begin(), diameter_errors.end());
    EXPECT_LT(diameter_errors[diameter_errors.size() / 2], kViewDiameterMedianGate);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalog, VehiclePartsAccuracyTest,
                         ::testing::ValuesIn(testing::CatalogCases({3})), testing::CatalogCaseName);

}  // namespace
}  // namespace ingress::perception

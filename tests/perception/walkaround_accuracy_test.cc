// Perception on simulated scenes graded against their truth: every catalog
// vehicle at a random pose with clutter and its 100-frame walkaround model, on which the rectangle
// is graded (testing::ExpectRectangleMatchesTheTruth) and the parts are found (front and back
// decided by the parts); then twelve views of it, the paper's four presets and two random
// placements, each with the Xtion and the tilting Hokuyo, rectified from a noisy head report and
// registered to the model; on the four presets the parts are found too (front and back as the
// model has them). One walkaround serves all three stages: it is most of a scene's cost.
//
// Registration: the estimate is where the registration puts the sensor in the model's
// vehicle frame; the truth is the true head pose taken into that frame through the model's own
// rectification and rectangle, so the grade is the registration's alone. The issue asks for
// translation under 2 cm and yaw under 0.5 deg after ICP for 95 % of the views whose footprint is
// at least 20 % vehicle, and ambiguous or empty views flagged: reached on seeds 1 to 3 (279 of 288,
// 96.9 %). Gated per scene, so that it does not get worse: the median translation error under 3
// cm, at least 11 eligible views within the targets (the fewest on seeds 1 to 3), and no view that
// says "registered" while more than 10 cm or 2 deg off (marked SILENT in its row; none on seeds 1
// to 3).
//
// Parts: taken into the truth's vehicle frame through the model's own rectification and
// rectangle, so rectangle and registration errors count. How much of a part a view holds comes
// from the simulated labels (scenarios::GradeVisibility): the share of the true floor's 2 cm
// cells with a floor point, and of the rim's 10 deg sectors with a rim point. Each model and
// preset view prints a row: vehicle, view, floor visible, found, height error, overshoot beyond
// the true floor, worst edge error; rim visible, found, diameter, centre and tilt errors, spokes
// found and the worst one's angle error; seat height and front, dashboard rear and top errors, in
// mm and deg; pedals found of the true ones and their mean centre error (mm). A view's wheel is
// fitted from its sensor (perception::PerceiveView, the library's own chain), as ingress perceive
// does.
//
// CI runs seed 1. For the issues' tables run the program with more seeds:
// INGRESS_ACCURACY_SEEDS=1,2,3 build/dev/tests/perception_walkaround_accuracy_test
#include <gtest/gtest.h>
#include <pcl/common/io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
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
// Gates: the targets where they are reached, else what is reached, so
// that no change makes them worse.
constexpr double kFloorHeightGate = 0.01;  // m, models and views >= 30 % floor
constexpr double kFloorVisibleShare = 0.3;
// m (reached on seeds 1 to 3: 4.0 mm)
constexpr double kModelFloorBeyondGate = 0.03;
constexpr double kViewFloorBeyondGate = 0.03;  // m (reached on seeds 1 to 3: 16.4 mm)
// m: every edge of a model's floor rectangle this close to the true floor's (the issue asks 5 cm
// when the floor is fully visible; the walkaround sees the models' floors but for strips at the
// seat front and under the dashboard; reached on seeds 1 to 3: at most 33 mm, median 17.6 mm).
constexpr double kModelFloorEdgeGate = 0.05;
// m, each model (the issue asks 5 mm median; reached on seeds 1 to 3: median 4.3 mm, the rim
// always small; worst 5.7 mm on kawasaki_mule_4000 seed 1)
constexpr double kModelWheelDiameterGate = 0.008;
// m, models and preset views with at least half the rim in view (reached on seeds 1 to
// 3: models median 6.9 mm, worst 10.2; views median 7.1 mm Xtion, 6.8 mm Hokuyo, worst 13.8)
constexpr double kWheelCentreGate = 0.02;
constexpr double kWheelTiltGate = 3 * kDeg;  // models and views (views at most 0.7 deg)
constexpr double kRimVisibleShare = 0.5;
// m, per scene, the upper median of its preset views' (the issue asks 5 mm over all, reached:
// median 0.5 mm Xtion, 2.5 mm Hokuyo; per scene at most 8.0 mm, on deere_r_gator seed 1)
constexpr double kViewDiameterMedianGate = 0.010;
// deg: every spoke found from the driver's side (where the robot grips the wheel) lies this close
// to a true one (measured on seeds 1 to 3: at most 5.9 deg; the issue sets no target).
constexpr double kDriverSideSpokeGate = 10;
// Registration (the targets, and the gates at what is reached).
constexpr double kTranslationTarget = 0.02;  // m
constexpr double kYawTarget = 0.5 * kDeg;
constexpr double kGrossTranslation = 0.10;  // m: a "registered" view this wrong is a lie
constexpr double kGrossYaw = 2 * kDeg;
constexpr double kEligibleVehicleShare = 0.2;
constexpr double kMedianTranslationGate = 0.03;  // m
constexpr int kMinAccurateViews = 11;            // per scene, of 12

using models::PartLabel;
using testing::CatalogCase;

// The share of a view's non-ground points within the view range that lie on the vehicle.
double VehicleShare(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                    const std::vector<PartLabel>& labels, double range) {
  std::size_t vehicle = 0, total = 0;
  for (std::size_t i = 0; i < cloud.size() && i < labels.size(); ++i) {
    const auto& p = cloud[i];
    if (!std::isfinite(p.x) || p.getVector3fMap().norm() > range) continue;
    if (labels[i] == PartLabel::kNone || labels[i] == PartLabel::kGround) continue;
    ++total;
    vehicle += labels[i] != PartLabel::kClutter;
  }
  return total == 0 ? 0.0 : static_cast<double>(vehicle) / static_cast<double>(total);
}

struct RegistrationGrade {
  double translation_error = NAN, yaw_error = NAN;
  bool silent = false;    // says "registered" while grossly off
  bool accurate = false;  // registered within the registration targets
};

// `actual` is the true head pose in the model's vehicle frame.
RegistrationGrade GradeRegistration(const ViewRegistration& r,
                                    const Eigen::Isometry3d& rectified_from_input,
                                    const Eigen::Isometry3d& actual) {
  RegistrationGrade g;
  const Eigen::Isometry3d estimate = r.vehicle_from_rectified * rectified_from_input;
  g.translation_error = (estimate.translation() - actual.translation()).head<2>().norm();
  g.yaw_error = std::abs(AngleDifference(Transform2D::FromIsometry(estimate).theta,
                                         Transform2D::FromIsometry(actual).theta));
  const bool registered = r.status == RegistrationStatus::kRegistered;
  g.silent = registered && (g.translation_error > kGrossTranslation || g.yaw_error > kGrossYaw);
  g.accurate = registered && g.translation_error < kTranslationTarget && g.yaw_error < kYawTarget;
  return g;
}

void PrintRegistrationRow(const CatalogCase& c, const std::string& view, double share,
                          const ViewRegistration& r, const RegistrationGrade& g) {
  std::printf("| %-26s | %llu | %-9s | %4.0f%% | %-14s | %6.1f | %5.2f | %4.2f | %5.1f |%s\n",
              c.vehicle.c_str(), static_cast<unsigned long long>(c.seed), view.c_str(), 100 * share,
              std::string(RegistrationStatusName(r.status)).c_str(), g.translation_error * 1000,
              g.yaw_error / kDeg, r.peak_ratio,
              r.timing.search_ms + r.timing.second_peak_ms + r.timing.icp_ms + r.timing.tilt_icp_ms,
              g.silent ? " SILENT" : "");
}

struct Grade {
  std::string name;
  double floor_visible = 1, rim_visible = 1;
  bool floor_found = false, wheel_found = false;
  std::string floor_status, wheel_status;
  double floor_height_error = NAN, floor_beyond = NAN, floor_edge_error = NAN;
  double wheel_diameter_error = NAN, wheel_centre_error = NAN, wheel_tilt_error = NAN;
  double seat_height_error = NAN, seat_front_error = NAN, dash_rear_error = NAN,
         dash_top_error = NAN;
  int pedals = 0, true_pedals = 0;
  double pedal_error = NAN;  // the mean distance from a pedal found to the nearest true one
  int spokes = 0;            // found
  double spoke_error = NAN;  // deg: the worst found spoke's distance to the nearest true one
};

Grade GradeParts(const VehicleParts& p, const Eigen::Isometry3d& truth_from_estimate,
                 const models::VehicleTruth& truth) {
  Grade g;
  g.floor_status = PartStatusName(p.floor.status);
  g.wheel_status = PartStatusName(p.wheel.status);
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
    g.spokes = static_cast<int>(p.wheel.spoke_angles.size());
    for (const double found : p.wheel.spoke_angles) {
      double nearest = INFINITY;
      for (const double angle : w.spoke_angles) {
        nearest = std::min(nearest, std::abs(AngleDifference(found, angle)));
      }
      g.spoke_error =
          std::isnan(g.spoke_error) ? nearest / kDeg : std::max(g.spoke_error, nearest / kDeg);
    }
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
  // The pedals as the harness grades them (scenarios/grading.h), the oracle of metrics.csv.
  scenarios::MetricRow row;
  scenarios::GradeParts(p, truth_from_estimate, truth, row);
  g.pedals = static_cast<int>(row.Get("pedals_found"));
  g.true_pedals = static_cast<int>(row.Get("pedals_true"));
  g.pedal_error = row.Get("pedal_centre_error_m");
  return g;
}

void PrintPartsRow(const std::string& vehicle, const Grade& g) {
  std::printf(
      "| %-20s | %-9s | %3.0f%% | %-11s | %5.1f | %5.1f | %5.1f | %3.0f%% | %-11s | %5.1f | %5.1f "
      "| "
      "%5.1f "
      "| %d %5.1f | %5.1f | %5.1f | %5.1f | %5.1f | %d/%d %5.1f |\n",
      vehicle.c_str(), g.name.c_str(), 100 * g.floor_visible, g.floor_status.c_str(),
      g.floor_height_error * 1000, g.floor_beyond * 1000, g.floor_edge_error * 1000,
      100 * g.rim_visible, g.wheel_status.c_str(), g.wheel_diameter_error * 1000,
      g.wheel_centre_error * 1000, g.wheel_tilt_error, g.spokes, g.spoke_error,
      g.seat_height_error * 1000, g.seat_front_error * 1000, g.dash_rear_error * 1000,
      g.dash_top_error * 1000, g.pedals, g.true_pedals, g.pedal_error * 1000);
}

class WalkaroundAccuracyTest : public ::testing::TestWithParam<CatalogCase> {};

TEST_P(WalkaroundAccuracyTest, RectangleViewsAndPartsLandOnTheTruth) {
  const CatalogCase& c = GetParam();
  std::mt19937_64 rng(c.seed);
  testing::WalkaroundScene s;
  ASSERT_NO_FATAL_FAILURE(testing::MakeWalkaroundScene(c, rng, s));
  testing::ExpectRectangleMatchesTheTruth(c, s);
  const Config& config = s.config;
  const models::VehicleTruth& truth = s.truth;
  const ModelPerception& perceived = *s.perceived;
  const VehicleRectangle& rectangle = perceived.scene.vehicle.rectangle;

  // The fused model: front and back, driver side, and the parts.
  const VehicleParts& model = perceived.parts;
  ASSERT_TRUE(model.front_resolved()) << model.front_evidence;
  const Eigen::Isometry3d truth_from_world = s.scene.placement.WorldFromVehicle().inverse();
  const Eigen::Isometry3d truth_from_rectangle =
      scenarios::TruthFromRectangle(truth_from_world, perceived.scene);
  const Eigen::Isometry3d truth_from_model = scenarios::TruthFromParts(truth_from_rectangle, model);
  EXPECT_GT((truth_from_model.linear() * Eigen::Vector3d::UnitX()).x(), 0)
      << "front and back swapped: " << model.front_evidence;
  const DriverSide drive =
      truth.drive == models::DriveSide::kLeft ? DriverSide::kLeft : DriverSide::kRight;
  Grade model_grade = GradeParts(model, truth_from_model, truth);
  model_grade.name = "model";
  PrintPartsRow(c.vehicle, model_grade);
  EXPECT_TRUE(model_grade.floor_found) << model.floor.reason;
  if (model_grade.floor_found) {
    EXPECT_LT(std::abs(model_grade.floor_height_error), kFloorHeightGate);
    EXPECT_LT(model_grade.floor_beyond, kModelFloorBeyondGate);
    EXPECT_LT(model_grade.floor_edge_error, kModelFloorEdgeGate);
  }
  // Found in every model of seeds 1 to 3.
  EXPECT_TRUE(model_grade.wheel_found) << model.wheel.reason;
  if (model_grade.wheel_found) {
    EXPECT_EQ(model.driver_side, drive);
    EXPECT_LT(std::abs(model_grade.wheel_diameter_error), kModelWheelDiameterGate);
    EXPECT_LT(model_grade.wheel_centre_error, kWheelCentreGate);
    EXPECT_LT(std::abs(model_grade.wheel_tilt_error), kWheelTiltGate / kDeg);
  }

  // The views: the four presets (parts graded too), then two random placements looking at it.
  ASSERT_TRUE(perceived.target) << perceived.target_error;
  const Eigen::Isometry3d vehicle_from_world =
      RectifiedFromVehicle(rectangle).inverse() * perceived.scene.ground.rectified_from_input;
  struct Head {
    std::string name;
    Eigen::Isometry3d pose;
    bool preset;
  };
  std::vector<Head> heads;
  for (const sensors_sim::ViewPreset view : sensors_sim::kAllViews) {
    heads.push_back({std::string(sensors_sim::ViewShortName(view)),
                     sensors_sim::PresetPose(view, truth, s.scene.placement), true});
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Isometry3d world_from_vehicle = s.scene.placement.WorldFromVehicle();
  for (int k = 0; k < 2; ++k) {
    const double angle = 2 * std::numbers::pi * u(rng);
    const double reach = 0.7 + 0.5 * u(rng);
    const Eigen::Vector3d eye(std::cos(angle) * (truth.footprint.length / 2 + reach),
                              std::sin(angle) * (truth.footprint.width / 2 + reach),
                              1.2 + 0.3 * u(rng));
    const Eigen::Vector3d look(truth.footprint.length * (u(rng) - 0.5) / 2,
                               truth.footprint.width * (u(rng) - 0.5) / 2, 0.5);
    heads.push_back({"R" + std::to_string(k + 1),
                     sensors_sim::LookAt(world_from_vehicle * eye, world_from_vehicle * look),
                     false});
  }

  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  int eligible = 0, eligible_missed = 0, silent_views = 0, stream = 0;
  std::vector<double> translation_errors, diameter_errors;
  for (const Head& head : heads) {
    for (const bool laser : {false, true}) {
      const std::string name = head.name + (laser ? " hok" : " xtion");
      pcl::PointCloud<pcl::PointXYZ> cloud;
      std::vector<PartLabel> labels;
      const std::uint64_t seed = c.seed * 1000 + stream++;
      if (laser) {
        const sensors_sim::HokuyoSweep sweep = sensors_sim::HokuyoSimulator{
            sensors_sim::HokuyoConfig{}}.Sweep(*s.rendered.world, head.pose, seed);
        pcl::copyPointCloud(sweep.cloud, cloud);
        labels = sweep.labels;
      } else {
        auto frame = xtion.Capture(*s.rendered.world, *s.rendered.renderer, head.pose, seed);
        ASSERT_TRUE(frame.ok()) << frame.error().Message();
        cloud = frame.value().cloud;
        labels = frame.value().labels;
      }
      const double share = VehicleShare(cloud, labels, config.ground.view_max_range);
      const sensors_sim::HeadReport report =
          sensors_sim::ReportHead(head.pose, sensors_sim::HeadReportError{}, seed + 500);
      auto view =
          PerceiveView(cloud, {report.height, report.pitch, report.roll}, perceived, config);
      if (view.ok()) {
        const RegistrationGrade g = GradeRegistration(view.value().registration,
                                                      view.value().rectified.rectified_from_input,
                                                      vehicle_from_world * head.pose);
        PrintRegistrationRow(c, name, share, view.value().registration, g);
        translation_errors.push_back(g.translation_error);
        silent_views += g.silent;
        if (share >= kEligibleVehicleShare) {
          ++eligible;
          eligible_missed += !g.accurate;
        }
      } else {
        std::printf("| %-26s | %llu | %-9s | %4.0f%% | %s |\n", c.vehicle.c_str(),
                    static_cast<unsigned long long>(c.seed), name.c_str(), 100 * share,
                    view.error().Message().c_str());
        eligible += share >= kEligibleVehicleShare;
        eligible_missed += share >= kEligibleVehicleShare;
      }
      if (!head.preset) continue;

      // The parts of a preset view.
      ASSERT_TRUE(view.ok()) << name << ": " << view.error().Message();
      scenarios::MetricRow visibility;
      scenarios::GradeVisibility(cloud, labels, truth_from_world * head.pose, truth,
                                 config.ground.view_max_range, visibility);
      if (!view.value().registered()) {
        std::printf("| %-20s | %-9s | not registered: %s |\n", c.vehicle.c_str(), name.c_str(),
                    view.value().registration.reason.c_str());
        continue;
      }
      const VehicleParts& parts = *view.value().parts;
      Grade graded =
          GradeParts(parts, scenarios::TruthFromParts(truth_from_rectangle, parts), truth);
      graded.name = name;
      graded.floor_visible = visibility.Get("floor_visible");
      graded.rim_visible = visibility.Get("rim_visible");
      PrintPartsRow(c.vehicle, graded);
      if (graded.floor_visible >= kFloorVisibleShare) {
        EXPECT_TRUE(graded.floor_found) << name << ": " << parts.floor.reason;
        if (graded.floor_found) {
          EXPECT_LT(std::abs(graded.floor_height_error), kFloorHeightGate) << name;
        }
      }
      if (graded.floor_found) {
        EXPECT_LT(graded.floor_beyond, kViewFloorBeyondGate) << name;
      }
      if (graded.rim_visible == 0) {
        EXPECT_FALSE(graded.wheel_found) << name << ": a false wheel";
      }
      if (graded.wheel_found) diameter_errors.push_back(std::abs(graded.wheel_diameter_error));
      if (graded.wheel_found && graded.rim_visible >= kRimVisibleShare) {
        EXPECT_LT(graded.wheel_centre_error, kWheelCentreGate) << name;
        EXPECT_LT(std::abs(graded.wheel_tilt_error), kWheelTiltGate / kDeg) << name;
      }
      if (head.name == sensors_sim::ViewShortName(sensors_sim::ViewPreset::kDriverSteering) &&
          graded.spokes > 0) {
        EXPECT_LT(graded.spoke_error, kDriverSideSpokeGate) << name;
      }
    }
  }

  EXPECT_GE(eligible, 6);
  EXPECT_GE(eligible - eligible_missed, kMinAccurateViews);
  std::printf("%s seed %llu: %d of %d eligible views within 2 cm and 0.5 deg, %d silent\n",
              c.vehicle.c_str(), static_cast<unsigned long long>(c.seed),
              eligible - eligible_missed, eligible, silent_views);
  EXPECT_EQ(silent_views, 0);
  ASSERT_FALSE(translation_errors.empty());
  std::sort(translation_errors.begin(), translation_errors.end());
  EXPECT_LT(translation_errors[translation_errors.size() / 2], kMedianTranslationGate);
  if (!diameter_errors.empty()) {
    std::sort(diameter_errors.begin(), diameter_errors.end());
    EXPECT_LT(diameter_errors[diameter_errors.size() / 2], kViewDiameterMedianGate);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalog, WalkaroundAccuracyTest,
                         ::testing::ValuesIn(testing::CatalogCases(testing::AccuracySeeds({1}))),
                         testing::CatalogCaseName);

}  // namespace
}  // namespace ingress::perception

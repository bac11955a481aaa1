// Grading against closed forms: estimates made from the truth grade as exact, a known shift or
// turn grades as that shift or turn, and the visible shares count what the labels say.
#include "scenarios/grading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"
#include "tests/support/synthetic_cabin.h"

namespace ingress::scenarios {
namespace {

constexpr double kPi = std::numbers::pi;

models::VehicleTruth GolfCart() {
  return models::ComputeTruth(models::BuildVehicle(testing::CatalogSpec("golf_cart")).spec);
}

// The parts as a perfect detector would report them, in the truth's frame.
perception::VehicleParts PerfectParts(const models::VehicleTruth& t) {
  perception::VehicleParts p;
  p.front_status = perception::FrontStatus::kVoted;
  p.floor.status = perception::PartStatus::kFound;
  p.floor.height = t.floor.height;
  p.floor.rectangle = {t.floor.x_min, t.floor.x_max, t.floor.y_min, t.floor.y_max};
  p.floor.complete = true;
  p.wheel.status = perception::PartStatus::kFound;
  p.wheel.centre = t.steering_wheel.centre;
  p.wheel.radius = t.steering_wheel.radius;
  p.wheel.tilt = t.steering_wheel.tilt;
  p.wheel.tube_radius = t.steering_wheel.tube_radius;
  p.seat.status = perception::PartStatus::kFound;
  p.seat.height = t.seat.height;
  p.seat.front_x = t.seat.front_x;
  p.dashboard.status = perception::PartStatus::kFound;
  p.dashboard.rear_x = t.dashboard.rear_x;
  p.dashboard.top_z = t.dashboard.top_z;
  p.pedals.status = perception::PartStatus::kFound;
  for (const models::AxisBox& b : t.pedals) p.pedals.pedals.push_back({b.min, b.max});
  p.driver_side = t.drive == models::DriveSide::kLeft ? perception::DriverSide::kLeft
                                                      : perception::DriverSide::kRight;
  return p;
}

TEST(GradingTest, APerfectEstimateGradesAsExact) {
  const models::VehicleTruth truth = GolfCart();
  MetricRow row;
  GradeParts(PerfectParts(truth), Eigen::Isometry3d::Identity(), truth, row);
  for (const char* zero :
       {"floor_height_error_m", "floor_beyond_m", "floor_edge_error_m", "wheel_diameter_error_m",
        "wheel_centre_error_m", "wheel_tilt_error_deg", "wheel_tube_error_m", "seat_height_error_m",
        "seat_front_error_m", "dash_rear_error_m", "dash_top_error_m", "pedal_centre_error_m"}) {
    EXPECT_NEAR(row.Get(zero), 0, 1e-12) << zero;
  }
  for (const char* one :
       {"floor_found", "floor_iou", "floor_conservative", "floor_complete", "wheel_found",
        "seat_found", "dash_found", "pedals_found_share", "front_resolved", "front_correct",
        "driver_side_resolved", "driver_side_correct"}) {
    EXPECT_NEAR(row.Get(one), 1, 1e-12) << one;
  }
  EXPECT_EQ(row.Get("pedals_found"), row.Get("pedals_true"));
  EXPECT_NEAR(row.Get("wheel_diameter_m"), 2 * truth.steering_wheel.radius, 1e-12);
}

TEST(GradingTest, AShiftedEstimateGradesAsTheShift) {
  const models::VehicleTruth truth = GolfCart();
  const double d = 0.05;
  MetricRow row;
  GradeParts(PerfectParts(truth), Eigen::Isometry3d(Eigen::Translation3d(d, 0, 0)), truth, row);
  EXPECT_NEAR(row.Get("floor_edge_error_m"), d, 1e-12);
  EXPECT_NEAR(row.Get("floor_beyond_m"), d, 1e-12);
  const double l = truth.floor.x_max - truth.floor.x_min;
  EXPECT_NEAR(row.Get("floor_iou"), (l - d) / (l + d), 1e-12);
  EXPECT_EQ(row.Get("floor_conservative"), 0);  // 5 cm past the floor's front
  EXPECT_NEAR(row.Get("floor_height_error_m"), 0, 1e-12);
  EXPECT_NEAR(row.Get("wheel_centre_error_m"), d, 1e-12);
  EXPECT_NEAR(row.Get("seat_front_error_m"), d, 1e-12);
  EXPECT_NEAR(row.Get("dash_rear_error_m"), d, 1e-12);
  EXPECT_NEAR(row.Get("pedal_centre_error_m"), d, 1e-12);
}

TEST(GradingTest, FrontAndDriverSideAreGradedAgainstTheTruth) {
  const models::VehicleTruth truth = GolfCart();
  // The same parts taken into a frame turned by 180 deg: the estimate's front is the truth's back.
  MetricRow turned;
  GradeParts(PerfectParts(truth),
             Eigen::Isometry3d(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ())), truth, turned);
  EXPECT_EQ(turned.Get("front_correct"), 0);
  perception::VehicleParts wrong_side = PerfectParts(truth);
  wrong_side.driver_side = wrong_side.driver_side == perception::DriverSide::kLeft
                               ? perception::DriverSide::kRight
                               : perception::DriverSide::kLeft;
  wrong_side.front_status = perception::FrontStatus::kTied;
  MetricRow row;
  GradeParts(wrong_side, Eigen::Isometry3d::Identity(), truth, row);
  EXPECT_EQ(row.Get("driver_side_correct"), 0);
  EXPECT_TRUE(std::isnan(row.Get("front_correct")));  // not resolved: not graded
}

// The synthetic cabin's parts as a vehicle truth (vehicle frame, +x front).
models::VehicleTruth CabinTruth(const testing::SyntheticCabin& c) {
  models::VehicleTruth t;
  t.drive = c.wheel_centre.y() > 0 ? models::DriveSide::kLeft : models::DriveSide::kRight;
  t.footprint = {0, 0, 0, c.length, c.width};
  t.floor = {c.floor_height, c.floor_x_min, c.floor_x_max, -c.floor_half_width, c.floor_half_width};
  t.seat.front_x = c.floor_x_min, t.seat.height = c.seat_height;
  t.dashboard = {c.floor_x_max, c.dash_height, -c.floor_half_width, c.floor_half_width};
  t.steering_wheel.centre = c.wheel_centre;
  t.steering_wheel.normal = {-std::sin(c.wheel_tilt), 0, std::cos(c.wheel_tilt)};
  t.steering_wheel.radius = c.wheel_radius, t.steering_wheel.tilt = c.wheel_tilt;
  t.steering_wheel.tube_radius = c.tube_radius;
  for (const auto& p : c.pedals) {
    t.pedals.push_back(
        {{p.x_min, p.y_min, c.floor_height}, {p.x_max, p.y_max, c.floor_height + p.height}});
  }
  return t;
}

TEST(GradingTest, AViewIsGradedInItsOwnFrameWhereTheModelLeftFrontAndBackOpen) {
  // The model holds nothing that tells front from back; the view, registered into the vehicle
  // rectangle's frame whose +x is the truth's rear, tells them apart by itself.
  const testing::SyntheticCabin cabin;
  const models::VehicleTruth truth = CabinTruth(cabin);
  const perception::VehicleExtent extent{cabin.length, cabin.width};
  const perception::Config config;
  const perception::VehicleParts model =
      perception::FindVehicleParts(pcl::PointCloud<pcl::PointXYZ>{}, extent, config);
  ASSERT_FALSE(model.front_resolved());
  const perception::VehicleParts view = perception::FindVehicleParts(
      testing::TurnedAround(testing::CabinCloud(cabin)), extent, config, &model);
  ASSERT_TRUE(view.front_resolved()) << view.front_evidence;
  ASSERT_TRUE(view.flipped);
  const Eigen::Isometry3d truth_from_rectangle(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()));

  MetricRow own;
  GradeParts(view, TruthFromParts(truth_from_rectangle, view), truth, own);
  EXPECT_EQ(own.Get("front_resolved"), 1);
  EXPECT_EQ(own.Get("front_correct"), 1);
  EXPECT_EQ(own.Get("front_votes"), 7);  // the wheel's lean (3), the floor and the wheel (2 each)
  EXPECT_EQ(own.Get("front_margin"), 7);  // all three agree
  EXPECT_EQ(own.Get("driver_side_resolved"), 1);
  EXPECT_EQ(own.Get("driver_side_correct"), 1);
  EXPECT_EQ(own.Get("pedals_found_share"), 1);
  for (const char* small : {"seat_front_error_m", "dash_rear_error_m", "floor_edge_error_m",
                            "wheel_centre_error_m", "pedal_centre_error_m"}) {
    EXPECT_LT(own.Get(small), 0.02) << small;
  }
  // In the model's frame (not turned) the same estimates would be graded mirrored.
  MetricRow mirrored;
  GradeParts(view, TruthFromParts(truth_from_rectangle, model), truth, mirrored);
  EXPECT_GT(mirrored.Get("dash_rear_error_m"), 0.8);  // the face at -0.45 m for +0.45 m
  EXPECT_EQ(mirrored.Get("front_correct"), 0);

  // A view that decided the other way reports the same numbers in the frame turned round: its
  // front is wrong and its parts are far off.
  perception::VehicleParts wrong = view;
  wrong.flipped = false;
  MetricRow wrong_row;
  GradeParts(wrong, TruthFromParts(truth_from_rectangle, wrong), truth, wrong_row);
  EXPECT_EQ(wrong_row.Get("front_resolved"), 1);
  EXPECT_EQ(wrong_row.Get("front_correct"), 0);
  for (const char* large : {"dash_rear_error_m", "wheel_centre_error_m", "pedal_centre_error_m"}) {
    EXPECT_GT(wrong_row.Get(large), 0.3) << large;
  }
}

TEST(GradingTest, AnUnresolvedFrontIsGradedAsUnresolvedWithItsVotes) {
  perception::VehicleParts parts;
  parts.front_status = perception::FrontStatus::kTied;
  parts.front_votes = 0, parts.front_votes_cast = 4;
  MetricRow row;
  GradeParts(parts, Eigen::Isometry3d::Identity(), GolfCart(), row);
  EXPECT_EQ(row.Get("front_resolved"), 0);
  EXPECT_EQ(row.Get("front_votes"), 4);
  EXPECT_EQ(row.Get("front_margin"), 0);
  EXPECT_TRUE(std::isnan(row.Get("front_correct")));
  EXPECT_EQ(row.Get("driver_side_resolved"), 0);  // not searched without a front
  EXPECT_EQ(row.Get("pedals_found_share"), 0);
}

TEST(GradingTest, AMissingPartHasNoErrorOnlyNotFound) {
  const models::VehicleTruth truth = GolfCart();
  perception::VehicleParts parts;  // nothing found
  MetricRow row;
  GradeParts(parts, Eigen::Isometry3d::Identity(), truth, row);
  EXPECT_EQ(row.Get("floor_found"), 0);
  EXPECT_EQ(row.Get("wheel_found"), 0);
  EXPECT_TRUE(std::isnan(row.Get("floor_height_error_m")));
  EXPECT_TRUE(std::isnan(row.Get("wheel_diameter_error_m")));
  EXPECT_TRUE(std::isnan(row.Get("driver_side_correct")));
}

TEST(GradingTest, RegistrationErrorIsTheGroundPlaneOffset) {
  perception::ViewRegistration registration;
  registration.status = perception::RegistrationStatus::kRegistered;
  registration.timing.search_ms = 2, registration.timing.icp_ms = 3;
  const Eigen::Isometry3d truth_from_sensor = Eigen::Translation3d(1, 2, 1.3) *
                                              Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                              Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY());
  const double yaw = 1.5 * kPi / 180;
  const Eigen::Isometry3d estimate = Eigen::Translation3d(0.03, -0.04, 0.2) *
                                     Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                     truth_from_sensor;
  MetricRow row;
  GradeRegistration(registration, estimate, truth_from_sensor, row);
  EXPECT_EQ(row.Get("registered"), 1);
  // The yaw turns the sensor about the truth's origin, which moves its position too.
  const Eigen::Vector3d moved = estimate.translation() - truth_from_sensor.translation();
  EXPECT_NEAR(row.Get("reg_translation_error_m"), moved.head<2>().norm(), 1e-12);
  EXPECT_NEAR(row.Get("reg_yaw_error_deg"), 1.5, 1e-9);
  EXPECT_EQ(row.Get("time_registration_ms"), 5);
  // Its parts: the search with the view's heightmap; the second peak and the tilt correction,
  // which did not run, have no value.
  EXPECT_EQ(row.Get("time_reg_search_ms"), 2);
  EXPECT_EQ(row.Get("time_reg_icp_ms"), 3);
  EXPECT_TRUE(std::isnan(row.Get("time_reg_second_peak_ms")));
  EXPECT_TRUE(std::isnan(row.Get("time_reg_tilt_ms")));
  registration.timing.heightmap_ms = 0.5, registration.timing.tilt_icp_ms = 1.5;
  MetricRow tilted;
  GradeRegistration(registration, estimate, truth_from_sensor, tilted);
  EXPECT_EQ(tilted.Get("time_reg_search_ms"), 2.5);
  EXPECT_EQ(tilted.Get("time_reg_tilt_ms"), 1.5);
  EXPECT_EQ(tilted.Get("time_registration_ms"), 7);
  registration.status = perception::RegistrationStatus::kNotRegistered;
  MetricRow failed;
  GradeRegistration(registration, estimate, truth_from_sensor, failed);
  EXPECT_EQ(failed.Get("registered"), 0);
  EXPECT_TRUE(std::isnan(failed.Get("reg_translation_error_m")));
}

TEST(GradingTest, VisibleSharesCountTheLabelledCellsAndSectors) {
  const models::VehicleTruth truth = GolfCart();
  const auto& f = truth.floor;
  const auto& w = truth.steering_wheel;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<models::PartLabel> labels;
  // Every 2 cm floor cell of the rear half, once; the rim's upper half, every 5 deg.
  const double cell = 0.02;
  const int cols = static_cast<int>(std::round((f.x_max - f.x_min) / cell));
  const int rows = static_cast<int>(std::round((f.y_max - f.y_min) / cell));
  for (int c = 0; c < cols / 2; ++c) {
    for (int r = 0; r < rows; ++r) {
      cloud.push_back(pcl::PointXYZ(static_cast<float>(f.x_min + (c + 0.5) * cell),
                                    static_cast<float>(f.y_min + (r + 0.5) * cell),
                                    static_cast<float>(f.height)));
      labels.push_back(models::PartLabel::kFloor);
    }
  }
  const Eigen::Vector3d u = (Eigen::Vector3d::UnitZ() - w.normal * w.normal.z()).normalized();
  const Eigen::Vector3d v = w.normal.cross(u);
  for (int k = 0; k < 72; ++k) {
    const double a = (k + 0.5) * 2 * kPi / 72;
    if (std::cos(a) < 0) continue;  // the lower half is hidden
    const Eigen::Vector3d p = w.centre + w.radius * (std::cos(a) * u + std::sin(a) * v);
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
    labels.push_back(models::PartLabel::kSteeringRim);
  }
  MetricRow row;
  GradeVisibility(cloud, labels, Eigen::Isometry3d::Identity(), truth, 100, row);
  EXPECT_NEAR(row.Get("floor_visible"), static_cast<double>(cols / 2) / cols, 1e-9);
  EXPECT_NEAR(row.Get("rim_visible"), 0.5, 1e-9);
  MetricRow far;
  GradeVisibility(cloud, labels, Eigen::Isometry3d::Identity(), truth, 0.01, far);
  EXPECT_EQ(far.Get("floor_visible"), 0);  // every point beyond the range
}

// The model has no labels: its points on the true floor's top count, those 3 cm above (a jacket,
// a door's sill seen as floor by nothing) do not.
TEST(GradingTest, AModelsFloorIsSeenWhereItsPointsLieOnTheTrueFloor) {
  const models::VehicleTruth truth = GolfCart();
  const auto& f = truth.floor;
  const double cell = 0.02;
  const int cols = static_cast<int>(std::round((f.x_max - f.x_min) / cell));
  const int rows = static_cast<int>(std::round((f.y_max - f.y_min) / cell));
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const double lift = c < cols / 4 ? 0.0 : 0.03;  // the rear quarter on the floor
      cloud.push_back(pcl::PointXYZ(static_cast<float>(f.x_min + (c + 0.5) * cell),
                                    static_cast<float>(f.y_min + (r + 0.5) * cell),
                                    static_cast<float>(f.height + lift)));
    }
  }
  MetricRow row;
  GradeModelVisibility(cloud, Eigen::Isometry3d::Identity(), truth, row);
  EXPECT_NEAR(row.Get("floor_visible"), static_cast<double>(cols / 4) / cols, 1e-9);
  EXPECT_EQ(row.Get("rim_visible"), 1);
  // The same points in a frame 1 m off: the transform takes them onto the floor again.
  const Eigen::Isometry3d shift(Eigen::Translation3d(0, 0, -1));
  pcl::PointCloud<pcl::PointXYZ> raised = cloud;
  for (auto& p : raised) p.z += 1;
  MetricRow moved;
  GradeModelVisibility(raised, shift, truth, moved);
  EXPECT_NEAR(moved.Get("floor_visible"), row.Get("floor_visible"), 1e-9);
}

// Three pads, one seen by 12 points, one by 9 (under the threshold), one not at all; the
// detector finds the seen one, the unseen one, and a console half a metre behind them.
TEST(GradingTest, PedalsAreJudgedWhereTheViewSawThemAndAFalsePedalIsCounted) {
  models::VehicleTruth truth = GolfCart();
  const models::AxisBox pad = truth.pedals.at(0);
  truth.pedals.clear();
  for (double dy : {-0.3, 0.0, 0.3}) {
    models::AxisBox b = pad;
    b.min.y() += dy, b.max.y() += dy;
    truth.pedals.push_back(b);
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<models::PartLabel> labels;
  for (int k = 0; k < 12 + 9; ++k) {
    const models::AxisBox& b = truth.pedals[k < 12 ? 0 : 1];
    const Eigen::Vector3d p = b.min + (b.max - b.min) * ((k % 12) + 0.5) / 12.0;
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
    labels.push_back(models::PartLabel::kPedal);
  }
  MetricRow row;
  const std::vector<bool> seen =
      GradeVisibility(cloud, labels, Eigen::Isometry3d::Identity(), truth, 100, row);
  EXPECT_EQ(seen, (std::vector<bool>{true, false, false}));
  EXPECT_EQ(row.Get("pedals_visible"), 1);

  perception::VehicleParts parts = PerfectParts(truth);
  parts.pedals.pedals.erase(parts.pedals.pedals.begin() + 1);  // the 9-point pad is missed
  perception::PartBox console = parts.pedals.pedals[0];
  console.min.x() -= 0.5, console.max.x() -= 0.5;
  parts.pedals.pedals.push_back(console);
  GradeParts(parts, Eigen::Isometry3d::Identity(), truth, row, &seen);
  EXPECT_NEAR(row.Get("pedals_found_share"), 2.0 / 3, 1e-12);
  EXPECT_EQ(row.Get("visible_pedals_found_share"), 1);
  EXPECT_EQ(row.Get("pedals_false"), 1);

  MetricRow model;  // no visibility: every true pedal counts, the visible share does not apply
  GradeParts(parts, Eigen::Isometry3d::Identity(), truth, model);
  EXPECT_TRUE(std::isnan(model.Get("visible_pedals_found_share")));
  EXPECT_EQ(model.Get("pedals_false"), 1);
}

}  // namespace
}  // namespace ingress::scenarios

// View registration on a synthetic vehicle whose geometry and view transform are known: the
// transform recovered to sub-centimetre, the branch and bound equal to the exhaustive search on
// the same candidates, the paper's search agreeing, and views that cannot be registered saying so.
#include "perception/view_registration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "perception/internal/planar_icp.h"

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kLength = 2.4, kWidth = 1.2;

// Points on the horizontal patch [x0, x1] x [y0, y1] at height z, one per step^2 on average, at
// random places (a regular grid would let ICP lock onto a shifted copy of itself).
void AddPatch(std::mt19937& rng, pcl::PointCloud<pcl::PointXYZ>& cloud, double x0, double x1,
              double y0, double y1, double z, double step = 0.025) {
  std::uniform_real_distribution<double> x(x0, x1), y(y0, y1);
  const int count =
      std::max(1, static_cast<int>((x1 - x0 + step) * (y1 - y0 + step) / (step * step)));
  for (int i = 0; i < count; ++i) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(x(rng)), static_cast<float>(y(rng)),
                                  static_cast<float>(z)));
  }
}

// Points on the vertical face from (x0, y0) to (x1, y1), heights [z0, z1], one per step^2.
void AddWall(std::mt19937& rng, pcl::PointCloud<pcl::PointXYZ>& cloud, double x0, double y0,
             double x1, double y1, double z0, double z1, double step = 0.025) {
  std::uniform_real_distribution<double> t(0, 1), z(z0, z1);
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int count =
      std::max(1, static_cast<int>((length + step) * (z1 - z0 + step) / (step * step)));
  for (int i = 0; i < count; ++i) {
    const double a = t(rng);
    cloud.push_back(pcl::PointXYZ(static_cast<float>(x0 + a * (x1 - x0)),
                                  static_cast<float>(y0 + a * (y1 - y0)),
                                  static_cast<float>(z(rng))));
  }
}

// A utility vehicle in its own frame, as a walkaround would fuse it: bed, seat, floor, dashboard,
// hood, and a steering column on the left that breaks the left-right symmetry. Each seed samples
// the surfaces anew, as the model and a view sample them independently.
pcl::PointCloud<pcl::PointXYZ> SyntheticVehicle(std::uint32_t seed = 0) {
  std::mt19937 rng(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  AddPatch(rng, cloud, -1.2, -0.95, -0.6, 0.6, 0.75);        // cargo bed
  AddPatch(rng, cloud, -0.95, -0.85, -0.6, 0.6, 1.15);       // seat back top
  AddPatch(rng, cloud, -0.85, -0.40, -0.6, 0.6, 0.62);       // seat cushion
  AddPatch(rng, cloud, -0.40, 0.55, -0.6, 0.6, 0.30);        // floor
  AddPatch(rng, cloud, 0.55, 0.85, -0.6, 0.6, 0.95);         // dashboard
  AddPatch(rng, cloud, 0.85, 1.2, -0.6, 0.6, 0.80);          // hood
  AddPatch(rng, cloud, 0.35, 0.50, 0.15, 0.45, 1.05);        // steering wheel
  AddPatch(rng, cloud, 0.20, 0.30, -0.30, -0.10, 0.45);      // a cup holder box on the right
  AddWall(rng, cloud, -0.40, -0.6, -0.40, 0.6, 0.30, 0.62);  // seat front
  AddWall(rng, cloud, 0.55, -0.6, 0.55, 0.6, 0.30, 0.95);    // dashboard's rear face
  for (double y : {-0.6, 0.6}) {
    AddWall(rng, cloud, -1.2, y, -0.40, y, 0.15, 0.75);  // body sides behind the floor
    AddWall(rng, cloud, 0.55, y, 1.2, y, 0.15, 0.80);    // and ahead of it
  }
  AddWall(rng, cloud, 1.2, -0.6, 1.2, 0.6, 0.15, 0.80);    // front
  AddWall(rng, cloud, -1.2, -0.6, -1.2, 0.6, 0.15, 0.75);  // back
  return cloud;
}

// The part of `vehicle` within `range` of a sensor standing at `sensor` (vehicle frame), moved into
// a view frame such that vehicle_from_view maps it back; with noise and a clutter box.
pcl::PointCloud<pcl::PointXYZ> ViewOf(const pcl::PointCloud<pcl::PointXYZ>& vehicle,
                                      const Transform2D& vehicle_from_view, double range,
                                      std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  const Transform2D view_from_vehicle = vehicle_from_view.Inverse();
  const Eigen::Vector2d sensor(vehicle_from_view.x, vehicle_from_view.y);
  pcl::PointCloud<pcl::PointXYZ> view;
  for (const auto& p : vehicle) {
    if ((Eigen::Vector2d(p.x, p.y) - sensor).norm() > range) continue;
    const Eigen::Vector2d q = view_from_vehicle.Apply(Eigen::Vector2d(p.x, p.y));
    view.push_back(pcl::PointXYZ(static_cast<float>(q.x()) + noise(rng),
                                 static_cast<float>(q.y()) + noise(rng), p.z + noise(rng)));
  }
  pcl::PointCloud<pcl::PointXYZ> clutter;
  AddPatch(rng, clutter, 0.3, 0.6, 0.9, 1.2, 0.5);  // a box beside the sensor, in the view frame
  view += clutter;
  return view;
}

Config TestConfig() {
  Config config;
  config.ground.removal_height = 0.05;
  return config;
}

RegistrationTarget Target(const Config& config) {
  auto target = RegistrationTarget::Build(SyntheticVehicle(), kLength, kWidth, config);
  EXPECT_TRUE(target.ok()) << target.error().Message();
  return std::move(target).value();
}

// Where the sensor (the view frame's origin) ends up, and the yaw, against the truth.
void ExpectNear(const Transform2D& found, const Transform2D& truth, double metres, double radians) {
  EXPECT_LT(std::hypot(found.x - truth.x, found.y - truth.y), metres)
      << "found (" << found.x << ", " << found.y << ", " << found.theta / kDeg << " deg)";
  EXPECT_LT(std::abs(AngleDifference(found.theta, truth.theta)), radians)
      << "found " << found.theta / kDeg << " deg, truth " << truth.theta / kDeg;
}

TEST(RegistrationTarget, RefusesAnEmptyRectangleOrNoPoints) {
  const Config config = TestConfig();
  EXPECT_FALSE(RegistrationTarget::Build(SyntheticVehicle(), 0, kWidth, config).ok());
  pcl::PointCloud<pcl::PointXYZ> outside;
  outside.push_back(pcl::PointXYZ(5, 5, 1));
  outside.push_back(pcl::PointXYZ(0, 0, 0.01f));  // ground
  auto target = RegistrationTarget::Build(outside, kLength, kWidth, config);
  ASSERT_FALSE(target.ok());
  EXPECT_NE(target.error().what.find("no vehicle point"), std::string::npos);
}

TEST(RegistrationTarget, HeightmapCoversTheRectangleInTheVehicleFrame) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  const Heightmap& h = target.heightmap();
  EXPECT_DOUBLE_EQ(h.origin().x(), -kLength / 2);
  EXPECT_DOUBLE_EQ(h.origin().y(), -kWidth / 2);
  EXPECT_EQ(h.cols(), 240);
  EXPECT_EQ(h.rows(), 120);
  int floor_cells = 0;  // x in [-0.3, 0.1], y in [0, 0.1]: only floor there
  for (int row = 60; row < 70; ++row) {
    for (int col = 90; col < 130; ++col) {
      if (!h.has_data(col, row)) continue;
      EXPECT_NEAR(h.at(col, row), 0.30, 1e-5);
      ++floor_cells;
    }
  }
  EXPECT_GT(floor_cells, 30);  // one point per 6 cells on average
  EXPECT_DOUBLE_EQ(target.coarse_model().heights().resolution(), 0.04);
  EXPECT_DOUBLE_EQ(target.fine_model().heights().resolution(), 0.02);
}

TEST(RegisterView, RecoversTheTransformOfAViewFromTheSide) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  const Transform2D truth{0.1, -1.35, 95 * kDeg};
  const ViewRegistration r =
      RegisterView(target, ViewOf(SyntheticVehicle(101), truth, 2.0, 1), config);
  ASSERT_EQ(r.status, RegistrationStatus::kRegistered) << r.reason;
  ExpectNear(r.best.vehicle_from_view, truth, 0.05, 2 * kDeg);
  ExpectNear(r.vehicle_from_view, truth, 0.01, 0.3 * kDeg);
  EXPECT_GT(r.icp.fitness, 0.9);
  // The second peak scores under second_peak_floor of the best: not looked for. With no floor it
  // is found, and it is the same registration.
  EXPECT_EQ(r.second.score, 0);
  EXPECT_EQ(r.peak_ratio, 0);
  Config unfloored = config;
  unfloored.registration.second_peak_floor = 0;
  const ViewRegistration full =
      RegisterView(target, ViewOf(SyntheticVehicle(101), truth, 2.0, 1), unfloored);
  EXPECT_GT(full.second.score, 0);
  EXPECT_GT(full.peak_ratio, 0);
  EXPECT_LT(full.peak_ratio, config.registration.second_peak_floor);
  EXPECT_EQ(full.best.score, r.best.score);
  ExpectNear(full.vehicle_from_view, r.vehicle_from_view, 1e-9, 1e-9);
  // Trimmed: only points inside the rectangle, all on H_veh's grid.
  ASSERT_FALSE(r.trimmed.empty());
  for (const auto& p : r.trimmed) {
    ASSERT_LE(std::abs(p.x), kLength / 2);
    ASSERT_LE(std::abs(p.y), kWidth / 2);
  }
  EXPECT_EQ(r.trimmed_heightmap.cols(), target.heightmap().cols());
  EXPECT_EQ(r.trimmed_heightmap.origin(), target.heightmap().origin());
}

TEST(RegisterView, BranchAndBoundEqualsTheExhaustiveSearchOnTheSameCandidates) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  for (std::uint32_t seed = 1; seed <= 2; ++seed) {
    const Transform2D truth{-0.3 + 0.4 * seed, 1.3, -80 * kDeg - 0.3 * seed};
    const auto view = ViewOf(SyntheticVehicle(100 + seed), truth, 1.6, seed);
    const ViewRegistration fast = RegisterView(target, view, config, SearchMethod::kBranchAndBound);
    const ViewRegistration exhaustive =
        RegisterView(target, view, config, SearchMethod::kExhaustive);
    EXPECT_EQ(fast.coarse.score, exhaustive.coarse.score) << "seed " << seed;
    EXPECT_EQ(fast.second.score, exhaustive.second.score) << "seed " << seed;
    EXPECT_EQ(fast.best.score, exhaustive.best.score) << "seed " << seed;
    EXPECT_EQ(fast.rotations, exhaustive.rotations);
    EXPECT_GT(fast.search_stats.leaves, 0);
  }
}

TEST(RegisterView, ThePapersSearchFindsTheSameView) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  const Transform2D truth{0.4, 1.4, -100 * kDeg};
  const auto view = ViewOf(SyntheticVehicle(103), truth, 1.6, 3);
  const ViewRegistration paper = RegisterView(target, view, config, SearchMethod::kPaperExhaustive);
  ASSERT_EQ(paper.status, RegistrationStatus::kRegistered) << paper.reason;
  ExpectNear(paper.vehicle_from_view, truth, 0.01, 0.3 * kDeg);
  EXPECT_EQ(paper.second.score, 0);  // the paper's search looks for no second peak
  EXPECT_EQ(paper.rotations, 360 + 21);
}

TEST(RegisterView, TooLittleOfTheVehicleIsNotRegistered) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  std::mt19937 rng(5);
  pcl::PointCloud<pcl::PointXYZ> corner;
  AddPatch(rng, corner, 0.0, 0.2, 0.0, 0.2, 0.3);
  const ViewRegistration r = RegisterView(target, corner, config);
  EXPECT_EQ(r.status, RegistrationStatus::kNotRegistered);
  EXPECT_NE(r.reason.find("registration.min_matched_area"), std::string::npos) << r.reason;

  const ViewRegistration empty = RegisterView(target, pcl::PointCloud<pcl::PointXYZ>(), config);
  EXPECT_EQ(empty.status, RegistrationStatus::kNotRegistered);
  EXPECT_NE(empty.reason.find("no view heightmap"), std::string::npos) << empty.reason;
}

TEST(RegisterView, AViewOfSomethingElseIsNotRegistered) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  // A wall of boxes at heights the vehicle does not have.
  std::mt19937 rng(6);
  pcl::PointCloud<pcl::PointXYZ> other;
  AddPatch(rng, other, -1.0, 1.0, 0.5, 1.5, 1.7);
  AddPatch(rng, other, -1.0, 1.0, -1.5, -0.5, 2.1);
  const ViewRegistration r = RegisterView(target, other, config);
  EXPECT_EQ(r.status, RegistrationStatus::kNotRegistered);
  EXPECT_NE(r.reason.find("too little of the vehicle"), std::string::npos) << r.reason;
}

TEST(RegisterView, ASymmetricVehicleSeenWholeIsAmbiguous) {
  Config config = TestConfig();
  // A plain flat-bed: the same under a half turn.
  std::mt19937 rng(7);
  pcl::PointCloud<pcl::PointXYZ> flatbed;
  AddPatch(rng, flatbed, -1.2, 1.2, -0.6, 0.6, 0.8);
  auto target = RegistrationTarget::Build(flatbed, kLength, kWidth, config);
  ASSERT_TRUE(target.ok());
  const Transform2D truth{0.2, -1.3, 90 * kDeg};
  const ViewRegistration r = RegisterView(target.value(), ViewOf(flatbed, truth, 3.5, 4), config);
  EXPECT_EQ(r.status, RegistrationStatus::kAmbiguous) << r.reason;
  EXPECT_GE(r.peak_ratio, config.registration.ambiguity_ratio);
  EXPECT_NE(r.reason.find("second peak"), std::string::npos);
}

TEST(RegisterView, APeakTheScoreCannotTellFromTheRightOneIsDecidedByIcp) {
  Config config = TestConfig();
  // A flat-bed whose front quarter is 7 cm higher: within the score's 0.1 m height tolerance the
  // half turn matches as many cells, but ICP pairs within 5 cm and the raised deck then fits
  // nothing. Only horizontal faces: the search's height steps hold its position, the faces'
  // normals do not, so the translation-constraint test would call it loose; it is off here.
  config.registration.min_translation_constraint = 0;
  std::mt19937 rng(8);
  pcl::PointCloud<pcl::PointXYZ> stepped;
  AddPatch(rng, stepped, -1.2, 0.6, -0.6, 0.6, 0.8);
  AddPatch(rng, stepped, 0.6, 1.2, -0.6, 0.6, 0.87);
  auto target = RegistrationTarget::Build(stepped, kLength, kWidth, config);
  ASSERT_TRUE(target.ok());
  const Transform2D truth{0.2, -1.3, 90 * kDeg};
  const ViewRegistration r = RegisterView(target.value(), ViewOf(stepped, truth, 3.5, 4), config);
  EXPECT_EQ(r.status, RegistrationStatus::kRegistered) << r.reason;
  EXPECT_GE(std::min(r.peak_ratio, 1 / r.peak_ratio), config.registration.ambiguity_ratio);
  EXPECT_TRUE(r.second_distinct);
  EXPECT_GT(r.icp.fitness, r.second_icp.fitness + config.registration.icp_fitness_margin);
  // The right peak (a plate has little but its rim and the step to hold ICP in x, y and yaw).
  ExpectNear(r.vehicle_from_view, truth, 0.03, 1 * kDeg);
  // The loser is the half turn.
  EXPECT_NEAR(std::abs(AngleDifference(r.second_icp.target_from_source.theta, truth.theta)),
              180 * kDeg, 2 * kDeg);

  // With a margin no fit can clear, the same view is ambiguous and says why.
  config.registration.icp_fitness_margin = 1;
  const ViewRegistration tied =
      RegisterView(target.value(), ViewOf(stepped, truth, 3.5, 4), config);
  EXPECT_EQ(tied.status, RegistrationStatus::kAmbiguous);
  EXPECT_NE(tied.reason.find("registration.icp_fitness_margin"), std::string::npos) << tied.reason;
}

// A view whose rectification is 1 deg off in roll about a sensor 1.4 m up, and 3 cm low: the
// planar registration cannot undo it, the six-degree ICP after it does.
TEST(RegisterView, TheSixDegreeIcpUndoesTheRectificationsTiltAndHeight) {
  const Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  const Transform2D truth{0.1, -1.35, 95 * kDeg};
  const Eigen::Vector3d sensor(0, 0, 1.4);  // in the true rectified frame
  const Eigen::Isometry3d miss = Eigen::Translation3d(sensor - Eigen::Vector3d(0, 0, 0.03)) *
                                 Eigen::AngleAxisd(1 * kDeg, Eigen::Vector3d::UnitX()) *
                                 Eigen::Translation3d(-sensor);
  pcl::PointCloud<pcl::PointXYZ> tilted = ViewOf(SyntheticVehicle(101), truth, 2.0, 1);
  for (auto& p : tilted)
    p.getVector3fMap() = (miss * p.getVector3fMap().cast<double>()).cast<float>();
  const Eigen::Vector3d true_sensor = truth.ToIsometry() * sensor;
  auto sensor_error = [&](const ViewRegistration& r) {
    return ((r.vehicle_from_rectified * (miss * sensor)) - true_sensor).head<2>().norm();
  };

  const ViewRegistration r = RegisterView(target, tilted, config);
  ASSERT_EQ(r.status, RegistrationStatus::kRegistered) << r.reason;
  EXPECT_TRUE(r.tilt_corrected);
  EXPECT_NEAR(r.tilt_correction, 1 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(((r.vehicle_from_rectified * miss) * sensor - true_sensor).z(), 0, 0.005);
  EXPECT_LT(sensor_error(r), 0.006);
  // Its planar part is what vehicle_from_view reports.
  const Transform2D planar = Transform2D::FromIsometry(r.vehicle_from_rectified);
  ExpectNear(r.vehicle_from_view, planar, 1e-9, 1e-9);

  Config planar_only = config;
  planar_only.registration.tilt_icp_iterations = 0;
  const ViewRegistration p = RegisterView(target, tilted, planar_only);
  ASSERT_EQ(p.status, RegistrationStatus::kRegistered) << p.reason;
  EXPECT_FALSE(p.tilt_corrected);
  EXPECT_GT(sensor_error(p), 2 * sensor_error(r));

  // A correction beyond the limit is not kept: the planar result stands.
  Config limited = config;
  limited.registration.max_tilt_correction = 0.5 * kDeg;
  const ViewRegistration l = RegisterView(target, tilted, limited);
  EXPECT_FALSE(l.tilt_corrected);
  EXPECT_GT(l.tilt_correction, 0.5 * kDeg);
  EXPECT_TRUE(l.vehicle_from_rectified.isApprox(p.vehicle_from_rectified, 1e-12));
}

// A grid of points on the plane through `origin` spanned by u and v, 1 cm apart over 0.6 x 0.6 m.
void AddPlane(pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3f& origin,
              const Eigen::Vector3f& u, const Eigen::Vector3f& v) {
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const Eigen::Vector3f p = origin + 0.01f * (i * u + j * v);
      cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
}

// Closed form: a wall facing +x alone gives mean n n^T = diag(1, 0): weakest 0, along y; two
// equal walls facing x and y give diag(0.5, 0.5). Measured where each fit starts (no iteration).
TEST(PlanarIcp, TheTranslationConstraintOfOneWallIsZeroAlongItAndOfTwoIsOneHalf) {
  const PlanarIcpSettings measure_only{0.05, 0, 0.0};
  pcl::PointCloud<pcl::PointXYZ> wall;
  AddPlane(wall, {1, -0.3f, 0.2f}, Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ());
  const PlanarIcp one(wall);
  const TranslationConstraint c1 = one.Align(wall, {}, measure_only).constraint;
  EXPECT_EQ(c1.matched, static_cast<int>(wall.size()));
  EXPECT_NEAR(c1.weakest, 0, 1e-6);
  EXPECT_NEAR(std::abs(c1.weakest_direction.y()), 1, 1e-6);

  pcl::PointCloud<pcl::PointXYZ> corner = wall;
  AddPlane(corner, {-0.3f, 1, 0.2f}, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitZ());
  const PlanarIcp two(corner);
  const TranslationConstraint c2 = two.Align(corner, {}, measure_only).constraint;
  EXPECT_NEAR(c2.weakest, 0.5, 1e-3);
  // The six-degree fit measures the same way.
  const TranslationConstraint c2_rigid =
      two.AlignRigid(ThinForIcp(corner, 0.0), Eigen::Isometry3d::Identity(), measure_only)
          .constraint;
  EXPECT_EQ(c2_rigid.matched, c2.matched);
  EXPECT_NEAR(c2_rigid.weakest, c2.weakest, 1e-12);

  // Nothing within reach: no constraint.
  const RigidFit far = one.AlignRigid(
      ThinForIcp(wall, 0.0), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 5)), measure_only);
  EXPECT_EQ(far.constraint.matched, 0);
  EXPECT_EQ(far.constraint.weakest, 0);
}

TEST(RegisterView, AViewItsSurfacesHoldTooLooselyIsAmbiguous) {
  Config config = TestConfig();
  const RegistrationTarget target = Target(config);
  const Transform2D truth{0.1, -1.35, 95 * kDeg};
  const pcl::PointCloud<pcl::PointXYZ> view = ViewOf(SyntheticVehicle(101), truth, 2.0, 1);
  const ViewRegistration r = RegisterView(target, view, config);
  ASSERT_EQ(r.status, RegistrationStatus::kRegistered) << r.reason;
  EXPECT_GT(r.constraint.weakest, config.registration.min_translation_constraint);
  EXPECT_LE(r.constraint.weakest, 0.5);
  config.registration.min_translation_constraint = 0.5;  // no view has more
  const ViewRegistration strict = RegisterView(target, view, config);
  EXPECT_EQ(strict.status, RegistrationStatus::kAmbiguous);
  EXPECT_NE(strict.reason.find("registration.min_translation_constraint"), std::string::npos)
      << strict.reason;
  ExpectNear(strict.vehicle_from_view, r.vehicle_from_view, 1e-9, 1e-9);  // still the estimate
}

TEST(PlanarIcp, RecoversASmallPlanarOffsetAndLeavesHeightAlone) {
  const PlanarIcp icp(SyntheticVehicle(1));
  const Transform2D truth{0.02, -0.015, 1.0 * kDeg};
  pcl::PointCloud<pcl::PointXYZ> source;
  const Transform2D source_from_target = truth.Inverse();
  for (const auto& p : SyntheticVehicle(2)) {
    const Eigen::Vector2d q = source_from_target.Apply(Eigen::Vector2d(p.x, p.y));
    source.push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()), p.z));
  }
  const PlanarFit fit = icp.Align(source, {}, {0.08, 50, 0.0});
  EXPECT_TRUE(fit.converged);
  ExpectNear(fit.target_from_source, truth, 0.002, 0.05 * kDeg);
  EXPECT_GT(fit.fitness, 0.99);
  // Two independent samplings 2.5 cm apart on average: their nearest points lie about 1 cm apart.
  EXPECT_LT(fit.rms, 0.016);
}

TEST(PlanarIcp, FitnessAndRmsAreThoseOfABruteForceNearestNeighbourSearch) {
  const pcl::PointCloud<pcl::PointXYZ> target = SyntheticVehicle(3);
  const PlanarIcp icp(target);
  // A view offset by more than the distance limit in places, so that some points are in reach
  // and some are not; no iterations: the fit is measured where it starts.
  pcl::PointCloud<pcl::PointXYZ> source = ViewOf(SyntheticVehicle(4), {0.0, 0.0, 0.0}, 1.5, 5);
  const Transform2D start{0.03, -0.02, 2 * kDeg};
  const double reach = 0.04;
  const PlanarFit fit = icp.Align(source, start, {reach, 0, 0.0});
  std::size_t inliers = 0;
  double sum = 0;
  for (const auto& p : source) {
    const Eigen::Vector2d q = start.Apply(Eigen::Vector2d(p.x, p.y));
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : target) {
      nearest = std::min(
          nearest,
          (Eigen::Vector3d(q.x(), q.y(), p.z) - Eigen::Vector3d(t.x, t.y, t.z)).squaredNorm());
    }
    if (nearest <= reach * reach) ++inliers, sum += nearest;
  }
  ASSERT_GT(inliers, source.size() / 10);
  ASSERT_LT(inliers, source.size() * 9 / 10);
  // Every target point has a normal here (the patches are dense), so all are candidates.
  const double matched = static_cast<double>(inliers);
  EXPECT_NEAR(fit.fitness, matched / static_cast<double>(source.size()), 1e-12);
  EXPECT_NEAR(fit.rms, std::sqrt(sum / matched), 1e-4);
}

TEST(PlanarIcp, ASourceThinnedOnceAlignsAsTheCloudItCameFrom) {
  const PlanarIcp icp(SyntheticVehicle(1));
  const pcl::PointCloud<pcl::PointXYZ> source =
      ViewOf(SyntheticVehicle(2), {0.0, 0.0, 0.0}, 2.0, 6);
  const PlanarIcpSettings settings{0.05, 30, 0.04};
  const PlanarIcpSource thinned = ThinForIcp(source, settings.voxel);
  EXPECT_LT(thinned.points->size(), source.size() / 2);
  for (const Transform2D& start : {Transform2D{0.02, 0.01, 1 * kDeg}, Transform2D{-0.03, 0, 0}}) {
    const PlanarFit a = icp.Align(source, start, settings);
    const PlanarFit b = icp.Align(thinned, start, settings);
    EXPECT_EQ(a.fitness, b.fitness);
    EXPECT_EQ(a.target_from_source.x, b.target_from_source.x);
    EXPECT_EQ(a.target_from_source.theta, b.target_from_source.theta);
    ExpectNear(b.target_from_source, {0, 0, 0}, 0.005, 0.2 * kDeg);
  }
}

TEST(HeightOffsetTest, IsTheMedianOverTheCellsWhereTheViewIsLevel) {
  // The model: a deck at 0.5 m, and from column 15 on the top of a side face at 0.6 m. The view
  // 3 cm low: on the deck 21 points a cell spread +-6 mm, whose highest stands 6 mm above their
  // median (where a comparison of the two heightmaps would put the view); on the face 200 points
  // a cell down to 8 cm below its top.
  constexpr int kCells = 40, kFaceFrom = 15;
  Heightmap model({0, 0}, 0.01, kCells, kCells);
  pcl::PointCloud<pcl::PointXYZ> view;
  auto centre = [](int cell) { return static_cast<float>(0.01 * (cell + 0.5)); };
  for (int row = 0; row < kCells; ++row) {
    for (int col = 0; col < kCells; ++col) {
      const bool face = col >= kFaceFrom;
      model.at(col, row) = face ? 0.6f : 0.5f;
      for (int k = 0; k < (face ? 200 : 21); ++k) {
        const float z = face ? 0.59f - 0.0004f * static_cast<float>(k)
                             : 0.47f + 0.0006f * static_cast<float>(k - 10);
        view.emplace_back(centre(col), centre(row), z);
      }
    }
  }
  ASSERT_EQ(model.CellAt(centre(0), centre(0)).value_or(CellIndex{-1, -1}).col, 0);
  // Something the model lacks, far above it, and a point off the grid.
  for (int row = 0; row < kCells; ++row) view.emplace_back(centre(5), centre(row), 0.9f);
  view.emplace_back(5.0f, 5.0f, 0.0f);
  const int deck_cells = kFaceFrom * kCells;
  EXPECT_NEAR(HeightOffset(model, view, 0.1, 0.03, deck_cells, 5), 0.03, 1e-5);
  // Counting the face's cells (spread 8 cm), mostly face: the median is theirs, 5 cm.
  EXPECT_NEAR(HeightOffset(model, view, 0.1, 0.2, deck_cells, 5), 0.05, 1e-3);
  // Too few level cells: no correction.
  EXPECT_EQ(HeightOffset(model, view, 0.1, 0.03, deck_cells + 1, 5), 0.0);
}

}  // namespace
}  // namespace ingress::perception

// View registration on simulated scenes graded against their truth (issue 6): every catalog
// vehicle at a random pose with clutter, its 100-frame walkaround model, and twelve views of it:
// the paper's four presets and two random placements, each with the Xtion and the tilting Hokuyo,
// rectified from a noisy head report. The estimate is where the registration puts the sensor in
// the model's vehicle frame; the truth is the true head pose taken into that same frame through
// the model's own rectification and rectangle, so the grade is the registration's alone (the
// rectangle is graded on the same scene first: testing::ExpectRectangleMatchesTheTruth).
//
// Issue 6 asks for translation under 2 cm and yaw under 0.5 deg after ICP for 95 % of the views
// whose footprint is at least 20 % vehicle, and ambiguous or empty views flagged. That is not
// reached yet (see the issue's note: about 70 % are, and a few views say "registered" while
// decimetres off). Gated here at what is reached, so that it does not get worse: per scene, the
// median translation error of its views under 3 cm (measured: at most 2.1 cm) and at most one
// view that says "registered" while more than 10 cm or 2 deg off (marked SILENT in its row;
// measured: one in 192 over seeds 1 and 2). Each view prints a table row; the share within the
// target is counted. CI runs seed 1 (96 views) to leave room for the parts suite, which renders
// seed 3; add seed 2 here for the full table.
#include <gtest/gtest.h>
#include <pcl/common/io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "perception/ground.h"
#include "perception/scene_vehicle.h"
#include "perception/view_registration.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/sensor_poses.h"
#include "sensors_sim/xtion.h"
#include "tests/support/walkaround_scene.h"

namespace ingress::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kTranslationTarget = 0.02;  // m (issue 6)
constexpr double kYawTarget = 0.5 * kDeg;    // (issue 6)
constexpr double kGrossTranslation = 0.10;   // m: a "registered" view this wrong is a lie
constexpr double kGrossYaw = 2 * kDeg;
constexpr double kEligibleVehicleShare = 0.2;    // (issue 6)
constexpr double kMedianTranslationGate = 0.03;  // m

using testing::CatalogCase;

// The share of a view's non-ground points within the view range that lie on the vehicle.
double VehicleShare(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                    const std::vector<models::PartLabel>& labels, double range) {
  std::size_t vehicle = 0, total = 0;
  for (std::size_t i = 0; i < cloud.size() && i < labels.size(); ++i) {
    const auto& p = cloud[i];
    if (!std::isfinite(p.x) || p.getVector3fMap().norm() > range) continue;
    if (labels[i] == models::PartLabel::kNone || labels[i] == models::PartLabel::kGround) continue;
    ++total;
    vehicle += labels[i] != models::PartLabel::kClutter;
  }
  return total == 0 ? 0.0 : static_cast<double>(vehicle) / static_cast<double>(total);
}

class ViewRegistrationAccuracyTest : public ::testing::TestWithParam<CatalogCase> {};

TEST_P(ViewRegistrationAccuracyTest, ViewsLandWhereTheSensorStood) {
  const CatalogCase& c = GetParam();
  std::mt19937_64 rng(c.seed);
  testing::WalkaroundScene s;
  ASSERT_NO_FATAL_FAILURE(testing::MakeWalkaroundScene(c, rng, s));
  testing::ExpectRectangleMatchesTheTruth(c, s);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const sim::SceneDescription& scene = s.scene;
  const models::VehicleTruth& truth = s.truth;
  testing::RenderedScene& rendered = s.rendered;
  const auto& found = s.found;
  const Config& config = s.config;
  const sensors_sim::XtionSimulator xtion{sensors_sim::XtionConfig{}};
  auto target = RegistrationTarget::FromScene(*found, config);
  ASSERT_TRUE(target.ok()) << target.error().Message();
  const Eigen::Isometry3d vehicle_from_world =
      RectifiedFromVehicle(found->vehicle.rectangle).inverse() * found->ground.rectified_from_input;

  // The four presets, then two random placements around the vehicle looking at it.
  std::vector<std::pair<std::string, Eigen::Isometry3d>> heads;
  for (const sensors_sim::ViewPreset view : sensors_sim::kAllViews) {
    heads.emplace_back(std::string(sensors_sim::ViewShortName(view)),
                       sensors_sim::PresetPose(view, truth, scene.placement));
  }
  const Eigen::Isometry3d world_from_vehicle = scene.placement.WorldFromVehicle();
  for (int k = 0; k < 2; ++k) {
    const double angle = 2 * std::numbers::pi * u(rng);
    const double reach = 0.7 + 0.5 * u(rng);
    const Eigen::Vector3d eye(std::cos(angle) * (truth.footprint.length / 2 + reach),
                              std::sin(angle) * (truth.footprint.width / 2 + reach),
                              1.2 + 0.3 * u(rng));
    const Eigen::Vector3d look(truth.footprint.length * (u(rng) - 0.5) / 2,
                               truth.footprint.width * (u(rng) - 0.5) / 2, 0.5);
    heads.emplace_back("R" + std::to_string(k + 1),
                       sensors_sim::LookAt(world_from_vehicle * eye, world_from_vehicle * look));
  }

  int eligible = 0, eligible_missed = 0, stream = 0;
  std::vector<double> translation_errors;
  int silent_views = 0;
  for (const auto& [name, head] : heads) {
    for (const bool laser : {false, true}) {
      pcl::PointCloud<pcl::PointXYZ> cloud;
      std::vector<models::PartLabel> labels;
      const std::uint64_t seed = c.seed * 1000 + stream++;
      if (laser) {
        const sensors_sim::HokuyoSweep sweep = sensors_sim::HokuyoSimulator{
            sensors_sim::HokuyoConfig{}}.Sweep(*rendered.world, head, seed);
        pcl::copyPointCloud(sweep.cloud, cloud);
        labels = sweep.labels;
      } else {
        auto frame = xtion.Capture(*rendered.world, *rendered.renderer, head, seed);
        ASSERT_TRUE(frame.ok()) << frame.error().Message();
        cloud = frame.value().cloud;
        labels = frame.value().labels;
      }
      const sensors_sim::HeadReport report =
          sensors_sim::ReportHead(head, sensors_sim::HeadReportError{}, seed + 500);
      const double share = VehicleShare(cloud, labels, config.ground.view_max_range);
      const bool is_eligible = share >= kEligibleVehicleShare;
      auto view = RectifyView(cloud, {report.height, report.pitch, report.roll}, config.ground);
      double translation_error = std::nan(""), yaw_error = std::nan("");
      std::string status = "rectification failed";
      bool flagged = true;
      if (view.ok()) {
        const ViewRegistration r = RegisterView(target.value(), view.value().above_ground, config);
        status = std::string(RegistrationStatusName(r.status));
        flagged = r.status != RegistrationStatus::kRegistered;
        const Eigen::Isometry3d estimate =
            r.vehicle_from_view.ToIsometry() * view.value().rectified_from_input;
        const Eigen::Isometry3d actual = vehicle_from_world * head;
        translation_error = (estimate.translation() - actual.translation()).head<2>().norm();
        yaw_error = std::abs(AngleDifference(Transform2D::FromIsometry(estimate).theta,
                                             Transform2D::FromIsometry(actual).theta));
        const bool silent =
            !flagged && (translation_error > kGrossTranslation || yaw_error > kGrossYaw);
        std::printf(
            "| %-26s | %llu | %-2s | %-6s | %4.0f%% | %-14s | %6.1f | %5.2f | %4.2f | %5.1f |%s\n",
            c.vehicle.c_str(), static_cast<unsigned long long>(c.seed), name.c_str(),
            laser ? "hokuyo" : "xtion", 100 * share, status.c_str(), translation_error * 1000,
            yaw_error / kDeg, r.peak_ratio,
            r.timing.search_ms + r.timing.second_peak_ms + r.timing.icp_ms,
            silent ? " SILENT" : "");
        translation_errors.push_back(translation_error);
        silent_views += silent;
      } else {
        std::printf("| %-26s | %llu | %-2s | %-6s | %4.0f%% | %s |\n", c.vehicle.c_str(),
                    static_cast<unsigned long long>(c.seed), name.c_str(),
                    laser ? "hokuyo" : "xtion", 100 * share, view.error().Message().c_str());
      }
      if (is_eligible) {
        ++eligible;
        const bool accurate =
            !flagged && translation_error < kTranslationTarget && yaw_error < kYawTarget;
        eligible_missed += !accurate;
      }
    }
  }
  EXPECT_GE(eligible, 6);
  std::printf("%s seed %llu: %d of %d eligible views within 2 cm and 0.5 deg, %d silent\n",
              c.vehicle.c_str(), static_cast<unsigned long long>(c.seed),
              eligible - eligible_missed, eligible, silent_views);
  EXPECT_LE(silent_views, 1);
  ASSERT_FALSE(translation_errors.empty());
  std::sort(translation_errors.begin(), translation_errors.end());
  EXPECT_LT(translation_errors[translation_errors.size() / 2], kMedianTranslationGate);
}

INSTANTIATE_TEST_SUITE_P(Catalog, ViewRegistrationAccuracyTest,
                         ::testing::ValuesIn(testing::CatalogCases({1})), testing::CatalogCaseName);

}  // namespace
}  // namespace ingress::perception

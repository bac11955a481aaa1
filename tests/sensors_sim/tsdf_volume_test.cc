// The TSDF volume against closed forms: a wall at a known distance, fused from a synthetic depth
// image, is extracted where it stands, with normals toward the camera.
#include "sensors_sim/tsdf_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ingress::sensors_sim {
namespace {

constexpr double kFovy = std::numbers::pi / 4;

// A camera at the origin looking along world +x (REP-103 body frame = world), and a wall x = d.
std::vector<float> WallDepth(const sim::PinholeCamera& camera, double distance) {
  return std::vector<float>(static_cast<std::size_t>(camera.width) * camera.height,
                            static_cast<float>(distance));
}

TEST(TsdfVolumeTest, RejectsEmptyAndHugeBounds) {
  EXPECT_FALSE(TsdfVolume::Create({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 1)}, {}).ok());
  EXPECT_FALSE(
      TsdfVolume::Create({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 100)}, {}).ok());
  TsdfConfig bad;
  bad.truncation = bad.voxel_size / 2;
  EXPECT_FALSE(TsdfVolume::Create({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)}, bad).ok());
}

TEST(TsdfVolumeTest, FusedWallIsExtractedAtItsDistanceFacingTheCamera) {
  const sim::PinholeCamera camera{640, 480, kFovy};
  const double wall = 1.503;  // off the voxel lattice on purpose
  auto volume =
      TsdfVolume::Create({Eigen::Vector3d(1.0, -0.3, -0.3), Eigen::Vector3d(2.0, 0.3, 0.3)}, {});
  ASSERT_TRUE(volume.ok()) << volume.error().Message();
  for (int frame = 0; frame < 3; ++frame) {
    volume.value().Integrate(WallDepth(camera, wall), camera, Eigen::Isometry3d::Identity());
  }
  const auto surface = volume.value().ExtractSurface(3);
  ASSERT_GT(surface.size(), 500u);
  for (const auto& p : surface) {
    EXPECT_NEAR(p.x, wall, 1e-4);
    EXPECT_NEAR(p.normal_x, -1.0, 1e-3);  // from inside (behind the wall) toward the camera
  }
}

TEST(TsdfVolumeTest, VoxelsBehindTheTruncationBandAreNotTouched) {
  const sim::PinholeCamera camera{640, 480, kFovy};
  TsdfConfig config;
  auto volume = TsdfVolume::Create(
      {Eigen::Vector3d(1.0, -0.2, -0.2), Eigen::Vector3d(2.0, 0.2, 0.2)}, config);
  ASSERT_TRUE(volume.ok());
  volume.value().Integrate(WallDepth(camera, 1.2), camera, Eigen::Isometry3d::Identity());
  const TsdfVolume& v = volume.value();
  const int j = v.ny() / 2, k = v.nz() / 2;
  for (int i = 0; i < v.nx(); ++i) {
    const double x = v.VoxelCentre(i, j, k).x();
    if (x < 1.2 - config.truncation) {
      EXPECT_FLOAT_EQ(v.Tsdf(i, j, k), 1.0f) << x;  // free space in front
      EXPECT_FLOAT_EQ(v.Weight(i, j, k), 1.0f) << x;
    } else if (x > 1.2 + config.truncation + 1e-9) {
      EXPECT_FLOAT_EQ(v.Weight(i, j, k), 0.0f) << x;  // occluded
    } else {
      EXPECT_NEAR(v.Tsdf(i, j, k), (1.2 - x) / config.truncation, 1e-5) << x;
    }
  }
}

TEST(TsdfVolumeTest, DepthOfAnOrganizedCloudIsItsBodyX) {
  pcl::PointCloud<pcl::PointXYZ> cloud(2, 1);
  cloud[0] = {1.5f, 0.1f, 0.2f};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud[1] = {nan, nan, nan};
  const std::vector<float> depth = DepthFromOrganizedCloud(cloud);
  EXPECT_FLOAT_EQ(depth[0], 1.5f);
  EXPECT_TRUE(std::isnan(depth[1]));
}

}  // namespace
}  // namespace ingress::sensors_sim

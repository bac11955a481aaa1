// The walkaround's frame mask (sensors_sim/depth_camera.h) against a brute-force oracle: a pixel
// is dropped when it lies past the depth limit or within the erosion's reach (in the max norm) of
// either pixel of a jump between 4-neighbours.
#include "sensors_sim/depth_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ingress::sensors_sim {
namespace {

pcl::PointCloud<pcl::PointXYZ> Frame(int w, int h, const std::vector<float>& depth) {
  pcl::PointCloud<pcl::PointXYZ> frame(w, h);
  for (int i = 0; i < w * h; ++i)
    frame[i] = pcl::PointXYZ(depth[i], 0.01f * static_cast<float>(i), 0);
  return frame;
}

// Which pixels the mask should keep, by looking at every jump from every pixel.
std::vector<bool> Kept(int w, int h, const std::vector<float>& depth, double max_depth, int erosion,
                       double share) {
  auto is_jump = [&](int a, int b) {
    return std::isfinite(depth[a]) && std::isfinite(depth[b]) &&
           std::abs(depth[a] - depth[b]) > share * std::min(depth[a], depth[b]);
  };
  std::vector<bool> edge(w * h, false);
  for (int a = 0; a < w * h; ++a) {
    for (int b = 0; b < w * h; ++b) {
      const int du = std::abs(a % w - b % w), dv = std::abs(a / w - b / w);
      if (du + dv == 1 && is_jump(a, b)) edge[a] = true;
    }
  }
  std::vector<bool> kept(w * h, true);
  for (int p = 0; p < w * h; ++p) {
    if (max_depth > 0 && depth[p] > max_depth) kept[p] = false;
    for (int e = 0; e < w * h && erosion > 0; ++e) {
      const int reach = std::max(std::abs(p % w - e % w), std::abs(p / w - e / w));
      if (edge[e] && reach <= erosion - 1) kept[p] = false;
    }
  }
  return kept;
}

TEST(DepthCameraTest, AStepLosesTheColumnsWithinTheErosionOfIt) {
  // 1 m on the left six columns, 2 m on the right six: the jump lies between columns 5 and 6.
  const int w = 12, h = 4;
  std::vector<float> depth(w * h);
  for (int i = 0; i < w * h; ++i) depth[i] = i % w < 6 ? 1.0f : 2.0f;
  for (const int erosion : {1, 2, 3}) {
    pcl::PointCloud<pcl::PointXYZ> frame = Frame(w, h, depth);
    DropUnreliablePixels(frame, 0, erosion, 0.05);
    for (int i = 0; i < w * h; ++i) {
      const int u = i % w;
      const bool near_jump = u >= 6 - erosion && u <= 5 + erosion;
      EXPECT_EQ(std::isfinite(frame[i].x), !near_jump) << "erosion " << erosion << " u " << u;
      if (near_jump) {
        EXPECT_TRUE(std::isnan(frame[i].y) && std::isnan(frame[i].z));
      }
    }
  }
  // No erosion and no limit keep every pixel; the limit alone drops the far side.
  pcl::PointCloud<pcl::PointXYZ> whole = Frame(w, h, depth);
  DropUnreliablePixels(whole, 0, 0, 0.05);
  EXPECT_TRUE(std::all_of(whole.begin(), whole.end(), [](auto& p) { return std::isfinite(p.x); }));
  DropUnreliablePixels(whole, 1.5, 0, 0.05);
  for (int i = 0; i < w * h; ++i) EXPECT_EQ(std::isfinite(whole[i].x), i % w < 6) << i;
}

TEST(DepthCameraTest, RandomFramesMatchTheBruteForceMask) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> step(0.0f, 1.0f);
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 9 + trial % 4, h = 6 + trial % 3;
    std::vector<float> depth(w * h);
    for (int i = 0; i < w * h; ++i) {
      // Smooth patches (within 2 %), jumps between them, a few holes.
      const float r = step(rng);
      depth[i] = r < 0.1f
                     ? kNaN
                     : (i % w < w / 2 ? 1.0f : 1.6f) + (r < 0.3f ? 0.5f : 0.0f) + 0.02f * step(rng);
    }
    const int erosion = trial % 3;
    const double max_depth = trial % 2 ? 2.0 : 0.0;
    pcl::PointCloud<pcl::PointXYZ> frame = Frame(w, h, depth);
    DropUnreliablePixels(frame, max_depth, erosion, 0.05);
    const std::vector<bool> kept = Kept(w, h, depth, max_depth, erosion, 0.05);
    for (int i = 0; i < w * h; ++i) {
      if (std::isnan(depth[i])) continue;  // a hole stays a hole
      EXPECT_EQ(std::isfinite(frame[i].x), kept[i]) << "trial " << trial << " pixel " << i;
    }
  }
}

}  // namespace
}  // namespace ingress::sensors_sim

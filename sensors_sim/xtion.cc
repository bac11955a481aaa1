#include "sensors_sim/xtion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "core/parallel.h"
#include "sensors_sim/depth_cloud.h"
#include "sensors_sim/noise_slices.h"
#include "sensors_sim/offset_view.h"

namespace ingress::sensors_sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// Neighbours further apart than this fraction of their depth are on different
// surfaces: no normal across a depth edge.
constexpr double kSurfaceJump = 0.05;

// Nguyen et al. 2012, Section 4: the fit holds for 10-60 deg; above 60 deg a
// term grows as the surface turns away. theta in radians.
constexpr double kAxialBase = 0.0012, kAxialQuadratic = 0.0019, kAxialOffset = 0.4;
constexpr double kAxialGrazing = 0.0001, kAxialGrazingFrom = 60.0 * std::numbers::pi / 180;
constexpr double kLateralBase = 0.8, kLateralSlope = 0.035;

// Row seeds: the frame seed times a stride larger than any row count, plus the
// row.
constexpr std::uint64_t kRowSeedStride = 1'000'003;

struct Image {
  int width, height;
  double focal, cx, cy;
  std::size_t Index(int column, int row) const {
    return static_cast<std::size_t>(row) * width + column;
  }
};

// The incidence angle of each pixel's ray on the surface it hit, from the
// surface normal of the ideal depth image (central differences, one-sided
// beside missing data). A neighbour further than kSurfaceJump away in depth
// means a depth edge or a surface seen edge-on: either way the pattern cannot
// be matched there, so it counts as grazing (90 deg). 0 where only missing data
// surrounds the pixel.
std::vector<double> IncidenceAngles(const Image& im, const std::vector<float>& depth) {
  std::vector<double> theta(depth.size(), 0.0);
  // A pixel's optical point is (x_over_z z, y_over_z z, z): the ratios once per column and row.
  std::vector<double> x_over_z(im.width), y_over_z(im.height);
  for (int c = 0; c < im.width; ++c) x_over_z[c] = (c + 0.5 - im.cx) / im.focal;
  for (int r = 0; r < im.height; ++r) y_over_z[r] = (r + 0.5 - im.cy) / im.focal;
  auto point = [&](int c, int r, double z) {
    return Eigen::Vector3d(x_over_z[c] * z, y_over_z[r] * z, z);
  };
  enum Neighbour { kMissing, kSame, kJump };
  auto neighbour = [&](int c, int r, double z) {
    if (c < 0 || r < 0 || c >= im.width || r >= im.height) return kMissing;
    const float zn = depth[im.Index(c, r)];
    if (std::isnan(zn)) return kMissing;
    return std::abs(zn - z) < kSurfaceJump * z ? kSame : kJump;
  };
  ParallelForRanges(im.height, [&](int row_begin, int row_end) {
    for (int r = row_begin; r < row_end; ++r) {
      for (int c = 0; c < im.width; ++c) {
        const float z = depth[im.Index(c, r)];
        if (std::isnan(z)) continue;
        const Neighbour left = neighbour(c - 1, r, z), right = neighbour(c + 1, r, z);
        const Neighbour up = neighbour(c, r - 1, z), down = neighbour(c, r + 1, z);
        if (left == kJump || right == kJump || up == kJump || down == kJump) {
          theta[im.Index(c, r)] = std::numbers::pi / 2;
          continue;
        }
        const int c0 = left == kSame ? c - 1 : c, c1 = right == kSame ? c + 1 : c;
        const int r0 = up == kSame ? r - 1 : r, r1 = down == kSame ? r + 1 : r;
        if (c0 == c1 || r0 == r1) continue;
        const Eigen::Vector3d du =
            point(c1, r, depth[im.Index(c1, r)]) - point(c0, r, depth[im.Index(c0, r)]);
        const Eigen::Vector3d dv =
            point(c, r1, depth[im.Index(c, r1)]) - point(c, r0, depth[im.Index(c, r0)]);
        const Eigen::Vector3d normal = du.cross(dv).normalized();
        const Eigen::Vector3d ray = point(c, r, z).normalized();
        theta[im.Index(c, r)] = std::acos(std::min(1.0, std::abs(normal.dot(ray))));
      }
    }
  });
  return theta;
}

// Window validity by a summed-area table of the valid mask: O(1) per pixel.
void DropInconsistentWindows(const Image& im, const XtionConfig& config,
                             std::vector<float>& depth) {
  const int w = im.width, h = im.height, half = config.window_size / 2;
  std::vector<int> sums(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  for (int r = 0; r < h; ++r) {
    int row_sum = 0;
    for (int c = 0; c < w; ++c) {
      row_sum += !std::isnan(depth[im.Index(c, r)]);
      sums[(r + 1) * (w + 1) + c + 1] = sums[r * (w + 1) + c + 1] + row_sum;
    }
  }
  const std::vector<float> before = depth;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (std::isnan(before[im.Index(c, r)])) continue;
      const int c0 = std::max(0, c - half), c1 = std::min(w, c + half + 1);
      const int r0 = std::max(0, r - half), r1 = std::min(h, r + half + 1);
      const int valid = sums[r1 * (w + 1) + c1] - sums[r0 * (w + 1) + c1] -
                        sums[r1 * (w + 1) + c0] + sums[r0 * (w + 1) + c0];
      if (valid < config.window_min_valid * (c1 - c0) * (r1 - r0)) depth[im.Index(c, r)] = kNaN;
    }
  }
}

}  // namespace

double AxialNoiseSigma(double z, double theta) {
  double sigma = kAxialBase + kAxialQuadratic * (z - kAxialOffset) * (z - kAxialOffset);
  if (theta > kAxialGrazingFrom) {
    const double away = std::numbers::pi / 2 - theta;
    sigma += kAxialGrazing * theta * theta / (std::sqrt(z) * away * away);
  }
  return sigma;
}

double LateralNoiseSigmaPixels(double theta) {
  return kLateralBase + kLateralSlope * theta / (std::numbers::pi / 2 - theta);
}

double QuantizationStep(double z, double focal, const XtionConfig& config) {
  return z * z / (focal * config.baseline * config.subpixel_steps);
}

XtionFrame XtionSimulator::Apply(const sim::DepthImage& ideal,
                                 const Eigen::Isometry3d& world_from_sensor,
                                 std::uint64_t seed) const {
  const sim::PinholeCamera& camera = ideal.camera;
  const Image im{camera.width, camera.height, camera.focal(), camera.cx(), camera.cy()};
  const XtionConfig& cfg = config_;

  const std::vector<double> theta = IncidenceAngles(im, ideal.depth);
  std::vector<float> in_range = ideal.depth;
  if (cfg.range_limits) {
    for (float& z : in_range) {
      if (!(z >= cfg.min_range && z <= cfg.max_range)) z = kNaN;
    }
  }
  // The per-pixel stages run row by row on both cores. Each row draws from its
  // own generator, seeded from the frame's seed and the row, in two fixed slices
  // of rows (noise_slices.h), so the frame does not depend on the thread count.
  std::vector<float> depth(in_range.size(), kNaN);
  std::vector<models::PartLabel> labels(in_range.size(), models::PartLabel::kNone);
  const double fb = im.focal * cfg.baseline;
  ForNoiseRowSlices(im.height, [&](int row_begin, int row_end) {
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    for (int r = row_begin; r < row_end; ++r) {
      std::mt19937_64 rng(seed * kRowSeedStride + static_cast<std::uint64_t>(r));
      for (int c = 0; c < im.width; ++c) {
        const std::size_t i = im.Index(c, r);
        std::size_t source = i;
        if (cfg.lateral_noise) {
          // The pixel measures the surface at a jittered image position
          // (Nguyen: lateral noise).
          const double sigma = LateralNoiseSigmaPixels(std::min(theta[i], cfg.max_incidence));
          const int sc = std::clamp(c + static_cast<int>(std::lround(sigma * unit_normal(rng))), 0,
                                    im.width - 1);
          const int sr = std::clamp(r + static_cast<int>(std::lround(sigma * unit_normal(rng))), 0,
                                    im.height - 1);
          source = im.Index(sc, sr);
        }
        float z = in_range[source];
        const double incidence = theta[source];
        if (std::isnan(z)) continue;
        if (cfg.axial_noise) {
          z += static_cast<float>(AxialNoiseSigma(z, incidence) * unit_normal(rng));
        }
        if (cfg.quantization) {
          const double disparity =
              z > 0 ? std::round(fb / z * cfg.subpixel_steps) / cfg.subpixel_steps : 0;
          z = disparity > 0 ? static_cast<float>(fb / disparity) : kNaN;
        }
        if (cfg.grazing_dropout && incidence > cfg.max_incidence) z = kNaN;
        depth[i] = z;
        labels[i] = ideal.labels[source];
      }
    }
  });
  if (cfg.window_holes) DropInconsistentWindows(im, cfg, depth);
  if (cfg.projector_shadow) {
    // The projector sits `baseline` to the camera's right.
    const std::vector<bool> shadow =
        HiddenFromOffsetView(im.width, im.height, im.focal, cfg.baseline, ideal.depth);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (shadow[i]) depth[i] = kNaN;
    }
  }
  if (cfg.bias_scale != 0 || cfg.bias_offset != 0) {
    for (float& z : depth) {
      if (!std::isnan(z)) z = static_cast<float>(z * (1 + cfg.bias_scale) + cfg.bias_offset);
    }
  }
  if (cfg.sunlight) std::fill(depth.begin(), depth.end(), kNaN);

  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (std::isnan(depth[i])) labels[i] = models::PartLabel::kNone;
  }
  return {DepthCloud(camera, depth, world_from_sensor),
          DepthCloud(camera, ideal.depth, world_from_sensor), std::move(labels)};
}

Result<XtionFrame> XtionSimulator::Capture(sim::SimWorld& world, sim::DepthRenderer& renderer,
                                           const Eigen::Isometry3d& world_from_sensor,
                                           std::uint64_t seed) const {
  world.SetSensorPose(world_from_sensor);
  Result<sim::DepthImage> ideal = renderer.Render();
  if (!ideal.ok()) return ideal.error();
  return Apply(ideal.value(), world_from_sensor, seed);
}

}  // namespace ingress::sensors_sim

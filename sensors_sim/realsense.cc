#include "sensors_sim/realsense.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "sensors_sim/depth_cloud.h"
#include "sensors_sim/noise_slices.h"
#include "sensors_sim/offset_view.h"

namespace ingress::sensors_sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// Row seeds: the frame seed times a stride larger than any row count, plus the row.
constexpr std::uint64_t kRowSeedStride = 1'000'003;
constexpr std::uint64_t kEdgeStream = 0x5bd1e995ULL;  // the edges' draws, apart from the noise's

std::size_t Index(const sim::PinholeCamera& camera, int column, int row) {
  return static_cast<std::size_t>(row) * camera.width + column;
}

// The pixels within `reach` along their row or column of an adjacent pair whose depths differ by
// more than `step` of the nearer. With step = jump / (2 k) they include every pixel EdgeArtifacts
// changes, so it need look nowhere else: were every step of a path of at most k pixels within
// step, its ends would differ by at most (1 + step)^k - 1 <= e^(jump / 2) - 1 < jump (jump < 2).
std::vector<bool> NearJumps(const sim::PinholeCamera& camera, const std::vector<float>& depth,
                            double step, int reach) {
  const int w = camera.width, h = camera.height;
  std::vector<bool> marked(depth.size(), false);
  auto pair = [&](std::size_t a, std::size_t b) {
    const float za = depth[a], zb = depth[b];
    if (std::isnan(za) || std::isnan(zb)) return;
    if (std::abs(za - zb) > step * std::min(za, zb)) marked[a] = marked[b] = true;
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (c + 1 < w) pair(Index(camera, c, r), Index(camera, c + 1, r));
      if (r + 1 < h) pair(Index(camera, c, r), Index(camera, c, r + 1));
    }
  }
  std::vector<bool> near(depth.size(), false);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!marked[Index(camera, c, r)]) continue;
      for (int d = -reach; d <= reach; ++d) {
        if (c + d >= 0 && c + d < w) near[Index(camera, c + d, r)] = true;
        if (r + d >= 0 && r + d < h) near[Index(camera, c, r + d)] = true;
      }
    }
  }
  return near;
}

// Edge fattening and flying pixels on the ideal depth: each far-side pixel within `edge_width`
// of a nearer neighbour across a jump takes the near depth and label, or (a flying_share of them)
// a depth drawn between the two.
void EdgeArtifacts(const sim::PinholeCamera& camera, const RealSenseConfig& cfg, std::uint64_t seed,
                   std::vector<float>& depth, std::vector<models::PartLabel>& labels) {
  const std::vector<float> before = depth;
  const std::vector<models::PartLabel> before_labels = labels;
  const int k = cfg.edge_width;
  const std::vector<bool> candidates = NearJumps(camera, before, cfg.edge_jump / (2 * k), k);
  std::mt19937_64 rng(seed ^ kEdgeStream);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int r = 0; r < camera.height; ++r) {
    for (int c = 0; c < camera.width; ++c) {
      const std::size_t i = Index(camera, c, r);
      const float far = before[i];
      if (!candidates[i] || std::isnan(far)) continue;
      // The nearest neighbour within k pixels along the row and the column that is a jump nearer.
      float near = far;
      std::size_t from = i;
      for (int step = 1; step <= k; ++step) {
        for (const auto& [dc, dr] :
             {std::pair{step, 0}, std::pair{-step, 0}, std::pair{0, step}, std::pair{0, -step}}) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= camera.width || rr >= camera.height) continue;
          const float z = before[Index(camera, cc, rr)];
          if (z < near && far - z > cfg.edge_jump * z) near = z, from = Index(camera, cc, rr);
        }
      }
      if (from == i) continue;
      if (unit(rng) < cfg.flying_share) {
        depth[i] = static_cast<float>(near + unit(rng) * (far - near));
      } else {
        depth[i] = near;
        labels[i] = before_labels[from];
      }
    }
  }
}

}  // namespace

RealSenseConfig D455Config() {
  RealSenseConfig config;
  config.baseline = 0.095;
  config.focal = 431.7;
  return config;
}

sim::CameraSpec RealSenseCamera(const RealSenseConfig& config, const char* name) {
  return {name, 2 * std::atan(config.height / 2.0 / config.focal), config.width, config.height};
}

double RealSenseDepthRms(double z, const RealSenseConfig& config) {
  return z * z * config.subpixel_rms / (config.focal * config.baseline);
}

double RealSenseInvalidBand(double z, const RealSenseConfig& config) {
  return config.focal * config.baseline / z;
}

double RealSenseMinDepth(const RealSenseConfig& config) {
  return config.focal * config.baseline / config.disparity_search;
}

RealSenseFrame RealSenseSimulator::Apply(const sim::DepthImage& ideal,
                                         const Eigen::Isometry3d& world_from_sensor,
                                         std::uint64_t seed) const {
  const sim::PinholeCamera& camera = ideal.camera;
  const RealSenseConfig& cfg = config_;
  const double f = camera.focal(), fb = f * cfg.baseline;
  std::vector<float> depth = ideal.depth;
  std::vector<models::PartLabel> labels = ideal.labels;

  // What the right imager and the projector see, from the ideal geometry.
  std::vector<bool> unmatched(depth.size(), false);
  if (cfg.stereo_occlusion) {
    unmatched = HiddenFromOffsetView(camera.width, camera.height, f, cfg.baseline, ideal.depth);
  }
  if (cfg.projector_shadow) {
    const std::vector<bool> shadow =
        HiddenFromOffsetView(camera.width, camera.height, f, cfg.projector_offset, ideal.depth);
    for (std::size_t i = 0; i < shadow.size(); ++i) unmatched[i] = unmatched[i] || shadow[i];
  }
  if (cfg.invalid_band) {
    // Outside the right image: u + 0.5 - f B / Z < 0.
    for (int r = 0; r < camera.height; ++r) {
      for (int c = 0; c < camera.width; ++c) {
        const std::size_t i = Index(camera, c, r);
        if (!std::isnan(ideal.depth[i]) && c + 0.5 < fb / ideal.depth[i]) unmatched[i] = true;
      }
    }
  }
  if (cfg.edge_artifacts) EdgeArtifacts(camera, cfg, seed, depth, labels);

  // Per pixel: disparity noise, quantization, range limits, bias, millimetres. Each row draws
  // from its own generator (seeded from the frame's seed and the row), in two fixed slices of
  // rows (noise_slices.h), so the frame does not depend on the thread count.
  const double min_z = cfg.range_limits ? RealSenseMinDepth(cfg) : 0;
  const double max_z = cfg.range_limits ? cfg.max_range : std::numeric_limits<double>::infinity();
  ForNoiseRowSlices(camera.height, [&](int row_begin, int row_end) {
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    for (int r = row_begin; r < row_end; ++r) {
      std::mt19937_64 rng(seed * kRowSeedStride + static_cast<std::uint64_t>(r));
      for (int c = 0; c < camera.width; ++c) {
        const std::size_t i = Index(camera, c, r);
        const float z = depth[i];
        if (std::isnan(z) || unmatched[i] || !(z > 0)) {
          depth[i] = kNaN;
          continue;
        }
        double d = fb / z;
        if (cfg.disparity_noise) d += cfg.subpixel_rms * unit_normal(rng);
        if (cfg.quantization) d = std::round(d * cfg.subpixel_steps) / cfg.subpixel_steps;
        double measured = d > 0 ? fb / d : -1;
        if (!(measured >= min_z && measured <= max_z)) {
          depth[i] = kNaN;
          continue;
        }
        measured *= 1 + cfg.bias_scale;
        // z16: whole millimetres (0 is no data, so a depth under 0.5 mm is none).
        const double mm = std::round(measured * 1000);
        depth[i] = mm >= 1 && mm <= 65535 ? static_cast<float>(mm / 1000) : kNaN;
      }
    }
  });

  RealSenseFrame frame;
  frame.depth_mm.assign(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (std::isnan(depth[i])) {
      labels[i] = models::PartLabel::kNone;
    } else {
      frame.depth_mm[i] = static_cast<std::uint16_t>(std::lround(depth[i] * 1000));
    }
  }
  frame.cloud = DepthCloud(camera, depth, world_from_sensor);
  frame.ideal_cloud = DepthCloud(camera, ideal.depth, world_from_sensor);
  frame.labels = std::move(labels);
  return frame;
}

Result<RealSenseFrame> RealSenseSimulator::Capture(sim::SimWorld& world,
                                                   sim::DepthRenderer& renderer,
                                                   const Eigen::Isometry3d& world_from_sensor,
                                                   std::uint64_t seed) const {
  const sim::PinholeCamera& camera = renderer.camera();
  if (camera.width != config_.width || camera.height != config_.height ||
      std::abs(camera.focal() - config_.focal) > 1e-6 * config_.focal) {
    return Error{"realsense", "the renderer's camera is not the configuration's (" +
                                  std::to_string(config_.width) + " x " +
                                  std::to_string(config_.height) + ", f " +
                                  std::to_string(config_.focal) + " px)"};
  }
  world.SetSensorPose(world_from_sensor);
  Result<sim::DepthImage> ideal = renderer.Render();
  if (!ideal.ok()) return ideal.error();
  return Apply(ideal.value(), world_from_sensor, seed);
}

}  // namespace ingress::sensors_sim

#include "perception/ground.h"

#include <pcl/common/common.h>
#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "perception/internal/horizontal_plane.h"
#include "perception/internal/stray_points.h"

namespace ingress::perception {
namespace {

constexpr const char* kWhere = "ground";

// A scene's ground: RANSAC on every point, its inliers' least-squares plane.
HorizontalPlaneSearch ScenePlaneSearch(const GroundConfig& config) {
  return {config.max_tilt,         /*sample_max_tilt=*/0,
          config.ransac_threshold, config.ransac_max_iterations,
          /*max_sample_points=*/0, /*refit_threshold=*/0,
          /*refit_rounds=*/0};
}

// A view's: RANSAC on a subset, then refitted to the points near the plane (GroundConfig).
HorizontalPlaneSearch ViewPlaneSearch(const GroundConfig& config) {
  return {config.max_tilt,
          /*sample_max_tilt=*/0,
          config.ransac_threshold,
          config.ransac_max_iterations,
          config.view_ransac_max_points,
          config.ransac_threshold,
          config.view_refit_rounds};
}

// The finite points within `range` of `centre`, in one pass (the distance in doubles: a float's
// square overflows for a point near FLT_MAX); `finite` counts every finite point, kept or not.
pcl::PointCloud<pcl::PointXYZ>::Ptr FiniteNear(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                               const Eigen::Vector3d& centre, double range,
                                               std::size_t& finite) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr near(new pcl::PointCloud<pcl::PointXYZ>);
  near->reserve(cloud.size());
  const double range_sq = range * range;
  finite = 0;
  for (const auto& p : cloud) {
    if (!pcl::isFinite(p)) continue;
    ++finite;
    if ((p.getVector3fMap().cast<double>() - centre).squaredNorm() <= range_sq) near->push_back(p);
  }
  return near;
}

// The per-axis median of the finite points: the middle of a scene, which a few far points do not
// move. Nothing when no point is finite.
std::optional<Eigen::Vector3d> FiniteMedian(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<float> values;
  values.reserve(cloud.size());
  Eigen::Vector3d median;
  for (int axis = 0; axis < 3; ++axis) {
    values.clear();
    for (const auto& p : cloud) {
      if (pcl::isFinite(p)) values.push_back(p.data[axis]);
    }
    if (values.empty()) return std::nullopt;
    auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    median[axis] = *middle;
  }
  return median;
}

void KeepAboveGround(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& t,
                     const GroundConfig& config, const std::optional<Eigen::Vector3d>& sensor,
                     pcl::PointCloud<pcl::PointXYZ>& out) {
  const Eigen::Isometry3f tf = t.cast<float>();
  const float removal = static_cast<float>(config.removal_height);
  const float range_sq = static_cast<float>(config.view_max_range * config.view_max_range);
  out.clear();
  for (const auto& p : points) {
    const Eigen::Vector3f q = tf * p.getVector3fMap();
    if (q.z() <= removal) continue;
    if (sensor && (q - sensor->cast<float>()).squaredNorm() > range_sq) continue;
    out.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
}

}  // namespace

Eigen::Isometry3d RectifyingTransform(const GroundPlane& plane) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond::FromTwoVectors(plane.normal, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // A point p on the plane has n . p = -d, and the rotation takes n to +z, so its z becomes -d.
  t.translation() = Eigen::Vector3d(0, 0, plane.offset);
  return t;
}

Result<RectifiedCloud> RectifyScene(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                    const GroundConfig& config) {
  const std::optional<Eigen::Vector3d> middle = FiniteMedian(cloud);
  if (!middle) {
    return Error{kWhere, "the cloud has no finite points (" + std::to_string(cloud.size()) +
                             " points in all)"};
  }
  std::size_t finite_points = 0;
  const auto finite = FiniteNear(cloud, *middle, config.max_point_range, finite_points);
  const std::size_t far = finite_points - finite->size();
  if (2 * far > finite_points) {
    std::ostringstream what;
    what << far << " of " << finite_points
         << " points lie farther than ground.max_point_range = " << config.max_point_range
         << " m from the cloud's middle; is it in millimetres? (convert it to metres)";
    return Error{kWhere, what.str()};
  }
  Eigen::Vector4f min, max;
  pcl::getMinMax3D(*finite, min, max);
  const double extent = (max - min).head<3>().maxCoeff();
  if (extent > config.max_extent) {
    std::ostringstream what;
    what << "the cloud spans " << extent
         << " m, more than ground.max_extent = " << config.max_extent
         << " m; is it in millimetres? (convert it to metres)";
    return Error{kWhere, what.str()};
  }
  const auto fit = FitHorizontalPlane(finite, ScenePlaneSearch(config));
  const double share =
      fit ? static_cast<double>(fit->inliers.size()) / static_cast<double>(finite->size()) : 0.0;
  if (!fit || share < config.min_inlier_fraction) {
    std::ostringstream what;
    what << "no horizontal ground plane: the best plane within "
         << config.max_tilt * 180 / std::numbers::pi << " deg of level holds " << share * 100
         << " % of " << finite->size()
         << " points (ground.min_inlier_fraction = " << config.min_inlier_fraction * 100 << " %)";
    return Error{kWhere, what.str()};
  }
  std::size_t above = 0, below = 0;
  for (const auto& p : *finite) {
    const double d = fit->plane.Distance(p.getVector3fMap().cast<double>());
    if (d > config.removal_height) ++above;
    if (d < -config.removal_height) ++below;
  }
  if (below > above) {
    std::ostringstream what;
    what << "the cloud looks upside down: " << below << " points lie under the ground plane and "
         << above << " above it (+z must point up)";
    return Error{kWhere, what.str()};
  }
  RectifiedCloud out;
  out.plane = fit->plane;
  out.ground_inliers = fit->inliers.size();
  out.input_points = finite->size();
  out.far_points_dropped = far;
  out.rectified_from_input = RectifyingTransform(fit->plane);
  KeepAboveGround(*finite, out.rectified_from_input, config, std::nullopt, out.above_ground);
  out.stray_points_dropped = DropStrayPoints(out.above_ground, config);
  return out;
}

Eigen::Isometry3d RoughRectification(const HeadReport& head) {
  // Pitch about body y, then a roll about body x chosen so that body +y rises by sin(roll).
  const double cos_pitch = std::cos(head.pitch);
  double roll =
      cos_pitch > 1e-9 ? std::asin(std::clamp(std::sin(head.roll) / cos_pitch, -1.0, 1.0)) : 0.0;
  if (std::cos(head.roll) < 0) roll = std::numbers::pi - roll;  // upside down
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(head.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(0, 0, head.height);
  return t;
}

Result<RectifiedCloud> RectifyView(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                   const HeadReport& head, const GroundConfig& config) {
  if (!std::isfinite(head.height) || !std::isfinite(head.pitch) || !std::isfinite(head.roll)) {
    return Error{kWhere, "the head report is not finite"};
  }
  std::size_t finite_points = 0;
  const auto finite =
      FiniteNear(cloud, Eigen::Vector3d::Zero(), config.max_point_range, finite_points);
  const std::size_t far = finite_points - finite->size();
  if (finite->empty()) {
    std::ostringstream what;
    what << "the view has no finite points within ground.max_point_range = "
         << config.max_point_range << " m of the sensor (" << cloud.size() << " points in all, "
         << far << " of them farther)";
    return Error{kWhere, what.str()};
  }
  const Eigen::Isometry3d rough = RoughRectification(head);
  pcl::PointCloud<pcl::PointXYZ>::Ptr rough_ground(new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Isometry3f rough_f = rough.cast<float>();
  for (const auto& p : *finite) {
    const Eigen::Vector3f q = rough_f * p.getVector3fMap();
    if (std::abs(q.z()) <= config.rough_band)
      rough_ground->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  RectifiedCloud out;
  out.input_points = finite->size();
  out.far_points_dropped = far;
  out.rectified_from_input = rough;
  out.ransac_used = false;
  if (const auto fit = FitHorizontalPlane(rough_ground, ViewPlaneSearch(config))) {
    // RANSAC and the refits pick the ground's points; their plane is weighed against the report's
    // tilt, which is level in the rough frame.
    const GroundPlane plane = PlaneWithTiltPrior(*rough_ground, fit->FittedPoints(),
                                                 {config.head_tilt_sigma, config.noise_cell});
    out.rectified_from_input = RectifyingTransform(plane) * rough;
    out.ground_inliers = fit->inliers.size();
    out.ransac_used = true;
  }
  // The plane in the input frame: z = 0 of the rectified frame pulled back.
  const Eigen::Isometry3d input_from_rectified = out.rectified_from_input.inverse();
  out.plane.normal = input_from_rectified.linear() * Eigen::Vector3d::UnitZ();
  out.plane.offset = -out.plane.normal.dot(input_from_rectified.translation());
  KeepAboveGround(*finite, out.rectified_from_input, config, out.rectified_from_input.translation(),
                  out.above_ground);
  return out;
}

}  // namespace ingress::perception

#include "models/vehicle_views.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ingress::models {
namespace {

constexpr double kMargin = 0.05;  // m of empty border around the vehicle
constexpr int kSamplesPerPixel = 3;

bool Inside(const Primitive& p, const Eigen::Vector3d& local) {
  const Eigen::Vector3d& h = p.half_size;
  switch (p.shape) {
    case Shape::kBox:
      return true;  // the samples span the box exactly
    case Shape::kCylinder:
      return local.head<2>().squaredNorm() <= h.x() * h.x();
    case Shape::kCapsule: {
      const double z = std::clamp(local.z(), -h.z(), h.z());
      return (local - Eigen::Vector3d(0, 0, z)).squaredNorm() <= h.x() * h.x();
    }
    case Shape::kSphere:
      return local.squaredNorm() <= h.x() * h.x();
  }
  return false;
}

}  // namespace

LabelImage RenderView(const VehicleModel& model, View view, double pixel_size) {
  Eigen::AlignedBox3d bounds = BoundingBox(model);
  bounds.extend(Eigen::Vector3d(bounds.min().x(), bounds.min().y(), 0));  // keep the ground line
  const int v_axis = view == View::kTop ? 1 : 2;                          // image up
  const int depth_axis = view == View::kTop ? 2 : 1;                      // toward the viewer
  LabelImage image;
  image.pixel_size = pixel_size;
  image.origin_u = bounds.min().x() - kMargin;
  image.origin_v = bounds.min()[v_axis] - kMargin;
  image.width = static_cast<int>(std::ceil((bounds.sizes().x() + 2 * kMargin) / pixel_size));
  image.height = static_cast<int>(std::ceil((bounds.sizes()[v_axis] + 2 * kMargin) / pixel_size));
  image.labels.assign(static_cast<std::size_t>(image.width) * image.height, PartLabel::kNone);
  std::vector<double> depth(image.labels.size(), -std::numeric_limits<double>::infinity());

  const double step = pixel_size / kSamplesPerPixel;
  for (const Part& part : model.parts) {
    for (const Primitive& p : part.primitives) {
      Eigen::Vector3d extent = p.half_size;
      if (p.shape == Shape::kCapsule) extent.z() += p.half_size.x();
      const Eigen::Vector3i counts =
          (2 * extent / step).array().ceil().cast<int>().cwiseMax(1).matrix();
      for (int i = 0; i <= counts.x(); ++i) {
        for (int j = 0; j <= counts.y(); ++j) {
          for (int k = 0; k <= counts.z(); ++k) {
            const Eigen::Vector3d local =
                -extent +
                2 * extent.cwiseProduct(Eigen::Vector3d(
                        double(i) / counts.x(), double(j) / counts.y(), double(k) / counts.z()));
            if (!Inside(p, local)) continue;
            const Eigen::Vector3d world = p.pose * local;
            const int column = static_cast<int>((world.x() - image.origin_u) / pixel_size);
            const int row =
                image.height - 1 - static_cast<int>((world[v_axis] - image.origin_v) / pixel_size);
            if (column < 0 || row < 0 || column >= image.width || row >= image.height) continue;
            const std::size_t index = static_cast<std::size_t>(row) * image.width + column;
            if (world[depth_axis] > depth[index]) {
              depth[index] = world[depth_axis];
              image.labels[index] = part.label;
            }
          }
        }
      }
    }
  }
  return image;
}

}  // namespace ingress::models

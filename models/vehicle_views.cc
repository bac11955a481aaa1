#include "models/vehicle_views.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ingress::models {
namespace {

constexpr double kMargin = 0.05;  // m of empty border around the vehicle
constexpr int kSamplesPerPixel = 3;

int Steps(double length, double step) {
  return std::max(1, static_cast<int>(std::ceil(length / step)));
}

// Points on a sphere of `radius` about `centre` (local frame), `step` apart or closer; only
// those with z * z_sign >= 0 when z_sign is not 0 (a capsule's end caps).
template <typename Emit>
void SpherePoints(const Eigen::Vector3d& centre, double radius, double step, int z_sign,
                  Emit emit) {
  const int rings = Steps(std::numbers::pi * radius, step);
  for (int i = 0; i <= rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    const double z = radius * std::cos(polar);
    if (z_sign * z < 0) continue;
    const int around = Steps(2 * std::numbers::pi * radius * std::sin(polar), step);
    for (int j = 0; j < around; ++j) {
      const double azimuth = 2 * std::numbers::pi * j / around;
      emit(centre + Eigen::Vector3d(radius * std::sin(polar) * std::cos(azimuth),
                                    radius * std::sin(polar) * std::sin(azimuth), z));
    }
  }
}

// Points on the surface of `p` in its local frame, `step` apart or closer. The surface of a
// solid holds the point nearest the viewer along any direction and covers the whole silhouette:
// sampling it gives the same view as sampling the volume, at a cost that grows with the area
// rather than the volume (a 3 mm grid through a 1 m box is 30 million samples).
template <typename Emit>
void SurfacePoints(const Primitive& p, double step, Emit emit) {
  const Eigen::Vector3d& h = p.half_size;
  switch (p.shape) {
    case Shape::kBox:
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = Steps(2 * h[u], step), nv = Steps(2 * h[v], step);
        for (const double side : {-1.0, 1.0}) {
          for (int i = 0; i <= nu; ++i) {
            for (int j = 0; j <= nv; ++j) {
              Eigen::Vector3d local;
              local[axis] = side * h[axis];
              local[u] = -h[u] + 2 * h[u] * i / nu;
              local[v] = -h[v] + 2 * h[v] * j / nv;
              emit(local);
            }
          }
        }
      }
      return;
    case Shape::kCylinder:
    case Shape::kCapsule: {
      const double r = h.x(), half_length = h.z();
      const int around = Steps(2 * std::numbers::pi * r, step),
                along = Steps(2 * half_length, step);
      for (int i = 0; i < around; ++i) {
        const double a = 2 * std::numbers::pi * i / around;
        for (int j = 0; j <= along; ++j) {
          emit(Eigen::Vector3d(r * std::cos(a), r * std::sin(a),
                               -half_length + 2 * half_length * j / along));
        }
      }
      for (const int end : {-1, 1}) {
        if (p.shape == Shape::kCapsule) {
          SpherePoints(Eigen::Vector3d(0, 0, end * half_length), r, step, end, emit);
          continue;
        }
        const int n = Steps(2 * r, step);
        for (int i = 0; i <= n; ++i) {
          for (int j = 0; j <= n; ++j) {
            const Eigen::Vector3d local(-r + 2 * r * i / n, -r + 2 * r * j / n, end * half_length);
            if (local.head<2>().squaredNorm() <= r * r) emit(local);
          }
        }
      }
      return;
    }
    case Shape::kSphere:
      SpherePoints(Eigen::Vector3d::Zero(), h.x(), step, 0, emit);
      return;
    case Shape::kMesh:
      // Each triangle on a grid `step` apart along its two shorter edges, from the corner between
      // them (a box face's two triangles then hold as many points as the face sampled whole).
      for (const auto& t : p.mesh->triangles) {
        Eigen::Vector3d vertex[3];
        for (int k = 0; k < 3; ++k) vertex[k] = p.mesh->vertices[t[k]].cast<double>();
        int corner = 0;  // opposite the longest edge
        double longest = -1;
        for (int k = 0; k < 3; ++k) {
          const double opposite = (vertex[(k + 1) % 3] - vertex[(k + 2) % 3]).squaredNorm();
          if (opposite > longest) longest = opposite, corner = k;
        }
        const Eigen::Vector3d a = vertex[corner];
        const Eigen::Vector3d ab = vertex[(corner + 1) % 3] - a;
        const Eigen::Vector3d ac = vertex[(corner + 2) % 3] - a;
        const int nb = Steps(ab.norm(), step), nc = Steps(ac.norm(), step);
        for (int i = 0; i <= nb; ++i) {
          const double u = static_cast<double>(i) / nb;
          for (int j = 0; j <= nc; ++j) {
            const double v = static_cast<double>(j) / nc;
            if (u + v > 1 + 1e-12) break;
            emit(Eigen::Vector3d(a + ab * u + ac * v));
          }
        }
      }
      return;
  }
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
      SurfacePoints(p, step, [&](const Eigen::Vector3d& local) {
        const Eigen::Vector3d world = p.pose * local;
        const int column = static_cast<int>((world.x() - image.origin_u) / pixel_size);
        const int row =
            image.height - 1 - static_cast<int>((world[v_axis] - image.origin_v) / pixel_size);
        if (column < 0 || row < 0 || column >= image.width || row >= image.height) return;
        const std::size_t index = static_cast<std::size_t>(row) * image.width + column;
        if (world[depth_axis] > depth[index]) {
          depth[index] = world[depth_axis];
          image.labels[index] = part.label;
        }
      });
    }
  }
  return image;
}

}  // namespace ingress::models

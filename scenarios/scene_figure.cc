#include "scenarios/scene_figure.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "perception/heightmap_png.h"
#include "perception/png_image.h"

namespace ingress::scenarios {
namespace {

struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb kTruth{40, 110, 255};
constexpr Rgb kEstimate{0, 220, 0};
constexpr int kCircleSegments = 72;
constexpr double kFigureCell = 0.025;  // m: the walkaround's voxel (sensors_sim/walkaround.h)
constexpr int kScale = 4;              // pixels per cell

class Canvas {
 public:
  Canvas(const perception::Heightmap& map, double max_height,
         const Eigen::Isometry3d& rectangle_from_truth)
      : map_(map),
        width_(map.cols() * kScale),
        height_(map.rows() * kScale),
        pixels_(static_cast<std::size_t>(width_) * height_ * 3),
        rectangle_from_truth_(rectangle_from_truth) {
    const std::vector<std::uint8_t> cells = perception::HeightmapFigurePixels(map, max_height);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const std::size_t from =
            (static_cast<std::size_t>(y / kScale) * map.cols() + x / kScale) * 3;
        const std::size_t to = (static_cast<std::size_t>(y) * width_ + x) * 3;
        for (int c = 0; c < 3; ++c) pixels_[to + c] = cells[from + c];
      }
    }
  }

  // A segment between two points of the truth frame, projected on the ground.
  void Line(const Eigen::Vector3d& a_truth, const Eigen::Vector3d& b_truth, Rgb colour) {
    const Eigen::Vector3d a = rectangle_from_truth_ * a_truth, b = rectangle_from_truth_ * b_truth;
    const double pixel_size = map_.resolution() / kScale;
    const int samples = static_cast<int>((b - a).head<2>().norm() / (pixel_size / 2)) + 1;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / samples);
      const int x = static_cast<int>(std::floor((p.x() - map_.origin().x()) / pixel_size));
      const int y =
          height_ - 1 - static_cast<int>(std::floor((p.y() - map_.origin().y()) / pixel_size));
      if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
      const std::size_t pixel = (static_cast<std::size_t>(y) * width_ + x) * 3;
      pixels_[pixel] = colour.r, pixels_[pixel + 1] = colour.g, pixels_[pixel + 2] = colour.b;
    }
  }

  void Box(double x_min, double x_max, double y_min, double y_max, double z, Rgb colour,
           const Eigen::Isometry3d& truth_from_box = Eigen::Isometry3d::Identity()) {
    const Eigen::Vector3d c[4] = {truth_from_box * Eigen::Vector3d(x_min, y_min, z),
                                  truth_from_box * Eigen::Vector3d(x_max, y_min, z),
                                  truth_from_box * Eigen::Vector3d(x_max, y_max, z),
                                  truth_from_box * Eigen::Vector3d(x_min, y_max, z)};
    for (int k = 0; k < 4; ++k) Line(c[k], c[(k + 1) % 4], colour);
  }

  // A circle in 3-D (centre, normal, radius), in the truth frame: drawn as its footprint ellipse.
  void Circle(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius,
              Rgb colour) {
    Eigen::Vector3d u = normal.unitOrthogonal();
    const Eigen::Vector3d v = normal.normalized().cross(u);
    Eigen::Vector3d previous = centre + radius * u;
    for (int k = 1; k <= kCircleSegments; ++k) {
      const double a = 2 * std::numbers::pi * k / kCircleSegments;
      const Eigen::Vector3d next = centre + radius * (std::cos(a) * u + std::sin(a) * v);
      Line(previous, next, colour);
      previous = next;
    }
  }

  Status Write(const std::string& path) const {
    return perception::WriteRgbPng(path, width_, height_, pixels_);
  }

 private:
  const perception::Heightmap& map_;
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
  Eigen::Isometry3d rectangle_from_truth_;
};

}  // namespace

Status WriteSceneFigure(const pcl::PointCloud<pcl::PointXYZ>& points,
                        const Eigen::Isometry3d& truth_from_rectangle,
                        const perception::VehicleParts& parts,
                        const Eigen::Isometry3d& truth_from_parts,
                        const models::VehicleTruth& truth, double max_height,
                        const std::string& path) {
  perception::HeightmapConfig grid;
  grid.resolution = kFigureCell;
  auto built = perception::BuildHeightmap(points, grid);
  if (!built.ok()) return Error{path, built.error().Message()};
  Canvas canvas(built.value().heightmap, max_height, truth_from_rectangle.inverse());
  const auto& f = truth.footprint;
  canvas.Box(f.x - f.length / 2, f.x + f.length / 2, f.y - f.width / 2, f.y + f.width / 2, 0,
             kTruth);
  canvas.Box(truth.floor.x_min, truth.floor.x_max, truth.floor.y_min, truth.floor.y_max,
             truth.floor.height, kTruth);
  const auto& w = truth.steering_wheel;
  canvas.Circle(w.centre, w.normal, w.radius, kTruth);
  if (parts.floor.status == perception::PartStatus::kFound) {
    const perception::PartRectangle& r = parts.floor.rectangle;
    canvas.Box(r.x_min, r.x_max, r.y_min, r.y_max, parts.floor.height, kEstimate, truth_from_parts);
  }
  if (parts.wheel.status == perception::PartStatus::kFound) {
    canvas.Circle(truth_from_parts * parts.wheel.centre,
                  truth_from_parts.linear() * parts.wheel.normal, parts.wheel.radius, kEstimate);
  }
  return canvas.Write(path);
}

}  // namespace ingress::scenarios

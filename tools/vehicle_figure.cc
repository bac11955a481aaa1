#include "tools/vehicle_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "models/vehicle_views.h"
#include "perception/internal/png_image.h"

namespace ingress::tools {
namespace {

constexpr int kGap = 12;  // pixels between the two views
constexpr std::uint8_t kBackground = 255;

// Paints `view` with its top-left corner at `top` rows down; outlines where labels change.
void Paint(const models::LabelImage& view, int top, int width, std::vector<std::uint8_t>& rgb) {
  for (int row = 0; row < view.height; ++row) {
    for (int column = 0; column < view.width; ++column) {
      const models::PartLabel label = view.at(column, row);
      if (label == models::PartLabel::kNone) continue;
      bool edge = false;
      for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int c = column + dc, r = row + dr;
        edge |= c < 0 || r < 0 || c >= view.width || r >= view.height || view.at(c, r) != label;
      }
      const models::Rgb colour = edge ? models::Rgb{0, 0, 0} : models::PartLabelColour(label);
      std::uint8_t* pixel = &rgb[(static_cast<std::size_t>(top + row) * width + column) * 3];
      pixel[0] = colour.r, pixel[1] = colour.g, pixel[2] = colour.b;
    }
  }
}

constexpr models::Rgb kLabelColour = {0, 235, 235};  // cyan: no part label has it
constexpr int kLabelLineWidth = 2;                   // pixels

// Draws a line between two points of the view's plane (metres) on the figure.
struct LabelCanvas {
  const models::LabelImage& view;
  int top, width;
  std::vector<std::uint8_t>& rgb;

  void Line(double u0, double v0, double u1, double v1) const {
    const double length = std::hypot(u1 - u0, v1 - v0);
    const int steps = std::max(1, static_cast<int>(2 * length / view.pixel_size));
    for (int k = 0; k <= steps; ++k) {
      const double u = u0 + (u1 - u0) * k / steps, v = v0 + (v1 - v0) * k / steps;
      const int column = static_cast<int>((u - view.origin_u) / view.pixel_size);
      const int row = view.height - 1 - static_cast<int>((v - view.origin_v) / view.pixel_size);
      for (int dc = 0; dc < kLabelLineWidth; ++dc) {
        for (int dr = 0; dr < kLabelLineWidth; ++dr) {
          const int c = column + dc, r = row + dr;
          if (c < 0 || r < 0 || c >= width || r >= view.height) continue;
          std::uint8_t* pixel = &rgb[(static_cast<std::size_t>(top + r) * width + c) * 3];
          pixel[0] = kLabelColour.r, pixel[1] = kLabelColour.g, pixel[2] = kLabelColour.b;
        }
      }
    }
  }
  void Rectangle(double u0, double v0, double u1, double v1) const {
    Line(u0, v0, u1, v0), Line(u1, v0, u1, v1), Line(u1, v1, u0, v1), Line(u0, v1, u0, v0);
  }
};

// The labelled parts: `vertical` is the view's up axis (1 = y for the top view, 2 = z for the
// side view).
void DrawTruth(const models::VehicleTruth& t, const LabelCanvas& canvas, int vertical) {
  auto box = [&](const models::AxisBox& b) {
    canvas.Rectangle(b.min.x(), b.min[vertical], b.max.x(), b.max[vertical]);
  };
  if (vertical == 1) {
    const auto& f = t.footprint;
    canvas.Rectangle(f.x - f.length / 2, f.y - f.width / 2, f.x + f.length / 2, f.y + f.width / 2);
    canvas.Rectangle(t.floor.x_min, t.floor.y_min, t.floor.x_max, t.floor.y_max);
    canvas.Line(t.dashboard.rear_x, t.dashboard.y_min, t.dashboard.rear_x, t.dashboard.y_max);
  } else {
    canvas.Line(t.floor.x_min, t.floor.height, t.floor.x_max, t.floor.height);
    canvas.Line(t.dashboard.rear_x, t.floor.height, t.dashboard.rear_x, t.dashboard.top_z);
  }
  box(t.seat.cushion);
  for (const models::AxisBox& pedal : t.pedals) box(pedal);
  // The wheel's rim: a circle in its plane, projected.
  const auto& w = t.steering_wheel;
  if (w.radius <= 0) return;
  const Eigen::Vector3d a = w.normal.unitOrthogonal(), b = w.normal.cross(a);
  constexpr int kSegments = 72;
  for (int k = 0; k < kSegments; ++k) {
    const double s0 = 2 * M_PI * k / kSegments, s1 = 2 * M_PI * (k + 1) / kSegments;
    const Eigen::Vector3d p0 = w.centre + w.radius * (std::cos(s0) * a + std::sin(s0) * b);
    const Eigen::Vector3d p1 = w.centre + w.radius * (std::cos(s1) * a + std::sin(s1) * b);
    canvas.Line(p0.x(), p0[vertical], p1.x(), p1[vertical]);
  }
}

}  // namespace

Status WriteVehicleFigure(const models::VehicleModel& model, const std::string& path,
                          double pixel_size, const models::VehicleTruth* truth) {
  const models::LabelImage top = models::RenderView(model, models::View::kTop, pixel_size);
  const models::LabelImage side = models::RenderView(model, models::View::kLeftSide, pixel_size);
  const int width = std::max(top.width, side.width);
  const int height = top.height + kGap + side.height;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3, kBackground);
  Paint(top, 0, width, rgb);
  Paint(side, top.height + kGap, width, rgb);
  // The ground line under the side view.
  const int ground_row =
      top.height + kGap + side.height - 1 - static_cast<int>(-side.origin_v / side.pixel_size);
  for (int column = 0; column < width && ground_row < height; ++column) {
    std::uint8_t* pixel = &rgb[(static_cast<std::size_t>(ground_row) * width + column) * 3];
    pixel[0] = pixel[1] = pixel[2] = 90;
  }
  if (truth != nullptr) {
    DrawTruth(*truth, LabelCanvas{top, 0, width, rgb}, 1);
    DrawTruth(*truth, LabelCanvas{side, top.height + kGap, width, rgb}, 2);
  }
  return perception::WriteRgbPng(path, width, height, rgb);
}

}  // namespace ingress::tools

#include "tools/vehicle_figure.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "models/vehicle_views.h"
#include "perception/png_image.h"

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

}  // namespace

Status WriteVehicleFigure(const models::VehicleModel& model, const std::string& path,
                          double pixel_size) {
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
  return perception::WriteRgbPng(path, width, height, rgb);
}

}  // namespace ingress::tools

#include "tools/parts_output.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "perception/heightmap_png.h"
#include "perception/internal/png_image.h"
#include "tools/perceive_view.h"

namespace ingress::tools {
namespace {

using perception::PartStatus;
using perception::PartStatusName;

// Figures draw each grid cell as kScale x kScale pixels so that a 2 cm grid is readable.
constexpr int kScale = 4;

struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb kBlue{40, 80, 255}, kGreen{0, 200, 0}, kRed{220, 30, 30}, kWhite{255, 255, 255};

// An RGB picture of a grid seen from above: +x to the right, +y up.
class Canvas {
 public:
  Canvas(Eigen::Vector2d origin, double cell, int cols, int rows)
      : origin_(origin),
        cell_(cell),
        cols_(cols),
        rows_(rows),
        pixels_(static_cast<std::size_t>(cols) * rows * kScale * kScale * 3, 255) {}
  void FillCell(int col, int row, Rgb c) {
    for (int dy = 0; dy < kScale; ++dy) {
      for (int dx = 0; dx < kScale; ++dx)
        Set(col * kScale + dx, (rows_ - 1 - row) * kScale + dy, c);
    }
  }
  void Dot(double x, double y, Rgb c) {
    const int px = static_cast<int>(std::floor((x - origin_.x()) / cell_ * kScale));
    const int py =
        rows_ * kScale - 1 - static_cast<int>(std::floor((y - origin_.y()) / cell_ * kScale));
    Set(px, py, c);
  }
  void Line(Eigen::Vector2d a, Eigen::Vector2d b, Rgb c) {
    const int steps = static_cast<int>((b - a).norm() / cell_ * kScale * 2) + 1;
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
      Dot(p.x(), p.y(), c);
    }
  }
  void Rectangle(double x0, double x1, double y0, double y1, Rgb c) {
    Line({x0, y0}, {x1, y0}, c), Line({x1, y0}, {x1, y1}, c);
    Line({x1, y1}, {x0, y1}, c), Line({x0, y1}, {x0, y0}, c);
  }
  Status Write(const std::string& path) const {
    return perception::WriteRgbPng(path, cols_ * kScale, rows_ * kScale, pixels_);
  }

 private:
  void Set(int px, int py, Rgb c) {
    if (px < 0 || py < 0 || px >= cols_ * kScale || py >= rows_ * kScale) return;
    const std::size_t i = (static_cast<std::size_t>(py) * cols_ * kScale + px) * 3;
    pixels_[i] = c.r, pixels_[i + 1] = c.g, pixels_[i + 2] = c.b;
  }
  Eigen::Vector2d origin_;
  double cell_;
  int cols_, rows_;
  std::vector<std::uint8_t> pixels_;
};

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json BoxJson(const perception::PartBox& box) {
  return {{"min", Vector(box.min)}, {"max", Vector(box.max)}};
}

nlohmann::json StatusJson(PartStatus status, const std::string& reason, double confidence) {
  nlohmann::json j = {{"status", PartStatusName(status)}, {"confidence", confidence}};
  if (!reason.empty()) j["reason"] = reason;
  return j;
}

nlohmann::json FloorJson(const perception::FloorEstimate& f) {
  nlohmann::json j = StatusJson(f.status, f.reason, f.confidence);
  if (f.status != PartStatus::kFound) return j;
  const perception::PartRectangle& r = f.rectangle;
  j["height"] = f.height;
  j["normal"] = Vector(f.plane.normal);
  j["plane_inliers"] = f.plane_inliers;
  j["rectangle"] = {{"x_min", r.x_min}, {"x_max", r.x_max},     {"y_min", r.y_min},
                    {"y_max", r.y_max}, {"length", r.Length()}, {"width", r.Width()}};
  j["score"] = f.score;
  j["inlier_fraction"] = f.inlier_fraction;
  j["complete"] = f.complete;
  j["edges"] = {{"x_min", perception::EdgeBoundName(f.edges[0])},
                {"x_max", perception::EdgeBoundName(f.edges[1])},
                {"y_min", perception::EdgeBoundName(f.edges[2])},
                {"y_max", perception::EdgeBoundName(f.edges[3])}};
  nlohmann::json impingements = nlohmann::json::array();
  for (const auto& i : f.impingements) {
    nlohmann::json box = BoxJson(i.box);
    box["points"] = i.points;
    impingements.push_back(box);
  }
  j["impingements"] = impingements;
  return j;
}

nlohmann::json WheelJson(const perception::SteeringWheelEstimate& w) {
  nlohmann::json j = StatusJson(w.status, w.reason, w.confidence);
  j["score"] = w.score;
  j["footprint"] = {{"x", w.footprint.x},
                    {"y", w.footprint.y},
                    {"radius", w.footprint.radius},
                    {"tilt_deg", w.footprint.tilt * kDegreesPerRadian}};
  if (w.status != PartStatus::kFound) return j;
  j["fitted"] = w.fitted;
  j["centre"] = Vector(w.centre);
  j["normal"] = Vector(w.normal);
  j["radius"] = w.radius;
  j["diameter"] = 2 * w.radius;
  j["tilt_deg"] = w.tilt * kDegreesPerRadian;
  j["tube_radius"] = w.tube_radius;
  j["fit_points"] = w.fit_points;
  j["fit_rms"] = w.fit_rms;
  nlohmann::json spokes = nlohmann::json::array();
  for (const double angle : w.spoke_angles) spokes.push_back(angle * kDegreesPerRadian);
  j["spoke_angles_deg"] = spokes;  // from the rim's 12 o'clock toward +y
  j["side"] = w.centre.y() >= 0 ? "+y" : "-y";
  j["timing_ms"] = {
      {"slice", w.timing.slice_ms}, {"search", w.timing.search_ms}, {"fit", w.timing.fit_ms}};
  return j;
}

Status FloorFigure(const perception::FloorEstimate& f, const std::string& path) {
  Canvas canvas(f.grid_origin, f.grid_cell, f.grid_cols, f.grid_rows);
  for (int row = 0; row < f.grid_rows; ++row) {
    for (int col = 0; col < f.grid_cols; ++col) {
      const auto cell = f.cells[static_cast<std::size_t>(row) * f.grid_cols + col];
      canvas.FillCell(col, row,
                      cell == perception::FloorCell::kFloor   ? kGreen
                      : cell == perception::FloorCell::kEmpty ? kWhite
                                                              : kRed);
    }
  }
  if (f.status == PartStatus::kFound) {
    const perception::PartRectangle& r = f.rectangle;
    canvas.Rectangle(r.x_min, r.x_max, r.y_min, r.y_max, kBlue);
  }
  return canvas.Write(path);
}

Status WheelFigure(const perception::SteeringWheelEstimate& w, double max_height,
                   const std::string& path) {
  const perception::Heightmap& map = w.slice;
  Canvas canvas(map.origin(), map.resolution(), map.cols(), map.rows());
  const std::vector<std::uint8_t> grey = perception::HeightmapFigurePixels(map, max_height);
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      const std::size_t i = (static_cast<std::size_t>(map.rows() - 1 - row) * map.cols() + col) * 3;
      canvas.FillCell(col, row, {grey[i], grey[i + 1], grey[i + 2]});
    }
  }
  if (w.scores_evaluated > 0) {  // the search ran: its best hypothesis
    const perception::WheelHypothesis& h = w.footprint;
    const double a = h.radius * std::cos(h.tilt), b = h.radius;
    canvas.Rectangle(h.x - a, h.x + a, h.y - b, h.y + b, kBlue);
    for (int k = 0; k < 720; ++k) {
      const double t = 2 * std::numbers::pi * k / 720;
      canvas.Dot(h.x + a * std::cos(t), h.y + b * std::sin(t), kBlue);
    }
  }
  return canvas.Write(path);
}

}  // namespace

nlohmann::json PartsJson(const perception::VehicleParts& p) {
  using perception::DriverSideName;
  const auto& seat = p.seat;
  nlohmann::json seat_json = StatusJson(seat.status, seat.reason, seat.confidence);
  if (seat.status == PartStatus::kFound) {
    seat_json["front_x"] = seat.front_x;
    seat_json["height"] = seat.height;
    seat_json["depth"] = seat.depth;
    seat_json["back_found"] = seat.back_found;
    if (seat.back_found) seat_json["back_x"] = seat.back_x;
  }
  const auto& dash = p.dashboard;
  nlohmann::json dash_json = StatusJson(dash.status, dash.reason, dash.confidence);
  if (dash.status == PartStatus::kFound) {
    dash_json["rear_x"] = dash.rear_x;
    dash_json["top_z"] = dash.top_z;
    dash_json["y_min"] = dash.y_min;
    dash_json["y_max"] = dash.y_max;
  }
  nlohmann::json pedals = StatusJson(p.pedals.status, p.pedals.reason, p.pedals.confidence);
  pedals["boxes"] = nlohmann::json::array();
  for (const auto& box : p.pedals.pedals) pedals["boxes"].push_back(BoxJson(box));
  return {
      {"frame", p.front_resolved() ? "vehicle frame, +x toward the front"
                                   : "vehicle rectangle frame, front not resolved"},
      {"front",
       {{"resolved", p.front_resolved()},
        {"status", perception::FrontStatusName(p.front_status)},
        {"turned_around", p.flipped},
        {"votes", p.front_votes},
        {"votes_cast", p.front_votes_cast},
        {"evidence", p.front_evidence}}},
      {"driver_side", DriverSideName(p.driver_side)},
      {"entry_side", DriverSideName(p.entry_side)},
      {"floor", FloorJson(p.floor)},
      {"cabin_from_model_floor", p.cabin_from_model_floor},
      {"steering_wheel", WheelJson(p.wheel)},
      {"seat", seat_json},
      {"dashboard", dash_json},
      {"pedals", pedals},
      {"timing_ms",
       {{"floor", p.timing.floor_ms}, {"wheel", p.timing.wheel_ms}, {"rest", p.timing.rest_ms}}}};
}

Status WritePartsFigures(const perception::VehicleParts& parts, double max_height,
                         const std::string& folder) {
  if (parts.floor.grid_cols > 0) {
    INGRESS_RETURN_IF_ERROR(FloorFigure(parts.floor, folder + "/floor.png"));
  }
  if (parts.wheel.slice.cols() > 0) {
    INGRESS_RETURN_IF_ERROR(WheelFigure(parts.wheel, max_height, folder + "/steering_wheel.png"));
  }
  return OkStatus();
}

}  // namespace ingress::tools

#include "tools/perceive_view.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <tuple>

#include "models/json_document.h"
#include "perception/cloud_io.h"
#include "perception/heightmap_png.h"
#include "perception/internal/png_image.h"
#include "scenarios/number_text.h"

namespace ingress::tools {
namespace {

nlohmann::json TransformJson(const perception::Transform2D& t) {
  return {{"x", t.x}, {"y", t.y}, {"theta_deg", t.theta * kDegreesPerRadian}};
}

nlohmann::json PeakJson(const perception::RegistrationPeak& peak) {
  return {{"transform", TransformJson(peak.vehicle_from_view)},
          {"matched_cells", peak.score},
          {"resolution", peak.resolution},
          {"matched_m2", peak.MatchedArea()}};
}

}  // namespace

nlohmann::json MatrixJson(const Eigen::Isometry3d& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back(
        {pose.matrix()(r, 0), pose.matrix()(r, 1), pose.matrix()(r, 2), pose.matrix()(r, 3)});
  }
  return rows;
}

Result<perception::ModelPerception> PerceiveModelFile(const std::string& path,
                                                      const perception::Config& config) {
  auto cloud = perception::ReadPcdXyz(path);
  if (!cloud.ok()) return cloud.error();
  auto model = perception::PerceiveModel(cloud.value().cloud, config);
  if (!model.ok()) return Error{path, model.error().Message()};
  return std::move(model).value();
}

nlohmann::json RegistrationJson(const perception::RectifiedCloud& view,
                                const perception::ViewRegistration& r) {
  const Eigen::Isometry3d vehicle_from_sensor =
      r.vehicle_from_rectified * view.rectified_from_input;
  return {{"status", perception::RegistrationStatusName(r.status)},
          {"reason", r.reason},
          {"vehicle_from_view", TransformJson(r.vehicle_from_view)},
          {"vehicle_from_sensor", MatrixJson(vehicle_from_sensor)},
          {"peaks",
           {{"best", PeakJson(r.best)},
            {"coarse", PeakJson(r.coarse)},
            {"second", PeakJson(r.second)},
            {"ratio", r.peak_ratio},
            {"second_refined",
             {{"vehicle_from_view", TransformJson(r.second_icp.target_from_source)},
              {"icp_fitness", r.second_icp.fitness},
              {"distinct", r.second_distinct}}}}},
          {"height_offset", r.height_offset},
          {"translation_constraint",
           {{"weakest", r.constraint.weakest},
            {"weakest_direction",
             {r.constraint.weakest_direction.x(), r.constraint.weakest_direction.y()}},
            {"matched", r.constraint.matched}}},
          {"tilt_correction",
           {{"kept", r.tilt_corrected},
            {"tilt_deg", r.tilt_correction * 180 / std::numbers::pi},
            {"height", r.height_correction},
            {"icp_fitness", r.rigid_icp.fitness},
            {"converged", r.rigid_icp.converged}}},
          {"icp",
           {{"fitness", r.icp.fitness},
            {"rms", r.icp.rms},
            {"converged", r.icp.converged},
            {"hit_iteration_limit", r.icp.hit_iteration_limit}}},
          {"search",
           {{"view_cells", r.view_cells},
            {"rotations", r.rotations},
            {"bounds", r.search_stats.bounds},
            {"leaves", r.search_stats.leaves}}},
          {"view",
           {{"ransac_used", view.ransac_used},
            {"ground_inliers", view.ground_inliers},
            {"points_above_ground", view.above_ground.size()},
            {"points_in_rectangle", r.trimmed.size()}}},
          {"timing_ms",
           {{"heightmap", r.timing.heightmap_ms},
            {"search", r.timing.search_ms},
            {"second_peak", r.timing.second_peak_ms},
            {"icp", r.timing.icp_ms},
            {"tilt_icp", r.timing.tilt_icp_ms},
            {"trim", r.timing.trim_ms}}}};
}

Result<perception::HeadReport> ReadHeadReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path, "cannot open the head report"};
  std::stringstream text;
  text << in.rdbuf();
  Result<nlohmann::json> parsed = models::ParseJson(text.str(), path);
  if (!parsed.ok()) return parsed.error();
  const nlohmann::json& doc = parsed.value();
  if (!doc.is_object() || !doc.contains("reported_head") || !doc["reported_head"].is_object()) {
    return Error{path, "no \"reported_head\" object (height, pitch, roll)"};
  }
  // What a head can report: a height in metres above the ground, a pitch in radians within a
  // quarter turn and a roll within a half (past a quarter for a sensor mounted upside down). A
  // report in millimetres or degrees is refused, not used.
  constexpr double kMinHeadHeight = 0.1, kMaxHeadHeight = 5;  // m
  constexpr double kMaxAngle = std::numbers::pi / 2;
  const nlohmann::json& head = doc["reported_head"];
  perception::HeadReport report;
  for (auto [key, field, low, high, unit] :
       {std::tuple{"height", &report.height, kMinHeadHeight, kMaxHeadHeight, "m"},
        std::tuple{"pitch", &report.pitch, -kMaxAngle, kMaxAngle, "rad"},
        std::tuple{"roll", &report.roll, -2 * kMaxAngle, 2 * kMaxAngle, "rad"}}) {
    const std::string name = std::string("reported_head.") + key;
    if (!head.contains(key) || !head[key].is_number() || !std::isfinite(head[key].get<double>())) {
      return Error{path, name + " must be a finite number"};
    }
    const double value = head[key].get<double>();
    if (value < low || value > high) {
      return Error{path, name + " is " + head[key].dump() + ", not in [" +
                             scenarios::FormatNumber(low) + ", " + scenarios::FormatNumber(high) +
                             "] " + unit};
    }
    *field = value;
  }
  return report;
}

Status WriteRegistrationFigures(const perception::RegistrationTarget& target,
                                const perception::ViewRegistration& registration,
                                double height_tolerance, double max_height,
                                const std::string& folder) {
  const perception::Heightmap& trimmed = registration.trimmed_heightmap;
  INGRESS_RETURN_IF_ERROR(perception::WriteHeightmapFigure(
      trimmed, folder + "/view_trimmed_heightmap.png", max_height));
  const perception::Heightmap& model = target.heightmap();
  std::vector<std::uint8_t> pixels = perception::HeightmapFigurePixels(model, max_height);
  for (int row = 0; row < model.rows() && row < trimmed.rows(); ++row) {
    for (int col = 0; col < model.cols() && col < trimmed.cols(); ++col) {
      if (!trimmed.has_data(col, row)) continue;
      const bool match = std::abs(trimmed.at(col, row) - model.at(col, row)) <= height_tolerance;
      const std::size_t pixel =
          (static_cast<std::size_t>(model.rows() - 1 - row) * model.cols() + col) * 3;
      pixels[pixel] = match ? 0 : 255;
      pixels[pixel + 1] = match ? 255 : 0;
      pixels[pixel + 2] = 0;
    }
  }
  return perception::WriteRgbPng(folder + "/view_registration.png", model.cols(), model.rows(),
                                 pixels);
}

}  // namespace ingress::tools

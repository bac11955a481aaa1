#include "scenarios/results_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/atomic_file.h"
#include "models/json_document.h"

namespace ingress::scenarios {
namespace {

constexpr double kDegreesPerRadian = 180 / std::numbers::pi;
constexpr int kFormatVersion = 1;

nlohmann::json PlanJson(const ScenePlan& plan) {
  nlohmann::json views = nlohmann::json::array();
  for (const PlannedView& v : plan.views) {
    nlohmann::json view = {{"name", v.name}};
    if (!v.preset) {
      view["perimeter_fraction"] = v.perimeter;
      view["standoff_m"] = v.standoff;
      view["height_m"] = v.height;
    }
    views.push_back(view);
  }
  nlohmann::json sensors = nlohmann::json::array();
  for (const SensorKind s : plan.sensors) sensors.push_back(SensorName(s));
  static constexpr const char* kGround[] = {"flat", "tilted", "rough"};
  nlohmann::json scene = {{"index", plan.index},
                          {"id", plan.id},
                          {"seed", plan.seed},
                          {"perception_seed", PerceptionSeed(plan)},
                          {"vehicle", plan.vehicle},
                          {"right_hand_drive", plan.right_hand_drive},
                          {"jitter", plan.jitter},
                          {"placement",
                           {{"x_m", plan.placement.x},
                            {"y_m", plan.placement.y},
                            {"yaw_deg", plan.placement.yaw * kDegreesPerRadian}}},
                          {"ground",
                           {{"kind", kGround[static_cast<int>(plan.ground)]},
                            {"tilt_deg", plan.tilt * kDegreesPerRadian},
                            {"tilt_direction_deg", plan.tilt_direction * kDegreesPerRadian}}},
                          {"clutter", plan.clutter},
                          {"walkaround_frames", plan.simulation.walkaround.frames},
                          {"walkaround_camera", SensorName(plan.walkaround_camera)},
                          {"head", plan.head},
                          {"sensors", sensors},
                          {"views", views}};
  // Only where the scenario draws them, so that scenes of scenarios without them read as before.
  auto draws = [](const std::vector<ValueDraw>& list) {
    nlohmann::json out = nlohmann::json::object();
    for (const ValueDraw& d : list) {
      out[d.key] = {{"p", d.probability}, {"range", {d.range.min, d.range.max}}};
    }
    return out;
  };
  if (!plan.figures.empty()) scene["figures"] = draws(plan.figures);
  if (!plan.features.empty()) scene["features"] = draws(plan.features);
  return scene;
}

}  // namespace

std::string SceneJson(const ScenePlan& plan) {
  nlohmann::json doc = {{"format", "ingress.scene"}, {"version", kFormatVersion}};
  doc["scene"] = PlanJson(plan);
  return doc.dump(2) + "\n";
}

Status WriteSceneResults(const std::string& path, const ScenePlan& plan,
                         const std::vector<MetricRow>& rows, const SceneNotes& notes) {
  nlohmann::json out_rows = nlohmann::json::array();
  for (const MetricRow& row : rows) {
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t i = 0; i < row.values.size(); ++i) {
      // JSON has no NaN: a metric that does not apply is left out.
      if (std::isfinite(row.values[i])) metrics[std::string(Metrics()[i].name)] = row.values[i];
    }
    out_rows.push_back({{"scene", row.scene},
                        {"vehicle", row.vehicle},
                        {"source", row.source},
                        {"sensor", row.sensor},
                        {"metrics", metrics}});
  }
  nlohmann::json out_notes = nlohmann::json::array();
  for (const auto& [source, note] : notes.notes) {
    out_notes.push_back({{"source", source}, {"note", note}});
  }
  const nlohmann::json doc = {{"format", "ingress.results"},
                              {"version", kFormatVersion},
                              {"scene", PlanJson(plan)},
                              {"rows", out_rows},
                              {"notes", out_notes}};
  return WriteTextFileAtomically(path, doc.dump(2) + "\n");
}

Result<std::vector<MetricRow>> ReadSceneResults(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the results file"};
  std::stringstream text;
  text << in.rdbuf();
  Result<nlohmann::json> parsed = models::ParseJson(text.str(), path);
  if (!parsed.ok()) return parsed.error();
  const nlohmann::json& doc = parsed.value();
  INGRESS_RETURN_IF_ERROR(
      models::CheckFormat(doc, path, "ingress.results", kFormatVersion, "results file"));
  if (!doc.contains("rows") || !doc["rows"].is_array()) return Error{path, "no \"rows\" array"};
  std::vector<MetricRow> rows;
  for (std::size_t k = 0; k < doc["rows"].size(); ++k) {
    const nlohmann::json& r = doc["rows"][k];
    const std::string where = "rows[" + std::to_string(k) + "]";
    if (!r.is_object()) return Error{path, where + " is not an object"};
    MetricRow row;
    for (auto [key, field] : {std::pair{"scene", &row.scene}, std::pair{"vehicle", &row.vehicle},
                              std::pair{"source", &row.source}, std::pair{"sensor", &row.sensor}}) {
      if (!r.contains(key) || !r[key].is_string()) {
        return Error{path, where + "." + key + " must be a string"};
      }
      *field = r[key].get<std::string>();
    }
    if (!r.contains("metrics") || !r["metrics"].is_object()) {
      return Error{path, where + ".metrics must be an object"};
    }
    for (const auto& [name, value] : r["metrics"].items()) {
      const std::optional<Metric> metric = MetricByName(name);
      if (!metric) return Error{path, where + ".metrics: unknown metric '" + name + "'"};
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        return Error{path, where + ".metrics." + name + " must be a finite number"};
      }
      row.Set(*metric, value.get<double>());
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace ingress::scenarios

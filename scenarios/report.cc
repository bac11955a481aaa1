#include "scenarios/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "scenarios/gnuplot.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

// The paper's own figures (Rasmussen et al. 2013, Sections IV-A, IV-B and III-B).
constexpr double kPaperTrueWheelDiameter = 0.346;  // m, its golf cart's wheel, measured
constexpr double kPaperWheelDiameterMin = 0.353, kPaperWheelDiameterMax = 0.357;  // m
constexpr int kPaperFloorFound = 7, kPaperFloorViews = 8;
constexpr double kPaperRegistrationMs = 60'000;  // "about one minute" per view
// Detection is judged where the part was visible (grading.h, GradeVisibility).
constexpr double kFloorVisibleForDetection = 0.3;
constexpr double kRimVisibleForDetection = 0.5;

const char* const kSensors[] = {"walkaround", "xtion", "hokuyo"};
const char* const kSensorTitles[] = {"model (walkaround)", "Xtion views", "Hokuyo views"};

enum class Kind { kError, kRate, kCount };
struct Line {
  Line(std::string metric_name, std::string line_label, Kind line_kind,
       std::optional<std::string> when = std::nullopt, double when_at_least = -INFINITY,
       double when_at_most = INFINITY)
      : metric(std::move(metric_name)),
        label(std::move(line_label)),
        kind(line_kind),
        when_metric(std::move(when)),
        when_min(when_at_least),
        when_max(when_at_most) {}
  std::string metric;
  std::string label;
  Kind kind;
  std::optional<std::string> when_metric;
  double when_min, when_max;
};
struct Part {
  std::string title;
  std::vector<Line> lines;
};

const std::vector<Part>& Parts() {
  static const std::vector<Part> kParts = {
      {"Vehicle rectangle",
       {{"vehicle_found", "found", Kind::kRate},
        {"rect_centre_error_m", "centre error", Kind::kError},
        {"rect_heading_error_deg", "heading error (mod 180)", Kind::kError},
        {"rect_length_error_m", "length error", Kind::kError},
        {"rect_width_error_m", "width error", Kind::kError}}},
      {"Registration",
       {{"registered", "registered", Kind::kRate},
        {"reg_translation_error_m", "translation error", Kind::kError},
        {"reg_yaw_error_deg", "yaw error", Kind::kError}}},
      {"Floor",
       {{"floor_found", "found (floor >= 30 % visible)", Kind::kRate, "floor_visible",
         kFloorVisibleForDetection},
        {"floor_found", "found (any)", Kind::kRate},
        {"floor_height_error_m", "height error", Kind::kError},
        {"floor_edge_error_m", "worst edge error", Kind::kError},
        {"floor_beyond_m", "reach past the true floor", Kind::kError},
        {"floor_iou", "intersection over union", Kind::kError},
        {"floor_conservative", "conservative (within 2 cm of the floor)", Kind::kRate},
        {"floor_complete", "complete (every edge on structure)", Kind::kRate}}},
      {"Steering wheel",
       {{"wheel_found", "found (rim >= 50 % visible)", Kind::kRate, "rim_visible",
         kRimVisibleForDetection},
        {"wheel_found", "found where no rim is visible (false)", Kind::kRate, "rim_visible",
         -INFINITY, 0},
        {"wheel_diameter_error_m", "diameter error", Kind::kError},
        {"wheel_centre_error_m", "centre error", Kind::kError},
        {"wheel_tilt_error_deg", "tilt error", Kind::kError},
        {"wheel_tube_error_m", "tube radius error", Kind::kError}}},
      {"Seat",
       {{"seat_found", "found", Kind::kRate},
        {"seat_found", "found (front/back resolved)", Kind::kRate, "front_resolved", 1},
        {"seat_height_error_m", "cushion height error", Kind::kError},
        {"seat_front_error_m", "front edge error", Kind::kError}}},
      {"Dashboard",
       {{"dash_found", "found", Kind::kRate},
        {"dash_found", "found (front/back resolved)", Kind::kRate, "front_resolved", 1},
        {"dash_rear_error_m", "rear face error", Kind::kError},
        {"dash_top_error_m", "top error", Kind::kError}}},
      {"Pedals",
       {{"pedals_found", "pedals found (mean)", Kind::kCount},
        {"pedals_true", "pedals in the truth (mean)", Kind::kCount},
        {"pedals_found_share", "true pedals found (a found centre within 5 cm; mean share)",
         Kind::kCount},
        {"pedal_centre_error_m", "centre error", Kind::kError}}},
      {"Front/back and driver side",
       {{"front_resolved", "front/back resolved", Kind::kRate},
        {"front_correct", "front correct (where resolved)", Kind::kRate},
        {"front_votes", "votes cast (mean)", Kind::kCount},
        {"front_margin", "vote margin (mean)", Kind::kCount},
        {"driver_side_resolved", "driver side resolved", Kind::kRate},
        {"driver_side_correct", "driver side correct (where resolved)", Kind::kRate}}},
  };
  return kParts;
}

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

bool InMetres(const std::string& metric) { return metric.ends_with("_m"); }

// "median / p95 (n)" in mm or deg.
std::string ErrorCell(const std::vector<double>& values, const std::string& metric) {
  if (values.empty()) return "-";
  const double scale = InMetres(metric) ? 1000 : 1;
  const int decimals = metric == "floor_iou" ? 2 : 1;
  return Fixed(scale * Compute(Statistic::kMedian, values), decimals) + " / " +
         Fixed(scale * Compute(Statistic::kP95, values), decimals) + " (" +
         std::to_string(values.size()) + ")";
}

std::string RateCell(const std::vector<double>& values) {
  if (values.empty()) return "-";
  double hits = 0;
  for (const double v : values) hits += v;
  return Fixed(100 * hits / static_cast<double>(values.size()), 0) + " % (" + Fixed(hits, 0) + "/" +
         std::to_string(values.size()) + ")";
}

std::string Unit(const Line& line) {
  if (line.kind != Kind::kError) return "";
  if (line.metric == "floor_iou") return "";
  return InMetres(line.metric) ? ", mm" : ", deg";
}

std::string AccuracyTables(const std::vector<MetricRow>& rows) {
  std::ostringstream out;
  out << "Errors are absolute: median / 95th percentile (rows), in mm or deg. Rates: share (hits/"
         "rows).\n\n";
  for (const Part& part : Parts()) {
    out << "### " << part.title << "\n\n| metric |";
    for (const char* title : kSensorTitles) out << ' ' << title << " |";
    out << "\n|---|---|---|---|\n";
    for (const Line& line : part.lines) {
      out << "| " << line.label << Unit(line) << " |";
      for (const char* sensor : kSensors) {
        RowFilter filter = SensorFilter(sensor);
        filter.when_metric = line.when_metric;
        filter.when_min = line.when_min, filter.when_max = line.when_max;
        const std::vector<double> values = SelectValues(rows, line.metric, filter);
        std::string cell;
        if (line.kind == Kind::kError) {
          cell = ErrorCell(values, line.metric);
        } else if (line.kind == Kind::kRate) {
          cell = RateCell(values);
        } else {
          cell = values.empty() ? "-" : Fixed(Compute(Statistic::kMean, values), 2);
        }
        out << ' ' << cell << " |";
      }
      out << '\n';
    }
    out << '\n';
  }
  return out.str();
}

std::string TimingTable(const std::vector<MetricRow>& rows) {
  static const std::pair<const char*, const char*> kStages[] = {
      {"time_ground_ms", "ground and rectification (model)"},
      {"time_heightmap_ms", "scene heightmap (model)"},
      {"time_vehicle_ms", "vehicle rectangle (model)"},
      {"time_registration_ms", "registration (views)"},
      {"time_floor_ms", "floor"},
      {"time_wheel_ms", "steering wheel"},
      {"time_parts_rest_ms", "seat, dashboard, pedals, sides"}};
  std::ostringstream out;
  out << "| stage | median ms | p95 ms | rows |\n|---|---|---|---|\n";
  for (const auto& [metric, label] : kStages) {
    const std::vector<double> values = SelectValues(rows, metric, SensorFilter("any"));
    if (values.empty()) continue;
    out << "| " << label << " | " << Fixed(Compute(Statistic::kMedian, values), 1) << " | "
        << Fixed(Compute(Statistic::kP95, values), 1) << " | " << values.size() << " |\n";
  }
  return out.str();
}

// The paper tested one golf cart: our golf cart rows beside its figures.
std::string PaperComparison(const std::vector<MetricRow>& rows) {
  std::vector<MetricRow> cart;
  for (const MetricRow& row : rows) {
    if (row.vehicle == "golf_cart") cart.push_back(row);
  }
  if (cart.empty()) return "";
  std::ostringstream out;
  out << "## Beside the paper (golf cart rows only)\n\n"
      << "| | the paper | ours |\n|---|---|---|\n";
  const std::vector<double> diameters =
      SelectValues(cart, "wheel_diameter_m", SensorFilter("views"));
  const std::vector<double> model_diameters =
      SelectValues(cart, "wheel_diameter_m", SensorFilter("walkaround"));
  std::string ours = "-";
  if (!diameters.empty()) {
    ours = Fixed(*std::min_element(diameters.begin(), diameters.end()), 3) + " to " +
           Fixed(*std::max_element(diameters.begin(), diameters.end()), 3) + " m in " +
           std::to_string(diameters.size()) + " views";
  }
  if (!model_diameters.empty()) ours += "; model " + Fixed(model_diameters.front(), 3) + " m";
  out << "| steering wheel diameter (truth " << Fixed(kPaperTrueWheelDiameter, 3)
      << " m in the paper; ours from the catalog's spec) | " << Fixed(kPaperWheelDiameterMin, 3)
      << " to " << Fixed(kPaperWheelDiameterMax, 3) << " m | " << ours << " |\n";
  const std::vector<double> floors = SelectValues(cart, "floor_found", SensorFilter("views"));
  double found = 0;
  for (const double v : floors) found += v;
  out << "| floor found | " << kPaperFloorFound << " of " << kPaperFloorViews << " views | "
      << Fixed(found, 0) << " of " << floors.size() << " views |\n";
  const std::vector<double> times =
      SelectValues(cart, "time_registration_ms", SensorFilter("views"));
  if (!times.empty()) {
    out << "| registration time per view | about " << Fixed(kPaperRegistrationMs / 1000, 0)
        << " s | median " << Fixed(Compute(Statistic::kMedian, times), 0) << " ms, max "
        << Fixed(Compute(Statistic::kMax, times), 0) << " ms |\n";
  }
  out << '\n';
  return out.str();
}

struct Histogram {
  std::string metric, title, file;
};
const Histogram kHistograms[] = {
    {"floor_height_error_m", "floor height error (mm)", "hist_floor_height.png"},
    {"floor_edge_error_m", "floor worst edge error (mm)", "hist_floor_edge.png"},
    {"wheel_diameter_error_m", "wheel diameter error (mm)", "hist_wheel_diameter.png"},
    {"wheel_centre_error_m", "wheel centre error (mm)", "hist_wheel_centre.png"},
    {"reg_translation_error_m", "registration translation error (mm)", "hist_reg_translation.png"},
    {"reg_yaw_error_deg", "registration yaw error (deg)", "hist_reg_yaw.png"},
};

// One histogram per metric, a coloured series per sensor.
Status DrawHistogram(const std::vector<MetricRow>& rows, const Histogram& h,
                     const std::string& path) {
  const double scale = InMetres(h.metric) ? 1000 : 1;
  std::ostringstream script;
  double max_value = 0;
  std::vector<std::string> series;
  for (int s = 0; s < 3; ++s) {
    std::vector<double> values = SelectValues(rows, h.metric, SensorFilter(kSensors[s]));
    if (values.empty()) continue;
    for (double& v : values) v *= scale, max_value = std::max(max_value, v);
    script << DataBlock(kSensors[s], values);
    series.push_back(kSensors[s]);
  }
  if (series.empty()) return Error{path, "no values"};
  const double width = std::max(max_value, 1e-3) / 20;
  script << "set terminal pngcairo noenhanced size 800,500\n"
         << "set title \"" << Quoted(h.title) << "\"\nset xlabel \"" << Quoted(h.title)
         << "\"\nset ylabel \"rows\"\nset style fill transparent solid 0.5\n"
         << "set boxwidth " << width << " absolute\n"
         << "set xrange [0:*]\nset yrange [0:*]\nbin(x) = " << width << " * (floor(x / " << width
         << ") + 0.5)\nplot ";
  for (std::size_t k = 0; k < series.size(); ++k) {
    script << (k ? ", " : "") << '$' << series[k] << " using (bin($1)):(1) smooth freq with boxes "
           << "title \"" << series[k] << "\"";
  }
  script << "\n";
  return PlotToFile(script.str(), path);
}

// The parts' errors whose worst row the summary names.
const std::pair<const char*, const char*> kWorstOf[] = {
    {"rect_centre_error_m", "vehicle rectangle centre"},
    {"reg_translation_error_m", "registration translation"},
    {"floor_height_error_m", "floor height"},
    {"floor_beyond_m", "floor reach past the truth"},
    {"wheel_centre_error_m", "steering wheel centre"},
    {"wheel_diameter_error_m", "steering wheel diameter"},
    {"seat_front_error_m", "seat front edge"},
    {"seat_height_error_m", "seat height"},
    {"dash_rear_error_m", "dashboard face"},
    {"dash_top_error_m", "dashboard top"},
    {"pedal_centre_error_m", "pedal centre"},
};
constexpr std::size_t kMaxRowsListed = 8;

// "[scene_0003 PassengerMid xtion](scenes/scene_0003) ([figure](.../PassengerMid_xtion.png))".
std::string RowLink(const MetricRow& row, const CollectedRows& collected,
                    const std::string& report_folder) {
  std::string text = row.scene + " " + row.source + " " + row.sensor;
  const auto folder = collected.scene_folders.find(row.scene);
  if (folder == collected.scene_folders.end() || report_folder.empty()) return text;
  std::error_code ec;
  const fs::path scene = fs::relative(folder->second, report_folder, ec);
  if (ec) return text;
  text = "[" + text + "](" + scene.string() + ")";
  const std::string figure =
      row.sensor == "walkaround" ? "model.png" : row.source + "_" + row.sensor + ".png";
  if (fs::exists(fs::path(folder->second) / "figures" / figure, ec)) {
    text += " ([figure](" + (scene / "figures" / figure).string() + "))";
  }
  return text;
}

std::string Summary(const CollectedRows& collected, const ReportContext& context) {
  std::ostringstream out;
  out << "## Summary\n\n";
  if (!context.gates.empty()) {
    std::size_t missed = 0;
    for (const GateOutcome& o : context.gates) missed += !o.passed;
    out << "**Gates: " << (context.gates.size() - missed) << " of " << context.gates.size()
        << " passed" << (missed ? ", " + std::to_string(missed) + " missed" : "") << ".**\n\n";
    if (missed) {
      out << "| missed gate | measured | rows | where |\n|---|---|---|---|\n";
      for (const GateOutcome& o : context.gates) {
        if (o.passed) continue;
        out << "| " << o.gate.Describe() << " | " << Fixed(o.value, 4) << " | " << o.rows << " | "
            << o.gate.where << " |\n";
      }
      out << '\n';
    }
  }
  out << "The worst row of each part (errors in mm, or deg):\n\n"
      << "| part | worst | row |\n|---|---|---|\n";
  for (const auto& [metric, label] : kWorstOf) {
    const MetricRow* worst = nullptr;
    for (const MetricRow& row : collected.rows) {
      const double v = row.Get(metric);
      if (std::isfinite(v) && (!worst || v > worst->Get(metric))) worst = &row;
    }
    if (!worst) continue;
    const double scale = InMetres(metric) ? 1000 : 1;
    out << "| " << label << " | " << Fixed(scale * worst->Get(metric), 1) << " | "
        << RowLink(*worst, collected, context.report_folder) << " |\n";
  }
  out << '\n';
  // Front and back: the rows that left them open, and the rows that got them wrong.
  for (const auto& [metric, value, what] :
       {std::tuple{"front_resolved", 0.0,
                   "front/back unresolved (seat, dashboard, pedals and "
                   "driver side not searched)"},
        std::tuple{"front_correct", 0.0, "front/back wrong"}}) {
    std::vector<const MetricRow*> listed;
    for (const MetricRow& row : collected.rows) {
      if (row.Get(metric) == value) listed.push_back(&row);
    }
    out << "- " << what << ": " << listed.size() << " of " << collected.rows.size() << " rows";
    for (std::size_t k = 0; k < listed.size() && k < kMaxRowsListed; ++k) {
      out << (k ? ", " : ": ") << RowLink(*listed[k], collected, context.report_folder);
    }
    out << (listed.size() > kMaxRowsListed ? ", ..." : "") << "\n";
  }
  out << '\n';
  return out.str();
}

}  // namespace

std::string ReportMarkdown(const CollectedRows& collected, const ReportContext& context) {
  std::ostringstream out;
  std::map<std::string, int> vehicles;
  for (const MetricRow& row : collected.rows) {
    if (row.sensor == "walkaround") ++vehicles[row.vehicle];
  }
  out << "# ingress report: " << context.title << "\n\n"
      << collected.scenes << " scenes (" << collected.failed_scenes << " could not be made), "
      << collected.rows.size() << " graded rows (the walkaround model and each sensor view), from";
  for (const std::string& folder : context.batch_folders) out << ' ' << folder;
  out << ".\nVehicles:";
  for (const auto& [name, n] : vehicles) out << ' ' << name << " (" << n << ')';
  out << ".\nEvery row is in metrics.csv; each scene's estimates and notes in "
         "scenes/<id>/results.json.\n\n";
  if (!collected.duplicates.empty()) {
    out << "Scenes found in more than one folder (the first kept): " << collected.duplicates.size()
        << ".\n\n";
  }
  out << Summary(collected, context);
  out << "## Accuracy per part and sensor\n\n" << AccuracyTables(collected.rows);
  out << "## Time per stage\n\n" << TimingTable(collected.rows) << '\n';
  out << PaperComparison(collected.rows);
  if (!context.scene_figures.empty()) {
    out << "## Figures\n\nError histograms: ";
    bool first = true;
    for (const Histogram& h : kHistograms) {
      if (!fs::exists(fs::path(context.report_folder) / "figures" / h.file)) continue;
      out << (first ? "" : ", ") << "[" << h.title << "](figures/" << h.file << ")";
      first = false;
    }
    out << ".\n\nEach scene's model heightmap, truth in blue and estimates in orange (each view's "
           "figure is beside it, figures/VIEW_SENSOR.png):\n\n";
    for (const std::string& figure : context.scene_figures) {
      out << "- [" << figure << "](" << figure << ")\n";
    }
    out << '\n';
  }
  return out.str();
}

Result<std::vector<std::string>> WriteReport(const CollectedRows& collected,
                                             const ReportContext& context,
                                             const std::string& folder) {
  std::vector<std::string> warnings;
  std::error_code ec;
  fs::create_directories(fs::path(folder) / "figures", ec);
  if (ec) return Error{folder, "cannot create the report folder: " + ec.message()};
  if (Status s = WriteTextFileAtomically((fs::path(folder) / "metrics.csv").string(),
                                         MetricsCsv(collected.rows));
      !s.ok()) {
    return s.error();
  }
  for (const Histogram& h : kHistograms) {
    const fs::path path = fs::path(folder) / "figures" / h.file;
    const fs::path temporary = path.string() + ".tmp.png";
    Status drawn = DrawHistogram(collected.rows, h, temporary.string());
    if (drawn.ok()) {
      fs::rename(temporary, path, ec);
      if (ec) drawn = Error{path.string(), ec.message()};
    }
    if (!drawn.ok()) {
      fs::remove(temporary, ec);
      if (drawn.error().what != "no values") warnings.push_back(drawn.error().Message());
    }
  }
  ReportContext with_folder = context;
  with_folder.report_folder = folder;
  const std::string markdown = ReportMarkdown(collected, with_folder);
  if (Status s = WriteTextFileAtomically((fs::path(folder) / "report.md").string(), markdown);
      !s.ok()) {
    return s.error();
  }
  return warnings;
}

}  // namespace ingress::scenarios

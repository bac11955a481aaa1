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
#include "scenarios/scene_figure.h"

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

// The tables' and histograms' columns: the model, then each sensor the rows have, in this order.
struct SensorColumn {
  const char* sensor;  // MetricRow::sensor
  const char* title;
};
constexpr SensorColumn kSensorColumns[] = {{"walkaround", "model (walkaround)"},
                                           {"xtion", "Xtion views"},
                                           {"hokuyo", "Hokuyo views"},
                                           {"d435i", "D435i views"},
                                           {"d455", "D455 views"},
                                           {"mid360", "Mid-360 views"}};

std::vector<SensorColumn> SensorColumns(const std::vector<MetricRow>& rows) {
  std::vector<SensorColumn> columns;
  for (const SensorColumn& column : kSensorColumns) {
    const bool present = std::any_of(rows.begin(), rows.end(), [&](const MetricRow& row) {
      return row.sensor == column.sensor;
    });
    if (present || columns.empty()) columns.push_back(column);
  }
  return columns;
}

// Lines of the accuracy tables beyond one per metric: a detection judged where the part could be
// seen, or where front and back were resolved (the seat and the dashboard are not searched
// otherwise). Each stands first in its metric's part.
struct ConditionalLine {
  Metric metric;
  const char* label;
  Metric when;
  double when_min, when_max;
};
const ConditionalLine kConditional[] = {
    {Metric::kFloorFound, "found (floor >= 30 % visible)", Metric::kFloorVisible,
     kFloorVisibleForDetection, INFINITY},
    {Metric::kWheelFound, "found (rim >= 50 % visible)", Metric::kRimVisible,
     kRimVisibleForDetection, INFINITY},
    {Metric::kWheelFound, "found where no rim is visible (false)", Metric::kRimVisible, -INFINITY,
     0},
    {Metric::kSeatFound, "found (front/back resolved)", Metric::kFrontResolved, 1, INFINITY},
    {Metric::kDashFound, "found (front/back resolved)", Metric::kFrontResolved, 1, INFINITY},
};

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

bool InMetres(Metric metric) { return Info(metric).unit == MetricUnit::kMetres; }

// "median / p95 (n)" in mm, deg or as the ratio it is.
std::string ErrorCell(const std::vector<double>& values, Metric metric) {
  if (values.empty()) return "-";
  const double scale = InMetres(metric) ? 1000 : 1;
  const int decimals = Info(metric).unit == MetricUnit::kRatio ? 2 : 1;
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

std::string UnitSuffix(Metric metric) {
  switch (Info(metric).unit) {
    case MetricUnit::kMetres:
      return ", mm";
    case MetricUnit::kDegrees:
      return ", deg";
    default:
      return "";
  }
}

// "Floor: height error, mm": a metric named by the table's part and label, with its unit.
std::string MetricTitle(Metric metric) {
  return std::string(Info(metric).part) + ": " + std::string(Info(metric).label) +
         UnitSuffix(metric);
}

// One line of a part's table: the metric's statistic per sensor, by its unit (errors as median
// and p95, 0/1 as a rate, shares and counts as a mean).
std::string TableLine(const std::vector<MetricRow>& rows, const std::vector<SensorColumn>& columns,
                      Metric metric, std::string_view label, const RowFilter& condition) {
  std::string line = "| " + std::string(label) + UnitSuffix(metric) + " |";
  for (const SensorColumn& column : columns) {
    RowFilter filter = condition;
    filter.sensor = column.sensor;
    const std::vector<double> values = SelectValues(rows, metric, filter);
    std::string cell;
    switch (Info(metric).unit) {
      case MetricUnit::kFlag:
        cell = RateCell(values);
        break;
      case MetricUnit::kShare:
      case MetricUnit::kCount:
        cell = values.empty() ? "-" : Fixed(Compute(Statistic::kMean, values), 2);
        break;
      default:
        cell = ErrorCell(values, metric);
    }
    line += " " + cell + " |";
  }
  return line + "\n";
}

// A table per part, in the order of the metric table, every metric but the stages' times.
std::string AccuracyTables(const std::vector<MetricRow>& rows) {
  std::ostringstream out;
  out << "Errors are absolute: median / 95th percentile (rows), in mm or deg. Rates: share (hits/"
         "rows).\n\n";
  const std::vector<SensorColumn> columns = SensorColumns(rows);
  std::string_view part;
  for (const MetricInfo& m : Metrics()) {
    if (m.unit == MetricUnit::kMilliseconds) continue;
    if (m.part != part) {
      if (!part.empty()) out << '\n';
      part = m.part;
      out << "### " << part << "\n\n| metric |";
      for (const SensorColumn& column : columns) out << ' ' << column.title << " |";
      out << "\n|---|";
      for (std::size_t c = 0; c < columns.size(); ++c) out << "---|";
      out << '\n';
      for (const ConditionalLine& c : kConditional) {
        if (Info(c.metric).part != part) continue;
        RowFilter condition;
        condition.when_metric = c.when;
        condition.when_min = c.when_min, condition.when_max = c.when_max;
        out << TableLine(rows, columns, c.metric, c.label, condition);
      }
    }
    out << TableLine(rows, columns, m.id, m.label, RowFilter{});
  }
  out << '\n';
  return out.str();
}

std::string TimingTable(const std::vector<MetricRow>& rows) {
  std::ostringstream out;
  out << "| stage | median ms | p95 ms | max ms | rows |\n|---|---|---|---|---|\n";
  for (const MetricInfo& m : Metrics()) {
    if (m.unit != MetricUnit::kMilliseconds) continue;
    const std::vector<double> values = SelectValues(rows, m.id, SensorFilter("any"));
    if (values.empty()) continue;
    out << "| " << m.label << " | " << Fixed(Compute(Statistic::kMedian, values), 1) << " | "
        << Fixed(Compute(Statistic::kP95, values), 1) << " | "
        << Fixed(Compute(Statistic::kMax, values), 1) << " | " << values.size() << " |\n";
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
      SelectValues(cart, Metric::kWheelDiameter, SensorFilter("views"));
  const std::vector<double> model_diameters =
      SelectValues(cart, Metric::kWheelDiameter, SensorFilter("walkaround"));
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
  const std::vector<double> floors = SelectValues(cart, Metric::kFloorFound, SensorFilter("views"));
  double found = 0;
  for (const double v : floors) found += v;
  out << "| floor found | " << kPaperFloorFound << " of " << kPaperFloorViews << " views | "
      << Fixed(found, 0) << " of " << floors.size() << " views |\n";
  const std::vector<double> times =
      SelectValues(cart, Metric::kTimeRegistration, SensorFilter("views"));
  if (!times.empty()) {
    out << "| registration time per view | about " << Fixed(kPaperRegistrationMs / 1000, 0)
        << " s | median " << Fixed(Compute(Statistic::kMedian, times), 0) << " ms, max "
        << Fixed(Compute(Statistic::kMax, times), 0) << " ms |\n";
  }
  out << '\n';
  return out.str();
}

struct Histogram {
  Metric metric;
  std::string file;
};
const Histogram kHistograms[] = {
    {Metric::kFloorHeightError, "hist_floor_height.png"},
    {Metric::kFloorEdgeError, "hist_floor_edge.png"},
    {Metric::kWheelDiameterError, "hist_wheel_diameter.png"},
    {Metric::kWheelCentreError, "hist_wheel_centre.png"},
    {Metric::kRegTranslationError, "hist_reg_translation.png"},
    {Metric::kRegYawError, "hist_reg_yaw.png"},
};

// One histogram per metric, a coloured series per sensor.
Status DrawHistogram(const std::vector<MetricRow>& rows, const Histogram& h,
                     const std::string& path) {
  const double scale = InMetres(h.metric) ? 1000 : 1;
  std::ostringstream script;
  double max_value = 0;
  std::vector<std::string> series;
  for (const SensorColumn& column : SensorColumns(rows)) {
    std::vector<double> values = SelectValues(rows, h.metric, SensorFilter(column.sensor));
    if (values.empty()) continue;
    for (double& v : values) v *= scale, max_value = std::max(max_value, v);
    script << DataBlock(column.sensor, values);
    series.push_back(column.sensor);
  }
  if (series.empty()) return Error{path, "no values"};
  const double width = std::max(max_value, 1e-3) / 20;
  script << "set terminal pngcairo noenhanced size 800,500\n"
         << "set title \"" << Quoted(MetricTitle(h.metric)) << "\"\nset xlabel \""
         << Quoted(MetricTitle(h.metric))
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
constexpr Metric kWorstOf[] = {
    Metric::kRectCentreError, Metric::kRegTranslationError, Metric::kFloorHeightError,
    Metric::kFloorBeyond,     Metric::kWheelCentreError,    Metric::kWheelDiameterError,
    Metric::kSeatFrontError,  Metric::kSeatHeightError,     Metric::kDashRearError,
    Metric::kDashTopError,    Metric::kPedalCentreError,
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
  const std::string figure = SceneFigureFile(row.source, row.sensor);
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
  out << "The worst row of each part:\n\n"
      << "| part | worst | row |\n|---|---|---|\n";
  for (const Metric metric : kWorstOf) {
    const MetricRow* worst = nullptr;
    for (const MetricRow& row : collected.rows) {
      const double v = row.Get(metric);
      if (std::isfinite(v) && (!worst || v > worst->Get(metric))) worst = &row;
    }
    if (!worst) continue;
    const double scale = InMetres(metric) ? 1000 : 1;
    out << "| " << MetricTitle(metric) << " | " << Fixed(scale * worst->Get(metric), 1) << " | "
        << RowLink(*worst, collected, context.report_folder) << " |\n";
  }
  out << '\n';
  // Front and back: the rows that left them open, and the rows that got them wrong.
  for (const auto& [metric, value, what] :
       {std::tuple{Metric::kFrontResolved, 0.0,
                   "front/back unresolved (seat, dashboard, pedals and driver side not searched)"},
        std::tuple{Metric::kFrontCorrect, 0.0, "front/back wrong"}}) {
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
      out << (first ? "" : ", ") << "[" << MetricTitle(h.metric) << "](figures/" << h.file << ")";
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
  INGRESS_RETURN_IF_ERROR(WriteTextFileAtomically((fs::path(folder) / "metrics.csv").string(),
                                                  MetricsCsv(collected.rows)));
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
  INGRESS_RETURN_IF_ERROR(
      WriteTextFileAtomically((fs::path(folder) / "report.md").string(), markdown));
  return warnings;
}

}  // namespace ingress::scenarios

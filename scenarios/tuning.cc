#include "scenarios/tuning.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "scenarios/gnuplot.h"
#include "scenarios/number_text.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxSweepValues = 1000;

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

std::string Value(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

std::string Cell(double v) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", v);
  return text;
}

// A statistic over rows, for the summary columns: {column, metric, statistic, sensor, when}.
struct SummaryColumn {
  const char* column;
  Metric metric;
  Statistic statistic;
  const char* sensor;
  std::optional<Metric> when_metric;
  double when_min;
};
const SummaryColumn kSummary[] = {
    {"registered_rate", Metric::kRegistered, Statistic::kRate, "views", std::nullopt, 0},
    {"floor_found_rate", Metric::kFloorFound, Statistic::kRate, "views", Metric::kFloorVisible,
     0.3},
    {"floor_height_p95_m", Metric::kFloorHeightError, Statistic::kP95, "any", std::nullopt, 0},
    {"floor_edge_median_m", Metric::kFloorEdgeError, Statistic::kMedian, "any", std::nullopt, 0},
    {"wheel_found_rate", Metric::kWheelFound, Statistic::kRate, "views", Metric::kRimVisible, 0.5},
    {"wheel_diameter_median_m", Metric::kWheelDiameterError, Statistic::kMedian, "any",
     std::nullopt, 0},
    {"wheel_centre_median_m", Metric::kWheelCentreError, Statistic::kMedian, "any", std::nullopt,
     0},
};

}  // namespace

Result<Sweep> ParseSweep(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    return Error{"--sweep", "'" + text + "' is not KEY=FIRST:LAST:STEP or KEY=V1,V2,..."};
  }
  Sweep sweep;
  sweep.key = text.substr(0, equals);
  const std::string values = text.substr(equals + 1);
  if (values.find(':') != std::string::npos) {
    const std::vector<std::string> parts = Split(values, ':');
    std::optional<double> first, last, step;
    if (parts.size() == 3)
      first = ParseFiniteNumber(parts[0]), last = ParseFiniteNumber(parts[1]),
      step = ParseFiniteNumber(parts[2]);
    if (!first || !last || !step) {
      return Error{"--sweep", "'" + values + "' is not FIRST:LAST:STEP"};
    }
    if (*step <= 0 || *last < *first) {
      return Error{"--sweep", "'" + values + "': the step must be positive and FIRST <= LAST"};
    }
    const double count = std::floor((*last - *first) / *step + 1e-9) + 1;
    if (count > kMaxSweepValues) {
      return Error{"--sweep", "'" + values + "' gives " + Value(count) + " values (at most " +
                                  std::to_string(kMaxSweepValues) + ")"};
    }
    // Each value from the first by whole steps, so that 0.30 + 7 * 0.02 is not 0.43999.
    for (int k = 0; k < static_cast<int>(count); ++k) {
      sweep.values.push_back(std::round((*first + k * *step) * 1e9) / 1e9);
    }
  } else {
    for (const std::string& part : Split(values, ',')) {
      const auto v = ParseFiniteNumber(part);
      if (!v) return Error{"--sweep", "'" + part + "' in '" + values + "' is not a number"};
      sweep.values.push_back(*v);
    }
  }
  if (sweep.values.empty()) return Error{"--sweep", "'" + text + "' gives no value"};
  return sweep;
}

std::vector<GridPoint> SweepGrid(const std::vector<Sweep>& sweeps) {
  std::vector<GridPoint> grid = {{}};
  for (const Sweep& sweep : sweeps) {
    std::vector<GridPoint> next;
    for (const GridPoint& point : grid) {
      for (const double v : sweep.values) {
        GridPoint extended = point;
        extended.values.push_back(v);
        extended.assignments.push_back(sweep.key + "=" + Value(v));
        next.push_back(std::move(extended));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

std::string Objective::Describe() const {
  return std::string(StatisticName(statistic)) + " of " + std::string(Info(metric).name) + " (" +
         filter.sensor + ", " + (maximize ? "higher" : "lower") + " is better)";
}

Result<Objective> ParseObjective(const std::string& text) {
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.size() < 2 || parts.size() > 3) {
    return Error{"--objective", "'" + text + "' is not METRIC:STATISTIC[:SENSOR]"};
  }
  const std::optional<Metric> metric = MetricByName(parts[0]);
  if (!metric) return Error{"--objective", "'" + parts[0] + "' is not a metric (see metrics.csv)"};
  const auto statistic = ParseStatistic(parts[1]);
  if (!statistic) {
    return Error{"--objective", "'" + parts[1] + "' is not median, p95, max, mean or rate"};
  }
  Objective objective;
  objective.metric = *metric;
  objective.statistic = *statistic;
  objective.filter = SensorFilter(parts.size() == 3 ? parts[2] : "any");
  // Rates and shares found are better higher, and so is the floor's overlap; errors lower.
  const MetricUnit unit = Info(*metric).unit;
  objective.maximize = *statistic == Statistic::kRate || unit == MetricUnit::kFlag ||
                       unit == MetricUnit::kShare || *metric == Metric::kFloorIou;
  return objective;
}

const std::vector<std::string>& TuningSummaryColumns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> columns;
    for (const SummaryColumn& c : kSummary) columns.push_back(c.column);
    return columns;
  }();
  return kColumns;
}

void SummarizeTuningPoint(const std::vector<MetricRow>& rows, const Objective& objective,
                          TuningPoint& point) {
  point.objective =
      Compute(objective.statistic, SelectValues(rows, objective.metric, objective.filter));
  point.summary.clear();
  for (const SummaryColumn& c : kSummary) {
    RowFilter filter = SensorFilter(c.sensor);
    filter.when_metric = c.when_metric, filter.when_min = c.when_min;
    point.summary.push_back(Compute(c.statistic, SelectValues(rows, c.metric, filter)));
  }
  std::vector<double> totals;
  for (const MetricRow& row : rows) {
    double total = 0;
    for (std::size_t i = 0; i < row.values.size(); ++i) {
      if (Metrics()[i].unit == MetricUnit::kMilliseconds && std::isfinite(row.values[i])) {
        total += row.values[i];
      }
    }
    totals.push_back(total);
  }
  point.median_time_ms = Compute(Statistic::kMedian, totals);
}

int BestTuningPoint(const std::vector<TuningPoint>& points, const Objective& objective) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double v = points[i].objective;
    if (!std::isfinite(v)) continue;
    // Ties keep the first (the smallest value of the first sweep): no change without a gain.
    if (best < 0 ||
        (objective.maximize ? v > points[best].objective : v < points[best].objective)) {
      best = i;
    }
  }
  return best;
}

Result<std::vector<std::string>> WriteTuningReport(const std::vector<Sweep>& sweeps,
                                                   const std::vector<TuningPoint>& points,
                                                   const Objective& objective,
                                                   const std::string& folder) {
  std::vector<std::string> warnings;
  const int best = BestTuningPoint(points, objective);
  std::ostringstream csv, md;
  for (const Sweep& s : sweeps) csv << s.key << ',';
  csv << "objective,median_row_time_ms";
  for (const std::string& c : TuningSummaryColumns()) csv << ',' << c;
  csv << ",best\n";
  md << "# ingress tune\n\nObjective: " << objective.Describe() << ". Best marked **best**.\n\n|";
  for (const Sweep& s : sweeps) md << ' ' << s.key << " |";
  md << " objective | median row ms |";
  for (const std::string& c : TuningSummaryColumns()) md << ' ' << c << " |";
  md << " |\n|";
  for (std::size_t k = 0; k < sweeps.size() + 3 + TuningSummaryColumns().size(); ++k) md << "---|";
  md << '\n';
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const TuningPoint& p = points[i];
    md << '|';
    for (const double v : p.values) csv << Value(v) << ',', md << ' ' << Value(v) << " |";
    csv << Cell(p.objective) << ',' << Cell(p.median_time_ms);
    md << ' ' << Cell(p.objective) << " | " << Cell(p.median_time_ms) << " |";
    for (const double v : p.summary) csv << ',' << Cell(v), md << ' ' << Cell(v) << " |";
    csv << ',' << (i == best ? "best" : "") << '\n';
    md << (i == best ? " **best** |" : " |") << '\n';
  }
  if (best >= 0) {
    md << "\nBest: ";
    for (const std::string& a : points[best].assignments) md << "`--set " << a << "` ";
    md << "(objective " << Cell(points[best].objective) << ").\n";
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{folder, "cannot create the folder: " + ec.message()};
  if (sweeps.size() == 1) {
    std::vector<std::pair<double, double>> accuracy, time;
    for (const TuningPoint& p : points) {
      if (std::isfinite(p.objective)) accuracy.push_back({p.values[0], p.objective});
      if (std::isfinite(p.median_time_ms)) time.push_back({p.values[0], p.median_time_ms});
    }
    const fs::path png = fs::path(folder) / "tune.png";
    std::ostringstream script;
    script << DataBlock("accuracy", accuracy) << DataBlock("time", time);
    if (best >= 0) {
      script << DataBlock("best", std::vector<std::pair<double, double>>{
                                      {points[best].values[0], points[best].objective}});
    }
    script
        << "set terminal pngcairo noenhanced size 900,550\nset title \""
        << Quoted(objective.Describe()) << " against " << sweeps[0].key << "\"\nset xlabel \""
        << Quoted(sweeps[0].key) << "\"\nset ylabel \""
        << Quoted(std::string(Info(objective.metric).name) + " " +
                  std::string(StatisticName(objective.statistic)))
        << "\"\nset y2label \"median ms per row\"\nset ytics nomirror\nset y2tics\n"
        << "set key bottom right box opaque\nset offsets graph 0.03, graph 0.03, graph 0.05, graph "
           "0.05\nset grid\nplot $accuracy using 1:2 with "
        << "linespoints lw 2 pt 7 title \"objective\", $time using 1:2 axes x1y2 with lines dt 2 "
        << "title \"time\""
        << (best >= 0 ? ", $best using 1:2 with points pt 6 ps 3 lw 2 title \"best\"" : "") << "\n";
    Status drawn = PlotToFile(script.str(), png.string());
    if (drawn.ok()) {
      md << "\n![objective and time against " << sweeps[0].key << "](tune.png)\n";
    } else {
      warnings.push_back(drawn.error().Message());
    }
  } else {
    md << "\n(A plot is drawn for a single sweep; this grid has " << sweeps.size()
       << " swept keys: see the table.)\n";
  }
  INGRESS_RETURN_IF_ERROR(
      WriteTextFileAtomically((fs::path(folder) / "tune.csv").string(), csv.str()));
  INGRESS_RETURN_IF_ERROR(
      WriteTextFileAtomically((fs::path(folder) / "tune.md").string(), md.str()));
  return warnings;
}

}  // namespace ingress::scenarios

#include "scenarios/metrics_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "scenarios/results_file.h"

namespace ingress::scenarios {
namespace {

namespace fs = std::filesystem;

std::string CsvNumber(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream out;
  out.precision(9);
  out << v;
  return out.str();
}

}  // namespace

Result<CollectedRows> CollectRows(const std::vector<std::string>& batch_folders) {
  CollectedRows collected;
  std::map<std::string, std::vector<MetricRow>> scenes;  // sorted by id
  for (const std::string& folder : batch_folders) {
    const fs::path scenes_folder = fs::path(folder) / "scenes";
    std::error_code ec;
    if (!fs::is_directory(scenes_folder, ec)) {
      return Error{folder, "not a batch folder (no scenes/ inside)"};
    }
    std::vector<fs::path> results;
    for (const auto& entry : fs::directory_iterator(scenes_folder, ec)) {
      const fs::path file = entry.path() / "results.json";
      std::error_code missing;  // a scene still running or cut off has none: not an error
      if (fs::is_regular_file(file, missing)) results.push_back(file);
    }
    if (ec) return Error{scenes_folder.string(), "cannot list the scenes: " + ec.message()};
    std::sort(results.begin(), results.end());
    for (const fs::path& file : results) {
      const std::string id = file.parent_path().filename().string();
      if (scenes.contains(id)) {
        collected.duplicates.push_back(id);
        continue;
      }
      auto rows = ReadSceneResults(file.string());
      if (!rows.ok()) return rows.error();
      scenes[id] = std::move(rows).value();
      collected.scene_folders[id] = file.parent_path().string();
    }
  }
  for (auto& [id, rows] : scenes) {
    ++collected.scenes;
    if (rows.empty()) ++collected.failed_scenes;
    for (MetricRow& row : rows) collected.rows.push_back(std::move(row));
  }
  return collected;
}

std::string MetricsCsv(const std::vector<MetricRow>& rows) {
  std::ostringstream out;
  out << "scene,vehicle,source,sensor";
  for (const MetricInfo& m : Metrics()) out << ',' << m.name;
  out << '\n';
  for (const MetricRow& row : rows) {
    out << row.scene << ',' << row.vehicle << ',' << row.source << ',' << row.sensor;
    for (const double v : row.values) out << ',' << CsvNumber(v);
    out << '\n';
  }
  return out.str();
}

bool RowFilter::Accepts(const MetricRow& row) const {
  if (sensor == "views") {
    if (row.sensor == "walkaround") return false;
  } else if (sensor != "any" && row.sensor != sensor) {
    return false;
  }
  if (when_metric) {
    const double v = row.Get(*when_metric);
    if (!std::isfinite(v) || v < when_min || v > when_max) return false;
  }
  return true;
}

RowFilter SensorFilter(const std::string& sensor) {
  RowFilter filter;
  filter.sensor = sensor;
  return filter;
}

std::vector<double> SelectValues(const std::vector<MetricRow>& rows, Metric metric,
                                 const RowFilter& filter) {
  std::vector<double> values;
  for (const MetricRow& row : rows) {
    if (!filter.Accepts(row)) continue;
    const double v = row.Get(metric);
    if (std::isfinite(v)) values.push_back(v);
  }
  return values;
}

std::optional<Statistic> ParseStatistic(const std::string& name) {
  for (const Statistic s :
       {Statistic::kMedian, Statistic::kP95, Statistic::kMax, Statistic::kMean, Statistic::kRate}) {
    if (StatisticName(s) == name) return s;
  }
  return std::nullopt;
}

std::string_view StatisticName(Statistic statistic) {
  switch (statistic) {
    case Statistic::kMedian:
      return "median";
    case Statistic::kP95:
      return "p95";
    case Statistic::kMax:
      return "max";
    case Statistic::kMean:
      return "mean";
    case Statistic::kRate:
      return "rate";
  }
  return "?";
}

double Compute(Statistic statistic, std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const auto n = values.size();
  switch (statistic) {
    case Statistic::kMedian:
      return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
    case Statistic::kP95: {
      // Nearest rank: the smallest value with at least 95 % of the values at or below it.
      const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
      return values[std::max<std::size_t>(rank, 1) - 1];
    }
    case Statistic::kMax:
      return values.back();
    case Statistic::kMean:
    case Statistic::kRate: {
      double sum = 0;
      for (const double v : values) sum += v;
      return sum / static_cast<double>(n);
    }
  }
  return NAN;
}

}  // namespace ingress::scenarios

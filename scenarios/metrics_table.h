// The graded rows of one or more batch folders (shards of one scenario, or a resumed run), as
// metrics.csv and as the selections and statistics the report and the gates compute.
#ifndef INGRESS_SCENARIOS_METRICS_TABLE_H_
#define INGRESS_SCENARIOS_METRICS_TABLE_H_

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "scenarios/grading.h"

namespace ingress::scenarios {

struct CollectedRows {
  std::vector<MetricRow> rows;  // sorted by scene, the model's row first in each
  int scenes = 0;               // with a results.json
  int failed_scenes = 0;        // whose results.json holds no row (the scene could not be made)
  std::vector<std::string> duplicates;  // scenes found in more than one folder (first kept)
  std::map<std::string, std::string> scene_folders;  // scene id -> DIR/scenes/<id>
};

// Every DIR/scenes/*/results.json. A folder with no scenes, or a results file that cannot be read,
// is an error naming it.
Result<CollectedRows> CollectRows(const std::vector<std::string>& batch_folders);

// One line per row: scene, vehicle, source, sensor, then every metric of metric.h in its order
// (empty where it does not apply).
std::string MetricsCsv(const std::vector<MetricRow>& rows);

// Which rows a statistic is over: a sensor ("walkaround" is the model's row; "views" every
// sensor view; "any" everything) and an optional condition on another metric, at least
// `when_min` (the wheel's detection rate where at least half of the rim was visible) or at most
// `when_max` (false wheels where no rim point was seen).
struct RowFilter {
  std::string sensor = "any";
  std::optional<Metric> when_metric;
  double when_min = -INFINITY;
  double when_max = INFINITY;
  bool Accepts(const MetricRow& row) const;
};

// The rows of one sensor, unconditionally.
RowFilter SensorFilter(const std::string& sensor);

std::vector<double> SelectValues(const std::vector<MetricRow>& rows, Metric metric,
                                 const RowFilter& filter);

enum class Statistic { kMedian, kP95, kMax, kMean, kRate };
std::optional<Statistic> ParseStatistic(const std::string& name);  // median, p95, max, mean, rate
std::string_view StatisticName(Statistic statistic);

// The statistic over the finite values; NaN for none. p95 is the nearest-rank percentile; rate is
// the mean of 0/1 values.
double Compute(Statistic statistic, std::vector<double> values);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_METRICS_TABLE_H_

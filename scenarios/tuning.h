// Tuning: a scenario run once per value (or grid of values) of perception parameters, with the
// accuracy and the time at each value, the best value marked, and a plot of accuracy against the
// swept value (`ingress tune`).
#ifndef INGRESS_SCENARIOS_TUNING_H_
#define INGRESS_SCENARIOS_TUNING_H_

#include <string>
#include <utility>
#include <vector>

#include "core/result.h"
#include "scenarios/metrics_table.h"

namespace ingress::scenarios {

// KEY=FIRST:LAST:STEP (inclusive, e.g. floor.z_max=0.30:0.50:0.02) or KEY=V1,V2,V3.
struct Sweep {
  std::string key;
  std::vector<double> values;
};
Result<Sweep> ParseSweep(const std::string& text);

// Every combination, the first sweep varying slowest: its values (one per sweep) and the same as
// KEY=VALUE assignments.
struct GridPoint {
  std::vector<double> values;
  std::vector<std::string> assignments;
};
std::vector<GridPoint> SweepGrid(const std::vector<Sweep>& sweeps);

// What "best" means: a statistic of a metric over some rows, maximized for rates, else minimized.
struct Objective {
  Metric metric = Metric::kFloorFound;
  Statistic statistic = Statistic::kRate;
  RowFilter filter;
  bool maximize = true;
  std::string Describe() const;
};
// METRIC:STATISTIC[:SENSOR], e.g. floor_height_error_m:p95:views.
Result<Objective> ParseObjective(const std::string& text);

struct TuningPoint {
  std::vector<std::string> assignments;  // KEY=VALUE
  std::vector<double> values;            // one per sweep
  std::string folder;                    // its batch folder
  double objective = NAN;
  double median_time_ms = NAN;  // all stages of a row, median over rows
  std::vector<double> summary;  // TuningSummaryColumns(), in order
};

// The columns tune.csv adds after the objective: detection rates and median errors.
const std::vector<std::string>& TuningSummaryColumns();

// Fills a point's objective and summary from its batch's rows.
void SummarizeTuningPoint(const std::vector<MetricRow>& rows, const Objective& objective,
                          TuningPoint& point);

// The index of the best point (NaN objectives never best); -1 if none has a value.
int BestTuningPoint(const std::vector<TuningPoint>& points, const Objective& objective);

// tune.csv, tune.md and (one sweep only) tune.png with the objective and the time per value.
Result<std::vector<std::string>> WriteTuningReport(const std::vector<Sweep>& sweeps,
                                                   const std::vector<TuningPoint>& points,
                                                   const Objective& objective,
                                                   const std::string& folder);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_TUNING_H_

// Accuracy gates: thresholds on the statistics of the graded rows, read from the `gates:` list of
// a scenario file (scenarios/gates.yaml is what CI grades). `ingress gate DIR` evaluates them and
// fails naming every gate that misses.
//
//   gates:
//     - metric: floor_height_error_m   # any metric's name (scenarios/metric.h)
//       statistic: p95                 # median, p95, max, mean or rate
//       sensor: views                  # walkaround (the model), xtion, hokuyo, views or any
//       when: floor_visible >= 0.3     # optional: only rows where this holds (>= or <=)
//       max: 0.01                      # the statistic must be <= max (or >= min)
#ifndef INGRESS_SCENARIOS_GATES_H_
#define INGRESS_SCENARIOS_GATES_H_

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "scenarios/metrics_table.h"

namespace ingress::scenarios {

struct Gate {
  std::string where;  // "gates.yaml:12", for messages
  Metric metric = Metric::kVehicleFound;
  Statistic statistic = Statistic::kMedian;
  RowFilter filter;
  std::optional<double> max, min;
  std::string Describe() const;  // "p95 floor_height_error_m (views, floor_visible >= 0.3) <= 0.01"
};

// The `gates:` list of a YAML file; unknown keys, metrics and statistics are errors with the line.
Result<std::vector<Gate>> LoadGates(const std::string& path);
Result<std::vector<Gate>> ParseGatesYaml(const std::string& yaml, const std::string& source);

struct GateOutcome {
  Gate gate;
  double value = NAN;  // NaN: no row to compute it over, which fails the gate
  std::size_t rows = 0;
  bool passed = false;
};

std::vector<GateOutcome> EvaluateGates(const std::vector<Gate>& gates,
                                       const std::vector<MetricRow>& rows);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_GATES_H_

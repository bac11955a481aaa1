#include "scenarios/gates.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "scenarios/number_text.h"

namespace ingress::scenarios {
namespace {

const std::set<std::string> kSensors = {"walkaround", "xtion", "hokuyo", "views", "any"};

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  const auto end = s.find_last_not_of(" \t");
  return begin == std::string::npos ? "" : s.substr(begin, end - begin + 1);
}

Result<Gate> ReadGate(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) return Error{where, "each gate must be a mapping (metric, statistic, max...)"};
  Gate gate;
  gate.where = where;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (key != "metric" && key != "statistic" && key != "sensor" && key != "when" && key != "max" &&
        key != "min") {
      return Error{where, "unknown key '" + key + "' (metric, statistic, sensor, when, max, min)"};
    }
    if (!entry.second.IsScalar()) return Error{where, key + " must be a single value"};
  }
  const std::optional<Metric> metric =
      node["metric"] ? MetricByName(node["metric"].Scalar()) : std::nullopt;
  if (!metric) {
    return Error{where, "metric: '" + (node["metric"] ? node["metric"].Scalar() : "") +
                            "' is not a metric (see the columns of metrics.csv)"};
  }
  gate.metric = *metric;
  const std::string statistic = node["statistic"] ? node["statistic"].Scalar() : "";
  const auto parsed = ParseStatistic(statistic);
  if (!parsed)
    return Error{where, "statistic: '" + statistic + "' is not median, p95, max, mean or rate"};
  gate.statistic = *parsed;
  if (node["sensor"]) {
    gate.filter.sensor = node["sensor"].Scalar();
    if (!kSensors.contains(gate.filter.sensor)) {
      return Error{where, "sensor: '" + gate.filter.sensor +
                              "' is not walkaround, xtion, hokuyo, views or any"};
    }
  }
  if (node["when"]) {
    const std::string when = node["when"].Scalar();
    const bool at_least = when.find(">=") != std::string::npos;
    const auto op = at_least ? when.find(">=") : when.find("<=");
    const std::string when_name = Trim(when.substr(0, op));
    const auto value =
        op == std::string::npos ? std::nullopt : ParseFiniteNumber(Trim(when.substr(op + 2)));
    const std::optional<Metric> when_metric = MetricByName(when_name);
    if (op == std::string::npos || !when_metric || !value) {
      return Error{where, "when: '" + when + "' is not 'METRIC >= NUMBER' or 'METRIC <= NUMBER'"};
    }
    gate.filter.when_metric = when_metric;
    (at_least ? gate.filter.when_min : gate.filter.when_max) = *value;
  }
  for (auto [key, field] : {std::pair{"max", &gate.max}, std::pair{"min", &gate.min}}) {
    if (!node[key]) continue;
    const auto value = ParseFiniteNumber(node[key].Scalar());
    if (!value)
      return Error{where, std::string(key) + ": '" + node[key].Scalar() + "' is not a number"};
    *field = *value;
  }
  if (!gate.max && !gate.min) return Error{where, "a gate needs max or min"};
  return gate;
}

}  // namespace

std::string Gate::Describe() const {
  std::string text = std::string(StatisticName(statistic)) + " " + std::string(Info(metric).name) +
                     " (" + filter.sensor;
  if (filter.when_metric) {
    text += ", " + std::string(Info(*filter.when_metric).name) +
            (std::isfinite(filter.when_min) ? " >= " + FormatNumber(filter.when_min)
                                            : " <= " + FormatNumber(filter.when_max));
  }
  text += ")";
  if (max) text += " <= " + FormatNumber(*max);
  if (min) text += std::string(max ? " and" : "") + " >= " + FormatNumber(*min);
  return text;
}

Result<std::vector<Gate>> ParseGatesYaml(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    return Error{e.mark.is_null() ? source : source + ":" + std::to_string(e.mark.line + 1),
                 "not valid YAML: " + e.msg};
  }
  if (!root.IsMap() || !root["gates"]) return Error{source, "no gates: list"};
  const YAML::Node list = root["gates"];
  if (!list.IsSequence() || list.size() == 0) {
    return Error{source + ":" + std::to_string(list.Mark().line + 1),
                 "gates: must be a non-empty list"};
  }
  std::vector<Gate> gates;
  for (const auto& node : list) {
    auto gate = ReadGate(node, source + ":" + std::to_string(node.Mark().line + 1));
    if (!gate.ok()) return gate.error();
    gates.push_back(std::move(gate).value());
  }
  return gates;
}

Result<std::vector<Gate>> LoadGates(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the gates file"};
  std::stringstream text;
  text << in.rdbuf();
  return ParseGatesYaml(text.str(), path);
}

std::vector<GateOutcome> EvaluateGates(const std::vector<Gate>& gates,
                                       const std::vector<MetricRow>& rows) {
  std::vector<GateOutcome> outcomes;
  for (const Gate& gate : gates) {
    GateOutcome outcome{gate};
    const std::vector<double> values = SelectValues(rows, gate.metric, gate.filter);
    outcome.rows = values.size();
    outcome.value = Compute(gate.statistic, values);
    outcome.passed = std::isfinite(outcome.value) && (!gate.max || outcome.value <= *gate.max) &&
                     (!gate.min || outcome.value >= *gate.min);
    outcomes.push_back(outcome);
  }
  return outcomes;
}

}  // namespace ingress::scenarios

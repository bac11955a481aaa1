// Every metric a graded row can hold, defined once: its name (the
// column of metrics.csv, the key of results.json, the word a gate names), its unit, the part it
// grades and the label the report prints. Grading sets rows by the enumerator, which the compiler
// checks; files name metrics by `name`, looked up with MetricByName. Adding a metric is one row
// here (and the enumerator beside it), then the grading that sets it.
#ifndef INGRESS_SCENARIOS_METRIC_H_
#define INGRESS_SCENARIOS_METRIC_H_

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace ingress::scenarios {

// In the order of metrics.csv's columns.
enum class Metric {
  kVehicleFound,
  kRectCentreError,
  kRectHeadingError,
  kRectLengthError,
  kRectWidthError,
  kRegistered,
  kRegTranslationError,
  kRegYawError,
  kRegPeakRatio,
  kFloorVisible,
  kRimVisible,
  kFloorFound,
  kFloorHeightError,
  kFloorBeyond,
  kFloorEdgeError,
  kFloorIou,
  kFloorConservative,
  kFloorComplete,
  kWheelFound,
  kWheelDiameter,
  kWheelDiameterError,
  kWheelCentreError,
  kWheelTiltError,
  kWheelTubeError,
  kSeatFound,
  kSeatHeightError,
  kSeatFrontError,
  kDashFound,
  kDashRearError,
  kDashTopError,
  kPedalsTrue,
  kPedalsFound,
  kPedalsFoundShare,
  kPedalsVisible,
  kPedalsVisibleFoundShare,
  kPedalsFalse,
  kPedalCentreError,
  kFrontResolved,
  kFrontVotes,
  kFrontMargin,
  kFrontCorrect,
  kDriverSideResolved,
  kDriverSideCorrect,
  kTimeGround,
  kTimeHeightmap,
  kTimeVehicle,
  kTimeRectify,
  kTimeRegistration,
  kTimeRegSearch,
  kTimeRegSecondPeak,
  kTimeRegIcp,
  kTimeRegTilt,
  kTimeRegTrim,
  kTimeFloor,
  kTimeWheel,
  kTimePartsRest,
  kTimeView,
};

enum class MetricUnit {
  kFlag,          // 0 or 1: found, correct; the report and the gates take its rate
  kMetres,        // an absolute error (or a size), m; the report prints mm
  kDegrees,       // an absolute error, deg
  kRatio,         // a dimensionless measure (intersection over union, peak ratio)
  kShare,         // a share in [0, 1]; the report prints its mean
  kCount,         // a count; the report prints its mean
  kMilliseconds,  // a stage's time; the report's timing table
};

struct MetricInfo {
  Metric id;
  std::string_view name;  // "floor_height_error_m"
  MetricUnit unit;
  std::string_view part;   // the report's section: "Floor"
  std::string_view label;  // the report's line: "height error"
};

inline constexpr std::size_t kMetricCount = static_cast<std::size_t>(Metric::kTimeView) + 1;

// The table, in Metric's order (a static_assert in metric.cc checks that each row sits at its
// enumerator).
const std::array<MetricInfo, kMetricCount>& Metrics();
inline const MetricInfo& Info(Metric metric) { return Metrics()[static_cast<std::size_t>(metric)]; }
std::optional<Metric> MetricByName(std::string_view name);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_METRIC_H_

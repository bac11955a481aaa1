#include "scenarios/metric.h"

namespace ingress::scenarios {
namespace {

using enum MetricUnit;

constexpr std::array<MetricInfo, kMetricCount> kMetrics = {{
    {Metric::kVehicleFound, "vehicle_found", kFlag, "Vehicle rectangle", "found"},
    {Metric::kRectCentreError, "rect_centre_error_m", kMetres, "Vehicle rectangle", "centre error"},
    {Metric::kRectHeadingError, "rect_heading_error_deg", kDegrees, "Vehicle rectangle",
     "heading error (mod 180)"},
    {Metric::kRectLengthError, "rect_length_error_m", kMetres, "Vehicle rectangle", "length error"},
    {Metric::kRectWidthError, "rect_width_error_m", kMetres, "Vehicle rectangle", "width error"},
    {Metric::kRegistered, "registered", kFlag, "Registration", "registered"},
    {Metric::kRegTranslationError, "reg_translation_error_m", kMetres, "Registration",
     "translation error"},
    {Metric::kRegYawError, "reg_yaw_error_deg", kDegrees, "Registration", "yaw error"},
    {Metric::kRegPeakRatio, "reg_peak_ratio", kRatio, "Registration", "second peak over the best"},
    {Metric::kFloorVisible, "floor_visible", kShare, "Visibility",
     "floor visible (share of its 2 cm cells)"},
    {Metric::kRimVisible, "rim_visible", kShare, "Visibility",
     "rim visible (share of its 10 deg sectors)"},
    {Metric::kFloorFound, "floor_found", kFlag, "Floor", "found (any)"},
    {Metric::kFloorHeightError, "floor_height_error_m", kMetres, "Floor", "height error"},
    {Metric::kFloorBeyond, "floor_beyond_m", kMetres, "Floor", "reach past the true floor"},
    {Metric::kFloorEdgeError, "floor_edge_error_m", kMetres, "Floor", "worst edge error"},
    {Metric::kFloorIou, "floor_iou", kRatio, "Floor", "intersection over union"},
    {Metric::kFloorConservative, "floor_conservative", kFlag, "Floor",
     "conservative (within 2 cm of the floor)"},
    {Metric::kFloorComplete, "floor_complete", kFlag, "Floor",
     "complete (every edge on structure)"},
    {Metric::kWheelFound, "wheel_found", kFlag, "Steering wheel", "found (any)"},
    {Metric::kWheelDiameter, "wheel_diameter_m", kMetres, "Steering wheel", "diameter"},
    {Metric::kWheelDiameterError, "wheel_diameter_error_m", kMetres, "Steering wheel",
     "diameter error"},
    {Metric::kWheelCentreError, "wheel_centre_error_m", kMetres, "Steering wheel", "centre error"},
    {Metric::kWheelTiltError, "wheel_tilt_error_deg", kDegrees, "Steering wheel", "tilt error"},
    {Metric::kWheelTubeError, "wheel_tube_error_m", kMetres, "Steering wheel", "tube radius error"},
    {Metric::kSeatFound, "seat_found", kFlag, "Seat", "found"},
    {Metric::kSeatHeightError, "seat_height_error_m", kMetres, "Seat", "cushion height error"},
    {Metric::kSeatFrontError, "seat_front_error_m", kMetres, "Seat", "front edge error"},
    {Metric::kDashFound, "dash_found", kFlag, "Dashboard", "found"},
    {Metric::kDashRearError, "dash_rear_error_m", kMetres, "Dashboard", "rear face error"},
    {Metric::kDashTopError, "dash_top_error_m", kMetres, "Dashboard", "top error"},
    {Metric::kPedalsTrue, "pedals_true", kCount, "Pedals", "pedals in the truth (mean)"},
    {Metric::kPedalsFound, "pedals_found", kCount, "Pedals", "pedals found (mean)"},
    {Metric::kPedalsFoundShare, "pedals_found_share", kShare, "Pedals",
     "true pedals found (a found centre within 5 cm; mean share)"},
    {Metric::kPedalsVisible, "pedals_visible", kCount, "Pedals",
     "true pedals the view sees (10 points on the pad; mean)"},
    {Metric::kPedalsVisibleFoundShare, "visible_pedals_found_share", kShare, "Pedals",
     "visible pedals found (mean share)"},
    {Metric::kPedalsFalse, "pedals_false", kCount, "Pedals", "found pedals on no true pad (mean)"},
    {Metric::kPedalCentreError, "pedal_centre_error_m", kMetres, "Pedals", "centre error"},
    {Metric::kFrontResolved, "front_resolved", kFlag, "Front/back and driver side",
     "front/back resolved"},
    {Metric::kFrontVotes, "front_votes", kCount, "Front/back and driver side", "votes cast (mean)"},
    {Metric::kFrontMargin, "front_margin", kCount, "Front/back and driver side",
     "vote margin (mean)"},
    {Metric::kFrontCorrect, "front_correct", kFlag, "Front/back and driver side",
     "front correct (where resolved)"},
    {Metric::kDriverSideResolved, "driver_side_resolved", kFlag, "Front/back and driver side",
     "driver side resolved"},
    {Metric::kDriverSideCorrect, "driver_side_correct", kFlag, "Front/back and driver side",
     "driver side correct (where resolved)"},
    {Metric::kTimeGround, "time_ground_ms", kMilliseconds, "Time",
     "ground and rectification (model)"},
    {Metric::kTimeHeightmap, "time_heightmap_ms", kMilliseconds, "Time", "scene heightmap (model)"},
    {Metric::kTimeVehicle, "time_vehicle_ms", kMilliseconds, "Time", "vehicle rectangle (model)"},
    {Metric::kTimeRectify, "time_rectify_ms", kMilliseconds, "Time", "rectification (views)"},
    {Metric::kTimeRegistration, "time_registration_ms", kMilliseconds, "Time",
     "registration (views), all of it"},
    {Metric::kTimeRegSearch, "time_reg_search_ms", kMilliseconds, "Time",
     "registration: view heightmap, coarse and fine search"},
    {Metric::kTimeRegSecondPeak, "time_reg_second_peak_ms", kMilliseconds, "Time",
     "registration: second peak"},
    {Metric::kTimeRegIcp, "time_reg_icp_ms", kMilliseconds, "Time", "registration: ICP"},
    {Metric::kTimeRegTilt, "time_reg_tilt_ms", kMilliseconds, "Time",
     "registration: tilt correction"},
    {Metric::kTimeRegTrim, "time_reg_trim_ms", kMilliseconds, "Time", "registration: trimming"},
    {Metric::kTimeFloor, "time_floor_ms", kMilliseconds, "Time", "floor"},
    {Metric::kTimeWheel, "time_wheel_ms", kMilliseconds, "Time", "steering wheel"},
    {Metric::kTimePartsRest, "time_parts_rest_ms", kMilliseconds, "Time",
     "seat, dashboard, pedals, sides"},
    {Metric::kTimeView, "time_view_ms", kMilliseconds, "Time",
     "the whole view pipeline (PerceiveView)"},
}};

constexpr bool InEnumeratorOrder() {
  for (std::size_t i = 0; i < kMetrics.size(); ++i) {
    if (static_cast<std::size_t>(kMetrics[i].id) != i) return false;
  }
  return true;
}
static_assert(InEnumeratorOrder(), "every row of kMetrics sits at its enumerator");

}  // namespace

const std::array<MetricInfo, kMetricCount>& Metrics() { return kMetrics; }

std::optional<Metric> MetricByName(std::string_view name) {
  for (const MetricInfo& m : kMetrics) {
    if (m.name == name) return m.id;
  }
  return std::nullopt;
}

}  // namespace ingress::scenarios

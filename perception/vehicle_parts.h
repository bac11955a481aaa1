// The whole-vehicle result: every functional part of a registered view or of the
// whole vehicle model, with its status and why it is missing, front and back told apart, and the
// driver's side.
//
// The detectors run in the frame the vehicle rectangle gives (front and back unknown): floor
// (floor.h), then the steering wheel over the floor's x range when there is a floor
// (steering_wheel.h). Front and back are then decided from the parts, each cue a vote:
//   - the wheel's normal leans toward the driver, i.e. to the rear (the rim's front edge is the
//     higher one; weight parts.front_votes_wheel_lean, needs parts.min_lean);
//   - the floor lies ahead of the vehicle's middle (hood and dashboard in front of it, seat and
//     bed behind; weight parts.front_votes_floor);
//   - the wheel lies ahead of the vehicle's middle (weight parts.front_votes_wheel_position).
// Every estimate is then turned into the resolved frame (+x toward the front) if needed, and the
// parts that need a front are measured on the points off the found wheel's disc
// (parts.wheel_clearance): the dashboard in front of the floor, the seat behind it
// (cushion height, front edge, depth, back rest), the pedals among the floor's impingements at
// its front edge and under the wheel (parts.pedal_lateral_reach; the model's wheel for a view
// that does not find its own), the driver's side from the wheel's lateral offset. The seat's
// front edge is where the profile behind the floor rises (sought across a gap in the data,
// parts.seat_gap); a floor reaching past it is cut back to it. The dashboard's rear face is where
// the profile in front of the floor rises, the same way (parts.dashboard_gap), and its top is
// measured on the points in front of that face.
#ifndef INGRESS_PERCEPTION_VEHICLE_PARTS_H_
#define INGRESS_PERCEPTION_VEHICLE_PARTS_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>
#include <vector>

#include "perception/config.h"
#include "perception/dashboard.h"
#include "perception/floor.h"
#include "perception/part_status.h"
#include "perception/part_visibility.h"
#include "perception/pedals.h"
#include "perception/seat.h"
#include "perception/steering_wheel.h"

namespace ingress::perception {

enum class DriverSide { kUnknown, kLeft, kRight };
constexpr std::string_view DriverSideName(DriverSide side) {
  switch (side) {
    case DriverSide::kLeft:
      return "left";
    case DriverSide::kRight:
      return "right";
    case DriverSide::kUnknown:
      break;
  }
  return "unknown";
}

// How front and back were told apart, or why they were not.
enum class FrontStatus {
  kVoted,      // the view's or the model's own cues voted one way
  kFromModel,  // a view registered to a model that resolved it took the model's decision
  kTied,       // cues were seen but their votes cancelled
  kNoCues,     // neither a floor nor a wheel to vote with
};
constexpr std::string_view FrontStatusName(FrontStatus status) {
  switch (status) {
    case FrontStatus::kVoted:
      return "voted";
    case FrontStatus::kFromModel:
      return "from the vehicle model";
    case FrontStatus::kTied:
      return "tied";
    case FrontStatus::kNoCues:
      return "no cues";
  }
  return "unknown";
}

struct VehicleParts {
  // Front and back: how they were decided, the votes (net: positive when the search frame's +x
  // is the front; cast: the weight of every vote, either way), and whether the estimates below
  // were turned by 180 deg to put the front at +x. When not resolved, everything stays in the
  // search frame, and the parts that need a front (seat, dashboard, pedals, driver side) are not
  // searched; `front_evidence` lists every vote with its signed weight.
  FrontStatus front_status = FrontStatus::kNoCues;
  int front_votes = 0;
  int front_votes_cast = 0;
  bool flipped = false;
  std::string front_evidence;
  bool front_resolved() const {
    return front_status == FrontStatus::kVoted || front_status == FrontStatus::kFromModel;
  }
  FloorEstimate floor;
  SteeringWheelEstimate wheel;
  SeatEstimate seat;
  DashboardEstimate dashboard;
  PedalsEstimate pedals;
  // A view that found no floor of its own sought the seat and the dashboard from the model's.
  bool cabin_from_model_floor = false;
  DriverSide driver_side = DriverSide::kUnknown;  // left-hand drive: the wheel at +y
  DriverSide entry_side = DriverSide::kUnknown;   // where the robot stands to climb in
  struct Timing {
    double floor_ms = 0, wheel_ms = 0, rest_ms = 0;
  } timing;
};

// `points` are the vehicle's points in the vehicle rectangle's frame. `model`, for a view
// registered to the whole vehicle model, is what the model's parts are (in the same rectangle):
// its front and back stand instead of the view's votes, its floor height and x range bound the
// view's floor (parts.model_height_reach, parts.model_reach), and its wheel bounds where the
// view's wheel is sought (parts.model_reach) and, when the view finds none, where its pedals are;
// a view that finds no floor seeks the seat and the dashboard from the model's floor; a view's
// seat and dashboard stand only where the model's do (parts.model_reach along x,
// parts.model_height_reach in height), else they are not found and the reason says where each was.
// With the view's `sensor` as well, a part the model has and the view does not find is said to be
// out of view or occluded when most of the places where the model has it are (part_visibility.h),
// and the wheel's rim is fitted along the sensor's rays (wheel.fit_along_rays).
VehicleParts FindVehicleParts(const pcl::PointCloud<pcl::PointXYZ>& points,
                              const VehicleExtent& vehicle, const Config& config,
                              const VehicleParts* model = nullptr,
                              const ViewSensor* sensor = nullptr);

// 180 deg about +z: (x, y) -> (-x, -y), for every estimate and its rasters.
void TurnAround(FloorEstimate& floor);
void TurnAround(SteeringWheelEstimate& wheel);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_VEHICLE_PARTS_H_

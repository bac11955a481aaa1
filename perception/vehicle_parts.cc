#include "perception/vehicle_parts.h"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "core/format.h"
#include "core/stopwatch.h"
#include "perception/internal/cabin_profile.h"

namespace ingress::perception {
namespace {

Heightmap TurnAround(const Heightmap& map) {
  const Eigen::Vector2d size(map.cols() * map.resolution(), map.rows() * map.resolution());
  Heightmap out(-(map.origin() + size), map.resolution(), map.cols(), map.rows());
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      out.at(map.cols() - 1 - col, map.rows() - 1 - row) = map.at(col, row);
    }
  }
  return out;
}

PartBox TurnAround(const PartBox& box) {
  return {{-box.max.x(), -box.max.y(), box.min.z()}, {-box.min.x(), -box.min.y(), box.max.z()}};
}

PartRectangle TurnAround(const PartRectangle& r) {
  return {-r.x_max, -r.x_min, -r.y_max, -r.y_min};
}

Eigen::Vector3d TurnAround(const Eigen::Vector3d& v) { return {-v.x(), -v.y(), v.z()}; }

void DecideFront(const FloorEstimate& floor, const SteeringWheelEstimate& wheel,
                 const PartsConfig& config, VehicleParts& out) {
  std::string evidence;
  auto vote = [&](int votes, const std::string& why) {
    out.front_votes += votes;
    out.front_votes_cast += std::abs(votes);
    evidence += (evidence.empty() ? "" : "; ") + why + Format(" (%+.0f)", votes);
  };
  if (wheel.status == PartStatus::kFound && wheel.fitted) {
    const double lean = std::asin(std::min(1.0, wheel.normal.head<2>().norm()));
    if (lean >= config.min_lean) {
      const int sign = wheel.normal.x() < 0 ? 1 : -1;
      vote(sign * config.front_votes_wheel_lean,
           std::string("the wheel faces ") + (sign > 0 ? "-x" : "+x") + " (toward the driver)");
    }
  }
  if (floor.status == PartStatus::kFound && floor.rectangle.CentreX() != 0) {
    const int sign = floor.rectangle.CentreX() > 0 ? 1 : -1;
    vote(sign * config.front_votes_floor,
         std::string("the floor lies at ") + (sign > 0 ? "+x" : "-x"));
  }
  if (wheel.status == PartStatus::kFound && wheel.centre.x() != 0) {
    const int sign = wheel.centre.x() > 0 ? 1 : -1;
    vote(sign * config.front_votes_wheel_position,
         std::string("the wheel lies at ") + (sign > 0 ? "+x" : "-x"));
  }
  out.flipped = out.front_votes < 0;
  if (out.front_votes_cast == 0) {
    out.front_status = FrontStatus::kNoCues;
    out.front_evidence = "no floor and no wheel";
  } else if (out.front_votes == 0) {
    out.front_status = FrontStatus::kTied;
    out.front_evidence =
        Format("the votes cancelled (%.0f for +x, %.0f for -x): ", out.front_votes_cast / 2,
               out.front_votes_cast / 2) +
        evidence;
  } else {
    out.front_status = FrontStatus::kVoted;
    out.front_evidence = evidence;
  }
}

// Whether the model's resolved frame is turned around from the view's resolved frame
// (`model_sign` is -1 when the model's is turned around from the view's search frame).
bool ModelTurnedInView(const VehicleParts& view, double model_sign) {
  return model_sign * (view.flipped ? -1 : 1) < 0;
}

// The model's floor rectangle in the view's resolved frame, when the model has a floor.
std::optional<PartRectangle> ModelFloorInView(const VehicleParts& view, const VehicleParts* model,
                                              double model_sign) {
  if (!model || model->floor.status != PartStatus::kFound) return std::nullopt;
  const PartRectangle& r = model->floor.rectangle;
  return ModelTurnedInView(view, model_sign) ? TurnAround(r) : r;
}

// The model's wheel in the view's resolved frame, when the model has one.
std::optional<SteeringWheelEstimate> ModelWheelInView(const VehicleParts& view,
                                                      const VehicleParts* model,
                                                      double model_sign) {
  if (!model || model->wheel.status != PartStatus::kFound) return std::nullopt;
  SteeringWheelEstimate wheel = model->wheel;
  if (ModelTurnedInView(view, model_sign)) TurnAround(wheel);
  return wheel;
}

// Where the model has its parts, in the view's search frame (`sign` -1 when the model's resolved
// frame is turned around from it): a few places on each part's surface.
std::vector<Eigen::Vector3d> FloorPlaces(const FloorEstimate& f, double sign) {
  std::vector<Eigen::Vector3d> places;
  const PartRectangle& r = f.rectangle;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double x = r.x_min + (r.x_max - r.x_min) * (i + 0.5) / 4;
      const double y = r.y_min + (r.y_max - r.y_min) * (j + 0.5) / 4;
      places.emplace_back(sign * x, sign * y, f.height);
    }
  }
  return places;
}

std::vector<Eigen::Vector3d> RimPlaces(const SteeringWheelEstimate& w, double sign) {
  const auto [up, side] = PlaneAxes(w.normal);
  std::vector<Eigen::Vector3d> places;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * std::numbers::pi * k / 12;
    const Eigen::Vector3d p = w.centre + w.radius * (std::cos(t) * up + std::sin(t) * side);
    places.emplace_back(sign * p.x(), sign * p.y(), p.z());
  }
  return places;
}

std::vector<Eigen::Vector3d> BoxPlaces(double x0, double x1, double y0, double y1, double z,
                                       double sign) {
  std::vector<Eigen::Vector3d> places;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      places.emplace_back(sign * (x0 + (x1 - x0) * (i + 0.5) / 3),
                          sign * (y0 + (y1 - y0) * (j + 0.5) / 3), z);
    }
  }
  return places;
}

// A missing part whose places are mostly out of view or occluded says so, keeping what the
// detector said after it.
// `map` gives the view's direction map, made the first time a part is missing: binning every
// point of a view by its direction took 3-4 ms of a dense view's parts.
template <typename Estimate, typename MapOf>
void ExplainMissing(MapOf map, const std::vector<Eigen::Vector3d>& places, Estimate& part) {
  if (part.status == PartStatus::kFound) return;
  if (const auto why = map().WhyMissing(places)) {
    part.status = *why;
    part.reason = std::string("where the vehicle model has it is ") +
                  std::string(PartStatusName(*why)) + " from this view" +
                  (part.reason.empty() ? "" : "; " + part.reason);
  }
}

// `part` not found, for `reason`.
template <typename Estimate>
void NoEvidence(Estimate& part, std::string reason) {
  part = Estimate{};
  part.status = PartStatus::kNoEvidence;
  part.reason = std::move(reason);
}

// A view registered to the model sees its seat and dashboard where the model has them, within
// parts.model_reach along x and parts.model_height_reach in height, as a view's floor and wheel do:
// one elsewhere is another surface taken for them (issue 31: past a floor the view does not see,
// the seat's back or the cowl; a view that sees a dashboard's lip edge-on and the floor under it,
// the footwell's wall for the face and the lip's underside for the top, 0.38 m low).
void KeepNearTheModels(const VehicleParts& model, const PartsConfig& config,
                       bool cabin_from_model_floor, SeatEstimate& seat,
                       DashboardEstimate& dashboard) {
  const auto near = [&](double x, double model_x, double z, double model_z) {
    return std::abs(x - model_x) <= config.model_reach &&
           std::abs(z - model_z) <= config.model_height_reach;
  };
  const auto why = [&](const std::string& part, double x, double z, double model_x,
                       double model_z) {
    return std::string(cabin_from_model_floor ? "past the model's floor (this view sees none), "
                                              : "") +
           "the " + part + Format(" found (x = %.2f m, %.2f m high)", x, z) +
           Format(" is not where the model's is (%.2f m, %.2f m", model_x, model_z) +
           Format("; parts.model_reach = %.2f m, parts.model_height_reach = %.2f m)",
                  config.model_reach, config.model_height_reach);
  };
  if (seat.status == PartStatus::kFound && model.seat.status == PartStatus::kFound &&
      !near(seat.front_x, model.seat.front_x, seat.height, model.seat.height)) {
    NoEvidence(seat, why("seat's front", seat.front_x, seat.height, model.seat.front_x,
                         model.seat.height));
  }
  if (dashboard.status == PartStatus::kFound && model.dashboard.status == PartStatus::kFound &&
      !near(dashboard.rear_x, model.dashboard.rear_x, dashboard.top_z, model.dashboard.top_z)) {
    NoEvidence(dashboard, why("dashboard's face", dashboard.rear_x, dashboard.top_z,
                              model.dashboard.rear_x, model.dashboard.top_z));
  }
  // Past a floor it does not see, a view keeps no seat or dashboard the model lacks.
  if (!cabin_from_model_floor) return;
  if (seat.status == PartStatus::kFound && model.seat.status != PartStatus::kFound) {
    NoEvidence(seat, "past the model's floor (this view sees none), and the model has no seat");
  }
  if (dashboard.status == PartStatus::kFound && model.dashboard.status != PartStatus::kFound) {
    NoEvidence(dashboard,
               "past the model's floor (this view sees none), and the model has no dashboard");
  }
}

// The points the cabin's parts are measured on, in one copy: turned round about +z when
// `flipped` (into the resolved frame), and without those within `clearance` of the found
// `wheel`'s disc (given in the resolved frame; null: none), its plane's slab a tube's radius and
// the clearance thick, out to the rim's outer edge and the clearance (the rim, the spokes, the
// hub).
pcl::PointCloud<pcl::PointXYZ> CabinPoints(const pcl::PointCloud<pcl::PointXYZ>& points,
                                           bool flipped, const SteeringWheelEstimate* wheel,
                                           double clearance) {
  const double margin = wheel ? wheel->tube_radius + clearance : 0;
  const double reach = wheel ? wheel->radius + margin : 0;
  pcl::PointCloud<pcl::PointXYZ> out;
  out.reserve(points.size());
  for (const auto& point : points) {
    const pcl::PointXYZ p = flipped ? pcl::PointXYZ(-point.x, -point.y, point.z) : point;
    if (wheel) {
      const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - wheel->centre;
      const double across = d.dot(wheel->normal);
      if (std::abs(across) <= margin &&
          (d - across * wheel->normal).squaredNorm() <= reach * reach) {
        continue;
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

void TurnAround(FloorEstimate& floor) {
  floor.plane.normal = TurnAround(floor.plane.normal);
  floor.rectangle = TurnAround(floor.rectangle);
  floor.particle_filter = TurnAround(floor.particle_filter);
  std::swap(floor.edges[0], floor.edges[1]);
  std::swap(floor.edges[2], floor.edges[3]);
  for (FloorImpingement& i : floor.impingements) i.box = TurnAround(i.box);
  const Eigen::Vector2d size(floor.grid_cols * floor.grid_cell, floor.grid_rows * floor.grid_cell);
  floor.grid_origin = -(floor.grid_origin + size);
  std::reverse(floor.cells.begin(), floor.cells.end());  // row-major: 180 deg is a reversal
}

void TurnAround(SteeringWheelEstimate& wheel) {
  wheel.footprint.x = -wheel.footprint.x;
  wheel.footprint.y = -wheel.footprint.y;
  wheel.centre = TurnAround(wheel.centre);
  wheel.normal = TurnAround(wheel.normal);
  wheel.slice = TurnAround(wheel.slice);
}

VehicleParts FindVehicleParts(const pcl::PointCloud<pcl::PointXYZ>& points,
                              const VehicleExtent& vehicle, const Config& config,
                              const VehicleParts* model, const ViewSensor* sensor) {
  VehicleParts out;
  Clock::time_point start = Clock::now();
  // The model's parts in this search frame (they are reported in the resolved one).
  const double model_sign = model && model->flipped ? -1.0 : 1.0;
  const double reach = config.parts.model_reach;
  FloorLimits floor_limits;
  if (model && model->floor.status == PartStatus::kFound) {
    const PartRectangle& r = model->floor.rectangle;
    floor_limits.x_min = std::min(model_sign * r.x_min, model_sign * r.x_max) - reach;
    floor_limits.x_max = std::max(model_sign * r.x_min, model_sign * r.x_max) + reach;
    floor_limits.height = model->floor.height;
    floor_limits.height_tolerance = config.parts.model_height_reach;
  }
  out.floor = FindFloor(points, vehicle, config.floor, config.seed, floor_limits);
  out.timing.floor_ms = MillisecondsSince(start);

  // The wheel stands over the floor: search its centre over the floor's x range,
  // widened by parts.wheel_reach for a floor seen in part, when there is a floor.
  start = Clock::now();
  WheelLimits limits;
  if (model && model->wheel.status == PartStatus::kFound) {
    const Eigen::Vector3d& c = model->wheel.centre;
    limits.x_min = model_sign * c.x() - reach, limits.x_max = model_sign * c.x() + reach;
    limits.y_min = model_sign * c.y() - reach, limits.y_max = model_sign * c.y() + reach;
    limits.tilt_min = model->wheel.tilt - config.parts.model_tilt_reach;
    limits.tilt_max = model->wheel.tilt + config.parts.model_tilt_reach;
  } else if (out.floor.status == PartStatus::kFound) {
    limits.x_min = out.floor.rectangle.x_min - config.parts.wheel_reach;
    limits.x_max = out.floor.rectangle.x_max + config.parts.wheel_reach;
  }
  out.wheel =
      FindSteeringWheel(points, vehicle, config.wheel, config.seed, limits,
                        sensor ? std::optional<Eigen::Vector3d>(sensor->origin) : std::nullopt);
  out.timing.wheel_ms = MillisecondsSince(start);

  start = Clock::now();
  if (model && model->front_resolved()) {
    // The model's votes (its search frame is this one: the vehicle rectangle's).
    out.front_status = FrontStatus::kFromModel;
    out.front_votes = model->front_votes;
    out.front_votes_cast = model->front_votes_cast;
    out.flipped = model->flipped;
    out.front_evidence = "from the vehicle model";
  } else {
    DecideFront(out.floor, out.wheel, config.parts, out);
  }
  if (out.flipped) {
    TurnAround(out.floor);
    TurnAround(out.wheel);
  }
  if (out.front_resolved()) {
    // A view that misses the wheel leaves the model's out of its top view: its rim, seen in part,
    // stands over the floor's rear and the dashboard's band (a Hokuyo view of a golf cart put the
    // seat's front 8 cm forward, on the rim over it).
    const std::optional<SteeringWheelEstimate> model_wheel =
        out.wheel.status == PartStatus::kFound ? std::nullopt
                                               : ModelWheelInView(out, model, model_sign);
    const SteeringWheelEstimate* wheel = out.wheel.status == PartStatus::kFound ? &out.wheel
                                         : model_wheel                          ? &*model_wheel
                                                                                : nullptr;
    pcl::PointCloud<pcl::PointXYZ> cabin;
    const pcl::PointCloud<pcl::PointXYZ>* frame = &points;
    if (out.flipped || wheel) {
      cabin = CabinPoints(points, out.flipped, wheel, config.parts.wheel_clearance);
      frame = &cabin;
    }
    const Heightmap top = TopView(*frame, vehicle, config.floor.cell_size, config.parts);
    // A view that does not see the floor (a door, the seat's back or the dashboard in the way)
    // seeks the seat and the dashboard behind and before the model's: the view took its front
    // from the model, so the model's resolved frame is this one. Its own floor stays unfound.
    FloorEstimate model_floor;
    FloorEstimate* cabin_floor = &out.floor;
    if (out.floor.status != PartStatus::kFound && model &&
        out.front_status == FrontStatus::kFromModel && model->floor.status == PartStatus::kFound) {
      model_floor = model->floor;
      cabin_floor = &model_floor;
      out.cabin_from_model_floor = true;
    }
    out.seat = FindSeat(*frame, top, *cabin_floor, -vehicle.length / 2, config.parts);
    out.dashboard = FindDashboard(*frame, top, *cabin_floor, config.parts);
    if (model && out.front_status == FrontStatus::kFromModel) {
      KeepNearTheModels(*model, config.parts, out.cabin_from_model_floor, out.seat, out.dashboard);
    }
    // The pedals are sought under the view's wheel, else under the model's (a view that misses the
    // wheel may still see the floor's front, and every pad across it would be a pedal).
    out.pedals = FindPedals(
        *frame, top, out.floor,
        {ModelFloorInView(out, model, model_sign),
         wheel ? std::optional<double>(wheel->centre.y()) : std::nullopt},
        config.parts);
    if (out.wheel.status == PartStatus::kFound &&
        std::abs(out.wheel.centre.y()) >= config.parts.min_offset) {
      out.driver_side = out.wheel.centre.y() > 0 ? DriverSide::kLeft : DriverSide::kRight;
    }
  } else {
    const std::string why = "front and back are not resolved (" + out.front_evidence + ")";
    out.dashboard.reason = out.seat.reason = out.pedals.reason = why;
  }
  out.entry_side = out.driver_side;  // the robot climbs in on the driver's side

  if (model && sensor) {
    std::optional<DirectionMap> made;
    const auto map = [&]() -> const DirectionMap& {
      if (!made) made.emplace(*sensor, config.parts.visibility_bin, config.parts.visibility_margin);
      return *made;
    };
    // The model's parts are in its resolved frame; the view's sensor in this search frame.
    if (model->floor.status == PartStatus::kFound) {
      const std::vector<Eigen::Vector3d> floor = FloorPlaces(model->floor, model_sign);
      ExplainMissing(map, floor, out.floor);
      ExplainMissing(map, floor, out.pedals);  // the pedals stand on the floor's front
    }
    if (model->wheel.status == PartStatus::kFound) {
      ExplainMissing(map, RimPlaces(model->wheel, model_sign), out.wheel);
    }
    if (const SeatEstimate& s = model->seat; s.status == PartStatus::kFound) {
      const PartRectangle& r = model->floor.rectangle;
      ExplainMissing(map,
                     BoxPlaces(s.front_x - std::min(s.depth, config.parts.band), s.front_x, r.y_min,
                               r.y_max, s.height, model_sign),
                     out.seat);
    }
    if (const DashboardEstimate& d = model->dashboard; d.status == PartStatus::kFound) {
      ExplainMissing(
          map,
          BoxPlaces(d.rear_x, d.rear_x + config.parts.band, d.y_min, d.y_max, d.top_z, model_sign),
          out.dashboard);
    }
  }
  out.timing.rest_ms = MillisecondsSince(start);
  return out;
}

}  // namespace ingress::perception

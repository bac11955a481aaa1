#include "models/feature_parts.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "models/feature_sizes.h"
#include "models/primitive_shapes.h"

namespace ingress::models {
namespace {

using Eigen::AlignedBox3d;
using Eigen::Vector3d;

constexpr double kPillarLean = 0.25;         // A-pillars lean back a quarter of their rise
constexpr double kHumpTilt = 30 * std::numbers::pi / 180;  // facing the driver, from vertical
constexpr double kGaugeSpacing = 0.11;
constexpr double kGrabBarRise = 0.12, kGrabBarHalfWidth = 0.15, kGrabBarRadius = 0.015;
constexpr double kShroudMinReach = 0.1;   // the shroud starts at least this far from the hub
constexpr double kConsoleSetback = 0.05;  // its rear end in front of the seat's front edge
constexpr double kArmDrop = 0.05;         // a lipless dashboard's arms end this far under its top
constexpr double kArmIntoFace = 0.02;     // ... and this far into its face
constexpr double kFaceClearance = 0.01;   // between the face and what stands in front of it
constexpr double kBagHalfDepth = 0.12, kBagHalfWidth = 0.17, kBagHeight = 0.2;
constexpr double kBottleRadius = 0.035, kBottleHeight = 0.22;
constexpr double kHolderBelow = 0.06, kHolderThickness = 0.03;  // the bottle's holder under it
constexpr double kJacketHalfX = 0.18, kJacketHalfY = 0.14, kJacketHalfZ = 0.025;
constexpr double kSleeveRadius = 0.035;
constexpr double kJacketYaw = 20 * std::numbers::pi / 180;
constexpr double kFenderThickness = 0.015;
constexpr int kFenderSegments = 24;                        // along the arch's half circle
constexpr double kDoorThickness = 0.04, kDoorRise = 0.25;  // its top above the seat's height
constexpr double kNetCordRadius = 0.008, kNetSpacing = 0.1, kNetHeight = 0.45;  // from the seat
constexpr double kGuardSideShare = 0.7;  // the guard's uprights across this share of the width
constexpr double kGuardBottom = 0.1;     // the lowest bar above the chassis' underside
constexpr double kGuardRise = 0.1;       // the top bar above the hood

Part& NewPart(std::vector<Part>& parts, PartLabel label, std::string name) {
  parts.push_back({label, std::move(name), {}});
  return parts.back();
}

// Where the cage's tubes run: the pillars at |y| = y, the A-pillars leaning back from their foot on
// the cowl, the B-pillars upright at b_x, the rails at `top` (their axes).
struct CageFrame {
  double top, y, a_foot_x, a_foot_z, a_top_x, b_x;
  double AX(double z) const { return a_foot_x - kPillarLean * (z - a_foot_z); }
};

CageFrame ComputeCageFrame(const VehicleSpec& s, const VehicleLayout& l) {
  CageFrame c;
  c.top = s.features.cage_height - kPillarRadius;
  // The pillars stand at the sides, beside the dashboard and the seat rather than on them.
  c.y = std::max(s.floor_width / 2 + kPillarRadius, (s.floor_width / 2 + s.width / 2) / 2);
  // The A-pillars stand on the cowl (where the dashboard meets the hood), clear of the wheels.
  c.a_foot_x = l.dashboard_rear_x + s.dashboard_depth / 2;
  c.a_foot_z = std::min(s.hood_height, s.dashboard_height);
  c.a_top_x = c.AX(c.top);
  // Behind the seat back's top edge.
  const double back_top = s.seat_back_height + l.cushion_thickness;
  c.b_x = std::max(l.rear_x + kPillarRadius, l.seat_rear_x - kSeatBackThickness -
                                                 back_top * std::sin(s.seat_back_angle) -
                                                 2 * kPillarRadius);
  return c;
}

void AddCage(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const VehicleFeatures& f = s.features;
  const CageFrame c = ComputeCageFrame(s, l);
  Part& cage = NewPart(parts, PartLabel::kRollBar, "cage");
  for (double side : {1.0, -1.0}) {
    const double y = side * c.y;
    const Vector3d a_foot(c.a_foot_x, y, c.a_foot_z), a_top(c.a_top_x, y, c.top);
    const Vector3d b_foot(c.b_x, y, s.floor_height), b_top(c.b_x, y, c.top);
    cage.primitives.push_back(RodShape(Shape::kCapsule, a_foot, a_top, kPillarRadius));
    cage.primitives.push_back(RodShape(Shape::kCapsule, b_foot, b_top, kPillarRadius));
    cage.primitives.push_back(RodShape(Shape::kCapsule, a_top, b_top, kPillarRadius));
  }
  cage.primitives.push_back(
      RodShape(Shape::kCapsule, {c.a_top_x, -c.y, c.top}, {c.a_top_x, c.y, c.top}, kPillarRadius));
  cage.primitives.push_back(
      RodShape(Shape::kCapsule, {c.b_x, -c.y, c.top}, {c.b_x, c.y, c.top}, kPillarRadius));
  if (f.roof > 0) {
    const double half = c.y + kPillarRadius + kRoofOverhang / 2;
    cage.primitives.push_back(
        BoxShape({Vector3d(c.b_x - kRoofOverhang, -half, f.cage_height),
                  Vector3d(c.a_top_x + kRoofOverhang, half, f.cage_height + kRoofThickness)}));
  }
}

// A U-shaped bar on the dashboard's top, in front of the passenger.
void AddGrabBar(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double y = -l.driver_y_sign * s.steering_wheel_offset;
  const double x = l.dashboard_rear_x + 2 * kPillarRadius;
  const double z0 = s.dashboard_height, z1 = s.dashboard_height + kGrabBarRise;
  const double half = kGrabBarHalfWidth, r = kGrabBarRadius;
  Part& bar = NewPart(parts, PartLabel::kRollBar, "grab_bar");
  bar.primitives.push_back(RodShape(Shape::kCapsule, {x, y - half, z0}, {x, y - half, z1}, r));
  bar.primitives.push_back(RodShape(Shape::kCapsule, {x, y + half, z0}, {x, y + half, z1}, r));
  bar.primitives.push_back(RodShape(Shape::kCapsule, {x, y - half, z1}, {x, y + half, z1}, r));
}

// A cover round the column where it enters the dashboard (its face or its top).
void AddShroud(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const Vector3d down = -l.wheel_normal;  // from the wheel into the dashboard: +x, -z
  double enter = (l.dashboard_rear_x - l.wheel_centre.x()) / down.x();
  if (down.z() < 0) enter = std::max(enter, (l.wheel_centre.z() - s.dashboard_height) / -down.z());
  const Vector3d a = l.wheel_centre + down * std::max(enter - kShroudLength, kShroudMinReach);
  const Vector3d b = l.wheel_centre + down * (enter + kShroudRadius);
  NewPart(parts, PartLabel::kSteeringColumn, "column_shroud")
      .primitives.push_back(RodShape(Shape::kCapsule, a, b, kShroudRadius));
}

// A round hump on the dashboard's top at the centre line, its disc facing the driver.
void AddHump(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double r = s.features.hump_radius;
  const Vector3d axis(-std::sin(kHumpTilt), 0, std::cos(kHumpTilt));
  const Vector3d centre(l.dashboard_rear_x + r * std::cos(kHumpTilt), 0, s.dashboard_height);
  NewPart(parts, PartLabel::kDashboard, "instrument_hump")
      .primitives.push_back(RodShape(Shape::kCylinder, centre - axis * kHumpHalfHeight,
                                     centre + axis * kHumpHalfHeight, r));
}

// Round dials on the face behind the wheel, below the top (on the lip when there is one).
void AddGauges(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const int count = static_cast<int>(s.features.gauges);
  Part& gauges = NewPart(parts, PartLabel::kDashboard, "gauges");
  const double z = s.dashboard_height - kLipThickness / 2;
  for (int i = 0; i < count; ++i) {
    const double y = l.wheel_centre.y() + (i - (count - 1) / 2.0) * kGaugeSpacing;
    gauges.primitives.push_back(RodShape(Shape::kCylinder,
                                         {l.dashboard_rear_x + kFaceClearance, y, z},
                                         {l.dashboard_rear_x - kGaugeDepth, y, z}, kGaugeRadius));
  }
}

// A toe board rising at 45 deg from the flat floor's end (toe_x) to the footwell's wall, as wide as
// the floor; part of the dashboard's lower front, as in a real cab.
void AddKickPanel(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double run = s.features.kick_panel;
  const double foot_z = l.FloorTop(s.floor_height, l.toe_x);
  const Vector3d outward = Vector3d(-1, 0, 1).normalized();  // toward the driver and up
  const Vector3d mid(l.toe_x + run / 2, 0, foot_z + run / 2);
  Primitive board;
  board.shape = Shape::kBox;
  board.pose = Eigen::Translation3d(mid - outward * kKickPanelThickness / 2) *
               Eigen::AngleAxisd(-std::numbers::pi / 4, Vector3d::UnitY()) *
               Eigen::Isometry3d::Identity();
  board.half_size = {run * std::numbers::sqrt2 / 2, s.floor_width / 2, kKickPanelThickness / 2};
  NewPart(parts, PartLabel::kDashboard, "kick_panel").primitives.push_back(board);
}

// A liner over the flat floor, kMatInset short of its sides and rear, up to the toe; labelled
// floor, as it is what a foot meets.
void AddFloorMat(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double x0 = l.seat_front_x + kMatInset, x1 = l.toe_x;
  NewPart(parts, PartLabel::kFloor, "floor_mat")
      .primitives.push_back(SlopedPanel(x0, x1, 0, s.floor_width - 2 * kMatInset,
                                        l.StepTop(s.floor_height, (x0 + x1) / 2),
                                        s.features.floor_mat, l.floor_rise));
}

void AddConsole(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double x0 = l.seat_front_x + kConsoleSetback, x1 = l.dashboard_rear_x;
  const double base = std::min(l.FloorTop(s.floor_height, x0), l.FloorTop(s.floor_height, x1));
  const double top =
      std::max(l.FloorTop(s.floor_height, x0), l.FloorTop(s.floor_height, x1)) + kConsoleHeight;
  NewPart(parts, PartLabel::kBody, "console")
      .primitives.push_back(BoxShape({Vector3d(x0, -kConsoleWidth / 2, base - l.floor_thickness),
                                      Vector3d(x1, kConsoleWidth / 2, top)}));
}

// An arch over each road wheel's well, following the tyre round its top half.
void AddFenders(const VehicleSpec& s, std::vector<Part>& parts) {
  Part& fenders = NewPart(parts, PartLabel::kBody, "fenders");
  for (const AlignedBox3d& well : WheelWells(s)) {
    Primitive arch;
    arch.shape = Shape::kMesh;
    const double radius = s.tyre_diameter / 2 + kWheelWellGap;
    arch.mesh = std::make_shared<const TriangleMesh>(
        ArchMesh(well.center().x(), s.tyre_diameter / 2, radius, kFenderThickness, well.min().y(),
                 well.max().y()));
    fenders.primitives.push_back(arch);
  }
}

// Half doors closing the cab's sides from the seat's back to the dashboard (or the front well),
// from the floor up to kDoorRise over the seat.
void AddDoors(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const auto wells = WheelWells(s);
  const double x0 = std::max(l.seat_rear_x, wells[2].max().x());
  const double x1 = std::min(l.dashboard_rear_x, wells[0].min().x());
  const double z0 = s.floor_height - l.floor_thickness;
  const double z1 = std::min(s.seat_height + kDoorRise, s.dashboard_height);
  Part& doors = NewPart(parts, PartLabel::kBody, "doors");
  for (double side : {1.0, -1.0}) {
    const double outer = side * s.width / 2, inner = side * (s.width / 2 - kDoorThickness);
    doors.primitives.push_back(BoxShape(
        {Vector3d(x0, std::min(inner, outer), z0), Vector3d(x1, std::max(inner, outer), z1)}));
  }
}

// A net of cords every kNetSpacing in the plane of the cage's pillars, between the B-pillar and
// the A-pillar, from the seat's height up kNetHeight.
void AddSideNets(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const CageFrame c = ComputeCageFrame(s, l);
  const double z0 = s.seat_height, z1 = std::min(s.seat_height + kNetHeight, c.top - kPillarRadius);
  const double x0 = c.b_x + kPillarRadius, x1 = c.AX(z1) - kPillarRadius;
  const int across = std::max(1, static_cast<int>(std::round((x1 - x0) / kNetSpacing)));
  const int up = std::max(1, static_cast<int>(std::round((z1 - z0) / kNetSpacing)));
  Part& nets = NewPart(parts, PartLabel::kBody, "side_nets");
  for (double side : {1.0, -1.0}) {
    const double y = side * c.y;
    for (int i = 0; i <= across; ++i) {
      const double x = x0 + (x1 - x0) * i / across;
      nets.primitives.push_back(RodShape(Shape::kCapsule, {x, y, z0}, {x, y, z1}, kNetCordRadius));
    }
    for (int j = 0; j <= up; ++j) {
      const double z = z0 + (z1 - z0) * j / up;
      nets.primitives.push_back(RodShape(Shape::kCapsule, {x0, y, z}, {x1, y, z}, kNetCordRadius));
    }
  }
}

// A tube frame kGuardReach ahead of the front bumper: two uprights, three bars across and struts
// back to the bumper.
void AddBrushGuard(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const double x = l.front_x + kGuardReach, y = kGuardSideShare * s.width / 2;
  const double z0 = s.ground_clearance + kGuardBottom, z1 = s.hood_height + kGuardRise;
  const double r = kGuardRadius;
  Part& guard = NewPart(parts, PartLabel::kBody, "brush_guard");
  for (double side : {1.0, -1.0}) {
    guard.primitives.push_back(RodShape(Shape::kCapsule, {x, side * y, z0}, {x, side * y, z1}, r));
    for (double z : {z0, (z0 + z1) / 2}) {
      guard.primitives.push_back(
          RodShape(Shape::kCapsule, {x, side * y, z}, {l.front_x, side * y, z}, r));
    }
  }
  for (double z : {z0, (z0 + z1) / 2, z1}) {
    guard.primitives.push_back(RodShape(Shape::kCapsule, {x, -y, z}, {x, y, z}, r));
  }
}

// A headrest on the seat back's top over each cushion, leaning with the back.
void AddHeadrests(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const int count = std::max(1, static_cast<int>(s.features.seat_cushions));
  const double gap = count > 1 ? s.features.seat_gap : 0;
  const double width = (s.seat_width - (count - 1) * gap) / count;
  const double back_top = s.seat_back_height + l.cushion_thickness;
  Part& rests = NewPart(parts, PartLabel::kSeatBack, "headrests");
  for (int i = 0; i < count; ++i) {
    Primitive p;
    p.shape = Shape::kBox;
    p.pose = Eigen::Translation3d(l.seat_rear_x, 0, s.seat_height - l.cushion_thickness) *
             Eigen::AngleAxisd(-s.seat_back_angle, Vector3d::UnitY()) *
             Eigen::Translation3d(-kSeatBackThickness / 2,
                                  -s.seat_width / 2 + width / 2 + i * (width + gap),
                                  back_top + kHeadrestHeight / 2);
    p.half_size = {kHeadrestDepth / 2, kHeadrestWidth / 2, kHeadrestHeight / 2};
    rests.primitives.push_back(p);
  }
}

// Each pad's arm, from its top up and forward to the lip's underside (or into the face).
void AddPedalArms(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  std::vector<AlignedBox3d> pads;
  for (const Part& part : parts) {
    if (part.label == PartLabel::kPedal && !part.primitives.empty()) {
      pads.push_back(BoundingBox(part));
    }
  }
  const double lip = s.features.lip_depth;
  const double top = s.dashboard_height - (lip > 0 ? kLipThickness : kArmDrop);
  const double end_x = l.dashboard_rear_x + (lip > 0 ? lip / 2 : kArmIntoFace);
  Part& arms = NewPart(parts, PartLabel::kBody, "pedal_arms");
  for (const AlignedBox3d& pad : pads) {
    const Vector3d from(pad.center().x(), pad.center().y(), pad.max().z());
    arms.primitives.push_back(
        RodShape(Shape::kCapsule, from, {std::max(end_x, from.x()), from.y(), top}, kArmRadius));
  }
}

void AddCabClutter(const VehicleSpec& s, const VehicleLayout& l, std::vector<Part>& parts) {
  const VehicleFeatures& f = s.features;
  const double passenger_y = -l.driver_y_sign * s.steering_wheel_offset;
  if (f.bag_on_seat > 0) {
    const double x = l.seat_front_x - s.seat_depth / 2;
    NewPart(parts, PartLabel::kClutter, "bag_on_seat")
        .primitives.push_back(
            BoxShape({Vector3d(x - kBagHalfDepth, passenger_y - kBagHalfWidth, s.seat_height),
                      Vector3d(x + kBagHalfDepth, passenger_y + kBagHalfWidth,
                               s.seat_height + kBagHeight)}));
  }
  if (f.bottle > 0) {
    const double x = l.dashboard_rear_x - kBottleRadius - kFaceClearance;
    const double z = s.dashboard_height - kLipThickness - kBottleHeight / 2;
    Part& bottle = NewPart(parts, PartLabel::kClutter, "bottle");
    bottle.primitives.push_back(RodShape(Shape::kCylinder, {x, passenger_y, z - kBottleHeight / 2},
                                         {x, passenger_y, z + kBottleHeight / 2}, kBottleRadius));
    bottle.primitives.push_back(
        BoxShape({Vector3d(x - kBottleRadius - kFaceClearance,
                           passenger_y - kBottleRadius - kFaceClearance, z - kHolderBelow),
                  Vector3d(l.dashboard_rear_x, passenger_y + kBottleRadius + kFaceClearance,
                           z - kHolderBelow + kHolderThickness)}));
  }
  if (f.jacket > 0) {
    const double x = l.floor_centre_x;
    const double z = l.StepTop(s.floor_height, x);
    Part& jacket = NewPart(parts, PartLabel::kClutter, "jacket");
    Primitive body;
    body.shape = Shape::kBox;
    body.pose = Eigen::Translation3d(x, passenger_y, z + kJacketHalfZ) *
                Eigen::AngleAxisd(kJacketYaw, Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
    body.half_size = {kJacketHalfX, kJacketHalfY, kJacketHalfZ};
    jacket.primitives.push_back(body);
    // A sleeve across it.
    jacket.primitives.push_back(
        RodShape(Shape::kCapsule, {x - 0.1, passenger_y + 0.12, z + kSleeveRadius},
                 {x + 0.22, passenger_y + 0.2, z + kSleeveRadius}, kSleeveRadius));
  }
}

}  // namespace

void AddFeatureParts(const VehicleSpec& spec, const VehicleLayout& layout,
                     std::vector<Part>& parts) {
  const VehicleFeatures& f = spec.features;
  if (f.cage > 0) AddCage(spec, layout, parts);
  if (f.grab_bar > 0) AddGrabBar(spec, layout, parts);
  if (f.column_shroud > 0) AddShroud(spec, layout, parts);
  if (f.hump_radius > 0) AddHump(spec, layout, parts);
  if (f.gauges > 0) AddGauges(spec, layout, parts);
  if (f.kick_panel > 0) AddKickPanel(spec, layout, parts);
  if (f.floor_mat > 0) AddFloorMat(spec, layout, parts);
  if (f.console > 0) AddConsole(spec, layout, parts);
  if (f.fenders > 0) AddFenders(spec, parts);
  if (f.doors > 0) AddDoors(spec, layout, parts);
  if (f.side_nets > 0) AddSideNets(spec, layout, parts);
  if (f.brush_guard > 0) AddBrushGuard(spec, layout, parts);
  if (f.headrests > 0) AddHeadrests(spec, layout, parts);
  if (f.pedal_arms > 0) AddPedalArms(spec, layout, parts);
  AddCabClutter(spec, layout, parts);
}

TriangleMesh CurvedHoodMesh(double x0, double x1, double width, double z0, double z1) {
  // A height field over a (kAlong + 1) x (kAcross + 1) grid: the top falls by kFrontDrop of the
  // shell's height toward the front (cubically, from level at the dashboard) and by kSideDrop
  // toward the sides (quartically, a crown).
  constexpr int kAlong = 24, kAcross = 16;
  constexpr double kFrontDrop = 0.5, kSideDrop = 0.25;
  const double h = z1 - z0;
  auto top = [&](int i, int j) {
    const double u = static_cast<double>(i) / kAlong;  // 0 at the dashboard
    const double v = 2.0 * j / kAcross - 1;            // -1 .. 1 across
    return z1 - h * (kFrontDrop * u * u * u + kSideDrop * v * v * v * v);
  };
  TriangleMesh mesh;
  auto index = [](int i, int j, int layer) {
    return static_cast<std::uint32_t>(layer * (kAlong + 1) * (kAcross + 1) + i * (kAcross + 1) + j);
  };
  for (int layer = 0; layer < 2; ++layer) {
    for (int i = 0; i <= kAlong; ++i) {
      for (int j = 0; j <= kAcross; ++j) {
        const double x = x0 + (x1 - x0) * i / kAlong;
        const double y = -width / 2 + width * j / kAcross;
        mesh.vertices.emplace_back(x, y, layer == 0 ? top(i, j) : z0);
      }
    }
  }
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.triangles.push_back({a, b, c});  // a b c d counter-clockwise from outside
    mesh.triangles.push_back({a, c, d});
  };
  for (int i = 0; i < kAlong; ++i) {
    for (int j = 0; j < kAcross; ++j) {
      quad(index(i, j, 0), index(i + 1, j, 0), index(i + 1, j + 1, 0), index(i, j + 1, 0));
      quad(index(i, j, 1), index(i, j + 1, 1), index(i + 1, j + 1, 1), index(i + 1, j, 1));
    }
  }
  for (int i = 0; i < kAlong; ++i) {  // the sides at y = -w/2 (j = 0) and +w/2
    quad(index(i, 0, 1), index(i + 1, 0, 1), index(i + 1, 0, 0), index(i, 0, 0));
    quad(index(i, kAcross, 0), index(i + 1, kAcross, 0), index(i + 1, kAcross, 1),
         index(i, kAcross, 1));
  }
  for (int j = 0; j < kAcross; ++j) {  // the back at x0 (i = 0) and the front at x1
    quad(index(0, j, 0), index(0, j + 1, 0), index(0, j + 1, 1), index(0, j, 1));
    quad(index(kAlong, j, 1), index(kAlong, j + 1, 1), index(kAlong, j + 1, 0),
         index(kAlong, j, 0));
  }
  return mesh;
}

}  // namespace ingress::models

namespace ingress::models {

TriangleMesh ArchMesh(double x_centre, double z_centre, double inner_radius, double thickness,
                      double y0, double y1) {
  // Four rings of kFenderSegments + 1 vertices: inner and outer radius, at y0 and y1.
  TriangleMesh mesh;
  const double radii[2] = {inner_radius, inner_radius + thickness};
  const double ys[2] = {y0, y1};
  auto index = [](int k, int outer, int side) {
    return static_cast<std::uint32_t>((side * 2 + outer) * (kFenderSegments + 1) + k);
  };
  for (int side = 0; side < 2; ++side) {
    for (int outer = 0; outer < 2; ++outer) {
      for (int k = 0; k <= kFenderSegments; ++k) {
        const double a = std::numbers::pi * k / kFenderSegments;
        mesh.vertices.emplace_back(x_centre + radii[outer] * std::cos(a), ys[side],
                                   z_centre + radii[outer] * std::sin(a));
      }
    }
  }
  // Each quad wound so that its normal points along `out`.
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                  const Vector3d& out) {
    const Eigen::Vector3f n =
        (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]);
    if (n.cast<double>().dot(out) < 0) std::swap(b, d);
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  };
  for (int k = 0; k < kFenderSegments; ++k) {
    const double a = std::numbers::pi * (k + 0.5) / kFenderSegments;
    const Vector3d radial(std::cos(a), 0, std::sin(a));
    for (int outer = 0; outer < 2; ++outer) {  // the outer skin faces out, the inner the tyre
      quad(index(k, outer, 0), index(k + 1, outer, 0), index(k + 1, outer, 1), index(k, outer, 1),
           outer ? radial : Vector3d(-radial));
    }
    for (int side = 0; side < 2; ++side) {
      quad(index(k, 0, side), index(k + 1, 0, side), index(k + 1, 1, side), index(k, 1, side),
           side ? Vector3d::UnitY() : Vector3d(-Vector3d::UnitY()));
    }
  }
  for (int k : {0, kFenderSegments}) {  // the two ends, facing down
    quad(index(k, 0, 0), index(k, 1, 0), index(k, 1, 1), index(k, 0, 1), -Vector3d::UnitZ());
  }
  return mesh;
}

}  // namespace ingress::models

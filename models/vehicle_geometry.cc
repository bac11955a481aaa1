#include "models/vehicle_geometry.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/check.h"
#include "models/feature_parts.h"
#include "models/feature_sizes.h"
#include "models/primitive_shapes.h"
#include "models/vehicle_layout.h"

namespace ingress::models {
namespace {

using Eigen::AlignedBox3d;
using Eigen::Vector3d;

// Sizes of parts no spec sheet gives; they only need to look and scan like the real thing.
constexpr double kBodyInset = 0;        // the body reaches the published width: the truth footprint
// The hood sits on the body between its sides; a hood as wide as the body would share its side
// faces, and a shared face has no single part label for the renderer or the laser.
constexpr double kHoodInset = 0.01;
constexpr double kMinShell = 0.05;  // the curved hood's shell, at the least
constexpr double kBedPanelThickness = 0.02;
constexpr double kHubRadius = 0.04;
constexpr double kHubHalfLength = 0.03;
constexpr double kRollBarRadius = 0.025;
constexpr double kRollBarSetback = 0.12;  // behind the seat back's foot
constexpr int kRimSegments = 24;          // capsules approximating the torus of the rim

// The radius to put the rim's polygon corners at so that the capsules' axes lie at `radius` on
// average (the torus the truth states): a chord of half-angle a between corners at R lies at
// R (1 + (cos^2 a / sin a) asinh(tan a)) / 2 from the centre on average, 0.9943 R for 24 chords.
// With the corners on the circle the rim was 0.57 % (2.0 mm on the catalog's 0.35 m wheels)
// smaller in diameter than its truth, a bias every wheel estimate inherited.
double RimCornerRadius(double radius) {
  const double a = std::numbers::pi / kRimSegments;
  const double c = std::cos(a), s = std::sin(a);
  return radius / ((1 + c * c / s * std::asinh(std::tan(a))) / 2);
}

// Box minus box: the pieces of `box` outside `hole`, cut along x, then y, then z.
std::vector<AlignedBox3d> Subtract(const AlignedBox3d& box, const AlignedBox3d& hole) {
  if (box.intersection(hole).isEmpty() || (box.intersection(hole).sizes().array() <= 0).any()) {
    return {box};
  }
  std::vector<AlignedBox3d> pieces;
  AlignedBox3d rest = box;
  for (int axis = 0; axis < 3; ++axis) {
    if (rest.min()[axis] < hole.min()[axis]) {
      AlignedBox3d below = rest;
      below.max()[axis] = hole.min()[axis];
      pieces.push_back(below);
      rest.min()[axis] = hole.min()[axis];
    }
    if (rest.max()[axis] > hole.max()[axis]) {
      AlignedBox3d above = rest;
      above.min()[axis] = hole.max()[axis];
      pieces.push_back(above);
      rest.max()[axis] = hole.max()[axis];
    }
  }
  return pieces;  // `rest` is now inside the hole and dropped
}

class Builder {
 public:
  explicit Builder(const VehicleSpec& spec)
      : s_(spec), l_(ComputeLayout(spec)), wells_(WheelWells(spec)) {}

  VehicleModel Build() {
    AddWheels();
    AddBody();
    AddFloor();
    AddSeat();
    AddDashboard();
    AddHood();
    AddSteering();
    AddPedals();
    AddCargoBed();
    if (s_.roll_bar) AddRollBar();
    AddFeatureParts(s_, l_, parts_);
    return {s_, std::move(parts_)};
  }

 private:
  // The box x in [x0, x1], |y| <= width / 2, z in [z0, z1].
  static AlignedBox3d Span(double x0, double x1, double width, double z0, double z1) {
    return {Vector3d(x0, -width / 2, z0), Vector3d(x1, width / 2, z1)};
  }

  Part& NewPart(PartLabel label, std::string name) {
    parts_.push_back({label, std::move(name), {}});
    return parts_.back();
  }

  // Adds the pieces of `box` outside every wheel well.
  void AddBoxAvoidingWheels(Part& part, const AlignedBox3d& box) {
    std::vector<AlignedBox3d> pieces = {box};
    for (const AlignedBox3d& well : wells_) {
      std::vector<AlignedBox3d> next;
      for (const AlignedBox3d& piece : pieces) {
        for (const AlignedBox3d& cut : Subtract(piece, well)) next.push_back(cut);
      }
      pieces = std::move(next);
    }
    for (const AlignedBox3d& piece : pieces) part.primitives.push_back(BoxShape(piece));
  }

  void AddBoxPart(PartLabel label, std::string name, const AlignedBox3d& box) {
    AddBoxAvoidingWheels(NewPart(label, std::move(name)), box);
  }

  void AddWheels() {
    const char* names[] = {"wheel_front_left", "wheel_front_right", "wheel_rear_left",
                           "wheel_rear_right"};
    int i = 0;
    for (const AlignedBox3d& well : wells_) {
      const Vector3d centre = well.center();
      const Vector3d half(0, s_.tyre_width / 2, 0);
      Part& wheel = NewPart(PartLabel::kWheel, names[i++]);
      wheel.primitives.push_back(
          RodShape(Shape::kCylinder, centre - half, centre + half, s_.tyre_diameter / 2));
    }
  }

  void AddBody() {
    Part& body = NewPart(PartLabel::kBody, "body");
    // The chassis under the floor, bumper to bumper.
    AddBoxAvoidingWheels(body, Span(l_.rear_x, l_.front_x, s_.width - 2 * kBodyInset,
                                    s_.ground_clearance, s_.floor_height - l_.floor_thickness));
    // The seat base, from the floor to the cushion.
    AddBoxAvoidingWheels(
        body, Span(l_.seat_rear_x, l_.seat_front_x, s_.seat_width,
                   s_.floor_height - l_.floor_thickness, s_.seat_height - l_.cushion_thickness));
    // The deck behind the seat, up to the bed floor (or the floor height without a bed).
    const double deck_top =
        s_.bed_length > 0 ? s_.bed_height - kBedPanelThickness : s_.floor_height;
    if (l_.seat_rear_x > l_.rear_x && deck_top > s_.floor_height - l_.floor_thickness) {
      AddBoxAvoidingWheels(body, Span(l_.rear_x, l_.seat_rear_x, s_.width - 2 * kBodyInset,
                                      s_.floor_height - l_.floor_thickness, deck_top));
    }
  }

  // The floor panel from the seat front to the dashboard, on into the footwell under the
  // dashboard's lip; sloped by features.floor_slope about its centre.
  void AddFloor() {
    const double x0 = l_.seat_front_x, x1 = l_.floor_front_x;
    if (s_.features.floor_slope == 0) {
      AddBoxPart(
          PartLabel::kFloor, "floor",
          Span(x0, x1, s_.floor_width, s_.floor_height - l_.floor_thickness, s_.floor_height));
      return;
    }
    NewPart(PartLabel::kFloor, "floor")
        .primitives.push_back(SlopedPanel(x0, x1, 0, s_.floor_width,
                                          l_.FloorTop(s_.floor_height, (x0 + x1) / 2),
                                          l_.floor_thickness, l_.floor_rise));
  }

  // One cushion (a bench) or several side by side with gaps; each rises toward its front edge by
  // features.cushion_rise about its middle (the truth's height).
  void AddSeat() {
    const VehicleFeatures& f = s_.features;
    const int count = std::max(1, static_cast<int>(f.seat_cushions));
    const double gap = count > 1 ? f.seat_gap : 0;
    const double width = (s_.seat_width - (count - 1) * gap) / count;
    Part& cushion = NewPart(PartLabel::kSeatCushion, "seat_cushion");
    for (int i = 0; i < count; ++i) {
      const double y = -s_.seat_width / 2 + width / 2 + i * (width + gap);
      if (f.cushion_rise == 0) {
        AddBoxAvoidingWheels(cushion, Span(l_.seat_rear_x, l_.seat_front_x, width,
                                           s_.seat_height - l_.cushion_thickness, s_.seat_height)
                                          .translate(Vector3d(0, y, 0)));
      } else {
        cushion.primitives.push_back(SlopedPanel(l_.seat_rear_x, l_.seat_front_x, y, width,
                                                 s_.seat_height, l_.cushion_thickness,
                                                 f.cushion_rise / s_.seat_depth));
      }
    }
    // The back rises from the cushion's rear edge, leaning back by seat_back_angle.
    Part& back = NewPart(PartLabel::kSeatBack, "seat_back");
    Primitive p;
    p.shape = Shape::kBox;
    const double height = s_.seat_back_height + l_.cushion_thickness;
    p.pose = Eigen::Translation3d(l_.seat_rear_x, 0, s_.seat_height - l_.cushion_thickness) *
             Eigen::AngleAxisd(-s_.seat_back_angle, Vector3d::UnitY()) *
             Eigen::Translation3d(-kSeatBackThickness / 2, 0, height / 2);
    p.half_size = {kSeatBackThickness / 2, s_.seat_width / 2, height / 2};
    back.primitives.push_back(p);
  }

  // The dashboard from the floor to its top; with a lip, the part under the lip stands back by
  // features.lip_depth (the footwell) and the lip keeps the face the truth gives.
  void AddDashboard() {
    const double lip = s_.features.lip_depth;
    const double bottom = s_.floor_height - l_.floor_thickness;
    if (lip == 0) {
      AddBoxPart(PartLabel::kDashboard, "dashboard",
                 Span(l_.dashboard_rear_x, l_.dashboard_front_x, s_.floor_width, bottom,
                      s_.dashboard_height));
      return;
    }
    Part& dashboard = NewPart(PartLabel::kDashboard, "dashboard");
    const double lip_bottom = s_.dashboard_height - kLipThickness;
    AddBoxAvoidingWheels(dashboard, Span(l_.dashboard_rear_x + lip, l_.dashboard_front_x,
                                         s_.floor_width, bottom, lip_bottom));
    AddBoxAvoidingWheels(dashboard, Span(l_.dashboard_rear_x, l_.dashboard_front_x, s_.floor_width,
                                         lip_bottom, s_.dashboard_height));
  }

  // The hood from the dashboard to the front bumper; a curved hood is a smooth shell (a mesh) over
  // the part of the box that clears the road wheels.
  void AddHood() {
    const double width = s_.width - 2 * (kBodyInset + kHoodInset);
    if (s_.features.curved_hood == 0) {
      AddBoxPart(
          PartLabel::kHood, "hood",
          Span(l_.dashboard_front_x, l_.front_x, width, s_.ground_clearance, s_.hood_height));
      return;
    }
    const double split = std::clamp(s_.tyre_diameter + kWheelWellGap,
                                    s_.ground_clearance + kMinShell, s_.hood_height - kMinShell);
    Part& hood = NewPart(PartLabel::kHood, "hood");
    AddBoxAvoidingWheels(hood,
                         Span(l_.dashboard_front_x, l_.front_x, width, s_.ground_clearance, split));
    Primitive shell;
    shell.shape = Shape::kMesh;
    shell.mesh = std::make_shared<const TriangleMesh>(
        CurvedHoodMesh(l_.dashboard_front_x, l_.front_x, width, split, s_.hood_height));
    hood.primitives.push_back(shell);
  }

  void AddSteering() {
    const Vector3d c = l_.wheel_centre;
    const Vector3d n = l_.wheel_normal;
    const Vector3d u = l_.wheel_forward_axis;
    const Vector3d v = Vector3d::UnitY();
    const double r = s_.steering_wheel_diameter / 2;
    const double tube = s_.steering_wheel_tube_radius;

    // Column: from under the hub along -n until it is halfway into the dashboard.
    const Vector3d down = -n;
    const double reach = (l_.dashboard_rear_x + s_.dashboard_depth / 2 - c.x()) / down.x();
    Part& column = NewPart(PartLabel::kSteeringColumn, "steering_column");
    column.primitives.push_back(RodShape(Shape::kCapsule, c + down * kHubHalfLength,
                                         c + down * reach, s_.steering_column_radius));

    Part& hub = NewPart(PartLabel::kSteeringHub, "steering_hub");
    hub.primitives.push_back(
        RodShape(Shape::kCylinder, c - n * kHubHalfLength, c + n * kHubHalfLength, kHubRadius));

    const double corner = RimCornerRadius(r);
    auto on_rim = [&](double angle) {
      return c + corner * (std::cos(angle) * u + std::sin(angle) * v);
    };
    Part& rim = NewPart(PartLabel::kSteeringRim, "steering_rim");
    for (int i = 0; i < kRimSegments; ++i) {
      const double a0 = 2 * std::numbers::pi * i / kRimSegments;
      const double a1 = 2 * std::numbers::pi * (i + 1) / kRimSegments;
      rim.primitives.push_back(RodShape(Shape::kCapsule, on_rim(a0), on_rim(a1), tube));
    }

    Part& spokes = NewPart(PartLabel::kSteeringSpoke, "steering_spokes");
    for (double angle : SpokeAngles(s_.steering_spokes)) {
      const Vector3d direction = std::cos(angle) * u + std::sin(angle) * v;
      spokes.primitives.push_back(RodShape(Shape::kCapsule, c + direction * kHubRadius,
                                           c + direction * (r - tube), tube * 0.6));
    }
  }

  // The pads stand on the floor (or hang on arms just above it) in front of the driver, moved
  // forward into the footwell and across by the features.
  void AddPedals() {
    const VehicleFeatures& f = s_.features;
    const double x = l_.pedal_x;
    const double floor = l_.StepTop(s_.floor_height, x);
    const double bottom = f.pedal_arms > 0 ? floor + s_.pedal_height / 3 : floor;
    for (int i = 0; i < s_.pedal_count; ++i) {
      const double offset = (i - (s_.pedal_count - 1) / 2.0) * s_.pedal_spacing;
      const double y = l_.driver_y_sign * (s_.steering_wheel_offset - f.pedal_lateral) + offset;
      AddBoxPart(PartLabel::kPedal, "pedal_" + std::to_string(i + 1),
                 AlignedBox3d(Vector3d(x - kPedalThickness / 2, y - s_.pedal_width / 2, bottom),
                              Vector3d(x + kPedalThickness / 2, y + s_.pedal_width / 2,
                                       floor + s_.pedal_height)));
    }
  }

  // The bed behind the seat; with features.bed_overhang its sides stand past the body's, and an
  // open tailgate lies flat behind it, as long as the walls are high.
  void AddCargoBed() {
    if (s_.bed_length <= 0) return;
    const VehicleFeatures& f = s_.features;
    Part& bed = NewPart(PartLabel::kCargoBed, "cargo_bed");
    const double x0 = l_.rear_x, x1 = l_.bed_front_x;
    const double w = f.bed_overhang > 0 ? s_.width / 2 + f.bed_overhang : s_.bed_width / 2;
    const double z0 = s_.bed_height - kBedPanelThickness, z1 = s_.bed_height;
    const double top = s_.bed_height + s_.bed_wall_height, t = kBedPanelThickness;
    AddBoxAvoidingWheels(bed, AlignedBox3d(Vector3d(x0, -w, z0), Vector3d(x1, w, z1)));
    if (s_.bed_wall_height <= 0) return;
    for (const AlignedBox3d& wall : {AlignedBox3d(Vector3d(x1 - t, -w, z1), Vector3d(x1, w, top)),
                                     AlignedBox3d(Vector3d(x0, -w, z1), Vector3d(x1, -w + t, top)),
                                     AlignedBox3d(Vector3d(x0, w - t, z1), Vector3d(x1, w, top))}) {
      AddBoxAvoidingWheels(bed, wall);
    }
    AddBoxAvoidingWheels(
        bed, f.tailgate_open > 0
                 ? AlignedBox3d(Vector3d(x0 - s_.bed_wall_height, -w, z0), Vector3d(x0, w, z1))
                 : AlignedBox3d(Vector3d(x0, -w, z1), Vector3d(x0 + t, w, top)));
  }

  void AddRollBar() {
    Part& bar = NewPart(PartLabel::kRollBar, "roll_bar");
    const double x = l_.seat_rear_x - kSeatBackThickness - kRollBarSetback;
    const double y = s_.seat_width / 2;
    const double top = s_.roll_bar_height - kRollBarRadius;
    const double foot = s_.floor_height;
    bar.primitives.push_back(RodShape(Shape::kCapsule, {x, y, foot}, {x, y, top}, kRollBarRadius));
    bar.primitives.push_back(
        RodShape(Shape::kCapsule, {x, -y, foot}, {x, -y, top}, kRollBarRadius));
    bar.primitives.push_back(RodShape(Shape::kCapsule, {x, -y, top}, {x, y, top}, kRollBarRadius));
  }

  const VehicleSpec& s_;
  const VehicleLayout l_;
  const std::array<AlignedBox3d, 4> wells_;
  std::vector<Part> parts_;
};

}  // namespace

std::vector<double> SpokeAngles(int spokes) {
  constexpr double kQuarter = std::numbers::pi / 2;
  switch (spokes) {
    case 2:
      return {kQuarter, 3 * kQuarter};
    case 3:
      return {kQuarter, 2 * kQuarter, 3 * kQuarter};
    case 4:
      return {kQuarter / 2, 3 * kQuarter / 2, 5 * kQuarter / 2, 7 * kQuarter / 2};
    default:
      return {};
  }
}

Eigen::AlignedBox3d BoundingBox(const Primitive& p) {
  AlignedBox3d box;
  const Eigen::Matrix3d rotation = p.pose.rotation();
  Vector3d local = p.half_size;
  if (p.shape == Shape::kCapsule) local.z() += p.half_size.x();
  if (p.shape == Shape::kSphere) {
    return {p.pose.translation() - local, p.pose.translation() + local};
  }
  if (p.shape == Shape::kMesh) {
    for (const Eigen::Vector3f& v : p.mesh->vertices) box.extend(p.pose * v.cast<double>());
    return box;
  }
  // Boxes, cylinders and capsules: the extent of the local box |x| <= hx, ... after rotation
  // (exact for boxes, a slight overestimate for the round shapes).
  const Vector3d extent = rotation.cwiseAbs() * local;
  return {p.pose.translation() - extent, p.pose.translation() + extent};
}

std::string MeshFileName(const Part& part, int index) {
  return std::string(kMeshDirectory) + "/" + part.name + "_" + std::to_string(index) + ".stl";
}

Status WriteMeshFiles(const VehicleModel& model, const std::string& directory) {
  bool any = false;
  for (const Part& part : model.parts) {
    for (std::size_t i = 0; i < part.primitives.size(); ++i) {
      if (part.primitives[i].shape != Shape::kMesh) continue;
      if (!any) {
        std::error_code ec;
        const std::filesystem::path folder = std::filesystem::path(directory) / kMeshDirectory;
        std::filesystem::create_directories(folder, ec);
        if (ec) return Error{folder.string(), "cannot create the folder: " + ec.message()};
        any = true;
      }
      const std::string path =
          (std::filesystem::path(directory) / MeshFileName(part, static_cast<int>(i))).string();
      INGRESS_RETURN_IF_ERROR(WriteStlFile(path, *part.primitives[i].mesh));
    }
  }
  return OkStatus();
}

VehicleModel BuildVehicle(const VehicleSpec& spec) {
  INGRESS_CHECK(CheckGeometry(spec).ok(), "BuildVehicle needs a spec that passes CheckGeometry");
  return Builder(spec).Build();
}

Eigen::AlignedBox3d BoundingBox(const Part& part) {
  AlignedBox3d box;
  for (const Primitive& p : part.primitives) box.extend(BoundingBox(p));
  return box;
}

Eigen::AlignedBox3d BoundingBox(const VehicleModel& model) {
  AlignedBox3d box;
  for (const Part& part : model.parts) box.extend(BoundingBox(part));
  return box;
}

}  // namespace ingress::models

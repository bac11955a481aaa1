#include "models/vehicle_features.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/check.h"
#include "models/feature_sizes.h"
#include "models/vehicle_layout.h"
#include "models/vehicle_spec.h"

namespace ingress::models {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

struct OptionField {
  FeatureOption option;
  double VehicleFeatures::*member;
};

// The ranges are the (31) and what the catalog's class of vehicles has: floors up to
// 6 deg, cushions rising up to 6 cm, pads up to 15 cm under the lip and 0.45 m off the wheel.
const std::vector<OptionField>& Fields() {
  static const std::vector<OptionField> kFields = {
      {{"cage", "flag", 0, 1, "A-pillars beside the dashboard, B-pillars behind the seat, rails"},
       &VehicleFeatures::cage},
      {{"cage_height", "length", 1.3, 2.4, "the cage's rails above the ground"},
       &VehicleFeatures::cage_height},
      {{"roof", "flag", 0, 1, "a roof panel on the cage"}, &VehicleFeatures::roof},
      {{"grab_bar", "flag", 0, 1, "a bar above the dashboard in front of the passenger"},
       &VehicleFeatures::grab_bar},
      {{"lip_depth", "length", 0, 0.2, "the footwell's recess under the dashboard's lip"},
       &VehicleFeatures::lip_depth},
      {{"column_shroud", "flag", 0, 1, "a cover round the column at the dashboard"},
       &VehicleFeatures::column_shroud},
      {{"hump_radius", "length", 0, 0.25, "a round instrument hump on the dashboard's top"},
       &VehicleFeatures::hump_radius},
      {{"gauges", "count", 0, 3, "round gauges on the dashboard's face behind the wheel"},
       &VehicleFeatures::gauges},
      {{"console", "flag", 0, 1, "a centre console on the floor"}, &VehicleFeatures::console},
      {{"floor_slope", "angle", -6 * kRadiansPerDegree, 6 * kRadiansPerDegree,
        "the floor rising toward the rear (> 0)"},
       &VehicleFeatures::floor_slope},
      {{"kick_panel", "length", 0.03, 0.2,
        "a toe board's run from the floor up to the footwell's wall"},
       &VehicleFeatures::kick_panel},
      {{"floor_mat", "length", 0.005, 0.025, "a rubber liner's thickness on the floor"},
       &VehicleFeatures::floor_mat},
      {{"seat_cushions", "count", 0, 3, "1 a bench, 2 buckets, 3 cushions"},
       &VehicleFeatures::seat_cushions},
      {{"seat_gap", "length", 0, 0.3, "between cushions"}, &VehicleFeatures::seat_gap},
      {{"cushion_rise", "length", 0, 0.06, "the cushion's front edge above its rear"},
       &VehicleFeatures::cushion_rise},
      {{"headrests", "flag", 0, 1, "one on the seat back over each cushion"},
       &VehicleFeatures::headrests},
      {{"pedal_forward", "length", 0, 0.2, "the pads ahead of the spec's place"},
       &VehicleFeatures::pedal_forward},
      {{"pedal_lateral", "length", -0.45, 0.45, "the pedals toward the centre line (> 0)"},
       &VehicleFeatures::pedal_lateral},
      {{"pedal_arms", "flag", 0, 1, "pads hanging on arms from under the dashboard"},
       &VehicleFeatures::pedal_arms},
      {{"curved_hood", "flag", 0, 1, "a smooth hood as a triangle mesh"},
       &VehicleFeatures::curved_hood},
      {{"fenders", "flag", 0, 1, "curved arches over the road wheels, triangle meshes"},
       &VehicleFeatures::fenders},
      {{"doors", "flag", 0, 1, "half doors closing the cab's sides"}, &VehicleFeatures::doors},
      {{"side_nets", "flag", 0, 1, "nets between the cage's pillars"}, &VehicleFeatures::side_nets},
      {{"brush_guard", "flag", 0, 1, "a tube frame ahead of the front bumper"},
       &VehicleFeatures::brush_guard},
      {{"bed_overhang", "length", 0, kMaxBedOverhang, "the bed's sides past the body's, each side"},
       &VehicleFeatures::bed_overhang},
      {{"tailgate_open", "flag", 0, 1, "the bed's rear wall folded down behind it"},
       &VehicleFeatures::tailgate_open},
      {{"bag_on_seat", "flag", 0, 1, "a bag on the passenger's cushion"},
       &VehicleFeatures::bag_on_seat},
      {{"bottle", "flag", 0, 1, "a bottle in a holder on the dashboard's face"},
       &VehicleFeatures::bottle},
      {{"jacket", "flag", 0, 1, "a jacket on the passenger's floor"}, &VehicleFeatures::jacket},
  };
  return kFields;
}

const OptionField* FindField(const std::string& key) {
  for (const OptionField& field : Fields()) {
    if (field.option.key == key) return &field;
  }
  return nullptr;
}

std::string Centimetres(double metres) {
  std::ostringstream out;
  out.precision(3);
  out << metres * 100 << " cm";
  return out.str();
}

Error FeatureError(const std::string& key, const std::string& what) {
  return {"features." + key, what};
}

}  // namespace

const std::vector<FeatureOption>& FeatureOptions() {
  static const std::vector<FeatureOption> kOptions = [] {
    std::vector<FeatureOption> options;
    for (const OptionField& field : Fields()) options.push_back(field.option);
    return options;
  }();
  return kOptions;
}

const FeatureOption* FindFeatureOption(const std::string& key) {
  const OptionField* field = FindField(key);
  return field ? &field->option : nullptr;
}

double FeatureValue(const VehicleFeatures& features, const std::string& key) {
  const OptionField* field = FindField(key);
  INGRESS_CHECK(field != nullptr, "FeatureValue of an unknown option");
  return features.*(field->member);
}

void SetFeatureValue(VehicleFeatures& features, const std::string& key, double value) {
  const OptionField* field = FindField(key);
  INGRESS_CHECK(field != nullptr, "SetFeatureValue of an unknown option");
  features.*(field->member) = value;
}

bool AnyFeature(const VehicleFeatures& features) { return !(features == VehicleFeatures{}); }

FeatureReach FootprintReach(const VehicleSpec& spec) {
  const VehicleFeatures& f = spec.features;
  FeatureReach reach;
  if (f.brush_guard > 0) reach.front = kGuardReach + kGuardRadius;
  if (f.tailgate_open > 0 && spec.bed_length > 0) reach.rear = spec.bed_wall_height;  // folded
  if (spec.bed_length > 0) reach.width = 2 * f.bed_overhang;
  return reach;
}

FeatureReach MaxFeatureReach(const VehicleSpec& spec) {
  VehicleSpec largest = spec;
  largest.features.brush_guard = largest.features.tailgate_open = 1;
  largest.features.bed_overhang = kMaxBedOverhang;
  return FootprintReach(largest);
}

void DropOrphanFeatures(VehicleSpec& spec) {
  VehicleFeatures& f = spec.features;
  if (f.cage == 0) f.roof = f.cage_height = f.side_nets = 0;
  if (f.doors > 0) f.side_nets = 0;
  if (f.seat_cushions < 2) f.seat_gap = 0;
  if (spec.bed_length <= 0) f.bed_overhang = 0;
  if (spec.bed_length <= 0 || spec.bed_wall_height <= 0) f.tailgate_open = 0;
}

Status CheckFeatures(const VehicleSpec& s) {
  const VehicleFeatures& f = s.features;
  for (const OptionField& field : Fields()) {
    const FeatureOption& o = field.option;
    const double value = f.*(field.member);
    if (!std::isfinite(value) || (value != 0 && (value < o.min || value > o.max))) {
      std::ostringstream what;
      what << value << " is outside [" << o.min << ", " << o.max << "] (0 is off)";
      return FeatureError(o.key, what.str());
    }
    if ((o.kind == "flag" || o.kind == "count") && value != std::round(value)) {
      return FeatureError(o.key, "must be a whole number");
    }
  }
  const VehicleLayout l = ComputeLayout(s);
  const double seat_back_top = s.seat_height + s.seat_back_height;
  if (f.cage > 0) {
    const double needed = std::max(seat_back_top, l.wheel_max_z) + kCageClearance;
    if (f.cage_height < needed) {
      return FeatureError("cage_height", "the cage's rails (" + Centimetres(f.cage_height) +
                                             ") must clear the seat back and the wheel by " +
                                             Centimetres(kCageClearance) + " (" +
                                             Centimetres(needed) + ")");
    }
  } else if (f.roof > 0) {
    return FeatureError("roof", "a roof needs the cage to stand on");
  } else if (f.side_nets > 0) {
    return FeatureError("side_nets", "side nets need the cage's pillars to hang on");
  }
  if (f.side_nets > 0 && f.doors > 0) {
    return FeatureError("side_nets", "a cab has doors or side nets, not both");
  }
  if (f.tailgate_open > 0 && (s.bed_length <= 0 || s.bed_wall_height <= 0)) {
    return FeatureError("tailgate_open", "the vehicle has no bed with walls");
  }
  const double pad_x = l.pedal_x, pad_front = pad_x + kPedalThickness / 2;
  if (f.pedal_forward > 0 && pad_front > l.floor_front_x) {
    return FeatureError("pedal_forward",
                        "the pads (" + Centimetres(f.pedal_forward) +
                            " forward) reach into the dashboard: the footwell is " +
                            Centimetres(f.lip_depth) + " deep and the pads " +
                            Centimetres(s.pedal_setback) + " behind its face");
  }
  if (f.lip_depth > 0 &&
      s.dashboard_height - kLipThickness < s.floor_height + s.pedal_height + kLipClearance) {
    return FeatureError("lip_depth", "the dashboard (" + Centimetres(s.dashboard_height) +
                                         ") is too low for a lip over the pedals");
  }
  // A kick panel rises in front of the pads and under the lip.
  if (f.kick_panel > 0 && pad_front + kToeClearance > l.toe_x) {
    return FeatureError("kick_panel",
                        "the kick panel (" + Centimetres(f.kick_panel) + ") runs under the pads, " +
                            Centimetres(l.floor_front_x - pad_front) + " from the footwell's wall");
  }
  const double wall_below =
      f.lip_depth > 0 ? s.dashboard_height - kLipThickness : s.dashboard_height;
  if (f.kick_panel > 0 && l.FloorTop(s.floor_height, l.floor_front_x) + f.kick_panel > wall_below) {
    return FeatureError("kick_panel", "the kick panel rises over the dashboard");
  }
  // The pedals' group across, after pedal_lateral, stays on the floor and clear of a console.
  const double centre = s.steering_wheel_offset - f.pedal_lateral;  // toward the driver's side
  const double half_group = (s.pedal_count - 1) * s.pedal_spacing / 2 + s.pedal_width / 2;
  if (std::abs(centre) + half_group > s.floor_width / 2) {
    return FeatureError("pedal_lateral", "the pedals (" + Centimetres(f.pedal_lateral) +
                                             " toward the centre) do not fit on the floor");
  }
  // No pad's centre in a front wheel's well, where the builder cuts the body (and a pad) away: a
  // drawn pedal count or a move can put the outer pad there. A corner cut off is what some
  // catalog vehicles have (the Ranger EV's brake).
  const Eigen::AlignedBox3d front_well = WheelWells(s)[0];  // the +y one; the -y one mirrors it
  const double well_back = front_well.min().x(), well_inner = front_well.min().y();
  const double outer_pad = std::abs(centre) + (s.pedal_count - 1) * s.pedal_spacing / 2;
  if (pad_x > well_back && outer_pad > well_inner) {
    return FeatureError(f.pedal_forward != 0 ? "pedal_forward" : "pedal_lateral",
                        "the pedals reach into the front wheel's well");
  }
  if (f.console > 0 && std::abs(centre) - half_group < kConsoleWidth / 2) {
    return FeatureError("console", "the console stands where the pedals are");
  }
  if (f.seat_cushions >= 2) {
    const double cushion = (s.seat_width - (f.seat_cushions - 1) * f.seat_gap) / f.seat_cushions;
    if (cushion < kMinCushionWidth) {
      return FeatureError("seat_gap", "the cushions would be " + Centimetres(cushion) +
                                          " wide, under " + Centimetres(kMinCushionWidth));
    }
  }
  if (f.cushion_rise >= l.cushion_thickness) {
    return FeatureError("cushion_rise", "the rise must be less than the cushion's thickness");
  }
  if (2 * f.hump_radius > s.dashboard_depth + s.hood_length) {
    return FeatureError("hump_radius", "the hump is deeper than the dashboard and hood");
  }
  if (f.bed_overhang > 0 && s.bed_length <= 0) {
    return FeatureError("bed_overhang", "the vehicle has no cargo bed");
  }
  if (f.floor_slope != 0 &&
      s.floor_height - std::abs(std::tan(f.floor_slope)) * (s.floor_length / 2 + f.lip_depth) -
              l.floor_thickness <=
          s.ground_clearance) {
    return FeatureError("floor_slope", "the sloped floor's low end goes through the chassis");
  }
  return OkStatus();
}

}  // namespace ingress::models

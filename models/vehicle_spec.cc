#include "models/vehicle_spec.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <variant>

#include "core/check.h"
#include "models/vehicle_layout.h"

namespace ingress::models {
namespace {

enum class Kind { kLength, kAngle, kCount };

struct FigureField {
  std::string_view key;
  Kind kind;
  std::variant<double VehicleSpec::*, int VehicleSpec::*> member;
  double min;  // SI (radians for angles); the ranges only catch typos and wrong units, the real
  double max;  // constraints between figures are in CheckGeometry
};

constexpr double kDeg = std::numbers::pi / 180.0;

const std::array kFigures = {
    FigureField{"length", Kind::kLength, &VehicleSpec::length, 1.5, 6.0},
    FigureField{"width", Kind::kLength, &VehicleSpec::width, 0.8, 2.5},
    FigureField{"height", Kind::kLength, &VehicleSpec::height, 0.6, 2.5},
    FigureField{"wheelbase", Kind::kLength, &VehicleSpec::wheelbase, 1.0, 4.0},
    FigureField{"track", Kind::kLength, &VehicleSpec::track, 0.6, 2.2},
    FigureField{"tyre_diameter", Kind::kLength, &VehicleSpec::tyre_diameter, 0.25, 1.0},
    FigureField{"tyre_width", Kind::kLength, &VehicleSpec::tyre_width, 0.1, 0.4},
    FigureField{"ground_clearance", Kind::kLength, &VehicleSpec::ground_clearance, 0.05, 0.5},
    FigureField{"floor_height", Kind::kLength, &VehicleSpec::floor_height, 0.1, 0.6},
    FigureField{"floor_length", Kind::kLength, &VehicleSpec::floor_length, 0.2, 1.5},
    FigureField{"floor_width", Kind::kLength, &VehicleSpec::floor_width, 0.4, 2.2},
    FigureField{"seat_height", Kind::kLength, &VehicleSpec::seat_height, 0.2, 1.2},
    FigureField{"seat_depth", Kind::kLength, &VehicleSpec::seat_depth, 0.25, 0.8},
    FigureField{"seat_width", Kind::kLength, &VehicleSpec::seat_width, 0.5, 2.0},
    FigureField{"seat_back_height", Kind::kLength, &VehicleSpec::seat_back_height, 0.2, 1.0},
    FigureField{"seat_back_angle", Kind::kAngle, &VehicleSpec::seat_back_angle, 0.0, 40 * kDeg},
    FigureField{"dashboard_height", Kind::kLength, &VehicleSpec::dashboard_height, 0.4, 1.5},
    FigureField{"dashboard_depth", Kind::kLength, &VehicleSpec::dashboard_depth, 0.1, 0.8},
    FigureField{"hood_length", Kind::kLength, &VehicleSpec::hood_length, 0.1, 1.5},
    FigureField{"hood_height", Kind::kLength, &VehicleSpec::hood_height, 0.3, 1.5},
    FigureField{"steering_wheel_diameter", Kind::kLength, &VehicleSpec::steering_wheel_diameter,
                0.25, 0.5},
    FigureField{"steering_wheel_tilt", Kind::kAngle, &VehicleSpec::steering_wheel_tilt, 10 * kDeg,
                80 * kDeg},
    FigureField{"steering_wheel_tube_radius", Kind::kLength,
                &VehicleSpec::steering_wheel_tube_radius, 0.008, 0.03},
    FigureField{"steering_spokes", Kind::kCount, &VehicleSpec::steering_spokes, 2, 4},
    FigureField{"steering_wheel_height", Kind::kLength, &VehicleSpec::steering_wheel_height, 0.5,
                1.6},
    FigureField{"steering_wheel_setback", Kind::kLength, &VehicleSpec::steering_wheel_setback, 0.05,
                0.6},
    FigureField{"steering_wheel_offset", Kind::kLength, &VehicleSpec::steering_wheel_offset, 0.1,
                0.6},
    FigureField{"steering_column_radius", Kind::kLength, &VehicleSpec::steering_column_radius, 0.01,
                0.05},
    FigureField{"pedal_count", Kind::kCount, &VehicleSpec::pedal_count, 1, 3},
    FigureField{"pedal_width", Kind::kLength, &VehicleSpec::pedal_width, 0.04, 0.15},
    FigureField{"pedal_height", Kind::kLength, &VehicleSpec::pedal_height, 0.05, 0.3},
    FigureField{"pedal_setback", Kind::kLength, &VehicleSpec::pedal_setback, 0.02, 0.4},
    FigureField{"pedal_spacing", Kind::kLength, &VehicleSpec::pedal_spacing, 0.08, 0.3},
    FigureField{"bed_length", Kind::kLength, &VehicleSpec::bed_length, 0.0, 2.0},
    FigureField{"bed_width", Kind::kLength, &VehicleSpec::bed_width, 0.0, 2.0},
    FigureField{"bed_height", Kind::kLength, &VehicleSpec::bed_height, 0.3, 1.2},
    FigureField{"bed_wall_height", Kind::kLength, &VehicleSpec::bed_wall_height, 0.0, 0.6},
    FigureField{"roll_bar_height", Kind::kLength, &VehicleSpec::roll_bar_height, 0.8, 2.5},
};

const FigureField* FindFigure(std::string_view key) {
  for (const FigureField& field : kFigures) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

std::string_view KindName(Kind kind) {
  switch (kind) {
    case Kind::kLength:
      return "length";
    case Kind::kAngle:
      return "angle";
    case Kind::kCount:
      return "count";
  }
  return "";
}

// Metres (or radians) per unit; the units a catalog file may use for each kind of figure.
struct UnitInfo {
  std::string_view name;
  Kind kind;
  double to_si;
};
constexpr std::array kUnits = {
    UnitInfo{"m", Kind::kLength, 1.0},     UnitInfo{"mm", Kind::kLength, 0.001},
    UnitInfo{"in", Kind::kLength, 0.0254}, UnitInfo{"ft", Kind::kLength, 0.3048},
    UnitInfo{"deg", Kind::kAngle, kDeg},   UnitInfo{"count", Kind::kCount, 1.0},
};

std::string UnitsOf(Kind kind) {
  std::string names;
  for (const UnitInfo& unit : kUnits) {
    if (unit.kind != kind) continue;
    if (!names.empty()) names += ", ";
    names += unit.name;
  }
  return names;
}

std::string At(const std::string& path, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? path : path + ":" + std::to_string(mark.line + 1);
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

bool ScalarToDouble(const YAML::Node& node, double& out) {
  if (!node.IsScalar()) return false;
  std::istringstream in(node.Scalar());
  in >> out;
  return !in.fail() && in.eof() && std::isfinite(out);
}

Status ReadFigure(const std::string& path, const std::string& key, const YAML::Node& node,
                  CatalogEntry& entry) {
  const std::string where = At(path, node);
  const FigureField* field = FindFigure(key);
  if (field == nullptr) return Error{where, "unknown figure 'figures." + key + "'"};
  const std::string name = "figures." + key;
  if (!node.IsMap()) {
    return Error{where, name + " must be a mapping {value, unit, source or estimated}"};
  }
  for (const auto& member : node) {
    const std::string member_key = member.first.Scalar();
    if (member_key != "value" && member_key != "unit" && member_key != "source" &&
        member_key != "estimated") {
      return Error{At(path, member.first), name + ": unknown key '" + member_key + "'"};
    }
  }
  double value = 0;
  if (!node["value"]) return Error{where, name + ": no value"};
  if (!ScalarToDouble(node["value"], value)) {
    return Error{At(path, node["value"]),
                 name + ": value '" + node["value"].Scalar() + "' is not a finite number"};
  }
  if (!node["unit"] || !node["unit"].IsScalar()) return Error{where, name + ": no unit"};
  const std::string unit_name = node["unit"].Scalar();
  const UnitInfo* unit = nullptr;
  for (const UnitInfo& candidate : kUnits) {
    if (candidate.name == unit_name) unit = &candidate;
  }
  if (unit == nullptr || unit->kind != field->kind) {
    return Error{At(path, node["unit"]), name + ": unit '" + unit_name + "' is not a " +
                                             std::string(KindName(field->kind)) + " unit (" +
                                             UnitsOf(field->kind) + ")"};
  }
  const bool has_source = static_cast<bool>(node["source"]);
  const bool has_estimate = static_cast<bool>(node["estimated"]);
  if (has_source == has_estimate) {
    return Error{where, name +
                            ": needs exactly one of 'source' (a published figure) or "
                            "'estimated' (the basis of an estimate)"};
  }
  const YAML::Node& note = has_source ? node["source"] : node["estimated"];
  if (!note.IsScalar() || note.Scalar().empty()) {
    return Error{At(path, note), name + ": the " + (has_source ? "source" : "estimate basis") +
                                     " must be a non-empty text"};
  }
  const double si = value * unit->to_si;
  if (field->kind == Kind::kCount && si != std::floor(si)) {
    return Error{where, name + ": " + Number(value) + " is not a whole number"};
  }
  if (si < field->min || si > field->max) {
    const double scale = unit->to_si;
    return Error{where, name + " = " + Number(value) + " " + unit_name + " is outside [" +
                            Number(field->min / scale) + ", " + Number(field->max / scale) + "] " +
                            unit_name + " (wrong unit?)"};
  }
  SetFigureValue(entry.spec, key, si);
  entry.provenance[key] = {has_estimate, note.Scalar()};
  return OkStatus();
}

Status Fail(const char* field, const std::string& what) { return Error{field, what}; }

std::string Cm(double metres) { return Number(metres) + " m"; }

}  // namespace

std::vector<FigureInfo> ListFigures() {
  std::vector<FigureInfo> figures;
  for (const FigureField& field : kFigures) {
    figures.push_back(
        {std::string(field.key), std::string(KindName(field.kind)), field.min, field.max});
  }
  return figures;
}

double FigureValue(const VehicleSpec& spec, const std::string& key) {
  const FigureField* field = FindFigure(key);
  INGRESS_CHECK(field != nullptr, "unknown figure key");
  if (auto* member = std::get_if<double VehicleSpec::*>(&field->member)) return spec.**member;
  return spec.*std::get<int VehicleSpec::*>(field->member);
}

void SetFigureValue(VehicleSpec& spec, const std::string& key, double value) {
  const FigureField* field = FindFigure(key);
  INGRESS_CHECK(field != nullptr, "unknown figure key");
  if (auto* member = std::get_if<double VehicleSpec::*>(&field->member)) {
    spec.** member = value;
  } else {
    spec.*std::get<int VehicleSpec::*>(field->member) = static_cast<int>(std::lround(value));
  }
}

Result<CatalogEntry> LoadVehicleFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the vehicle file"};
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    return Error{e.mark.is_null() ? path : path + ":" + std::to_string(e.mark.line + 1),
                 "not valid YAML: " + e.msg};
  }
  if (!root.IsMap()) return Error{path, "a vehicle file must be a YAML mapping"};

  CatalogEntry entry;
  entry.path = path;
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    const YAML::Node& value = item.second;
    if (key == "name" || key == "display_name") {
      if (!value.IsScalar() || value.Scalar().empty()) {
        return Error{At(path, value), key + " must be a non-empty text"};
      }
      (key == "name" ? entry.spec.name : entry.spec.display_name) = value.Scalar();
    } else if (key == "drive") {
      if (value.Scalar() != "left" && value.Scalar() != "right") {
        return Error{At(path, value),
                     "drive must be 'left' or 'right', got '" + value.Scalar() + "'"};
      }
      entry.spec.drive = value.Scalar() == "left" ? DriveSide::kLeft : DriveSide::kRight;
    } else if (key == "roll_bar") {
      if (value.Scalar() != "true" && value.Scalar() != "false") {
        return Error{At(path, value), "roll_bar must be true or false"};
      }
      entry.spec.roll_bar = value.Scalar() == "true";
    } else if (key == "figures") {
      if (!value.IsMap()) return Error{At(path, value), "figures must be a mapping"};
      for (const auto& figure : value) {
        const std::string figure_key = figure.first.Scalar();
        if (entry.provenance.count(figure_key) > 0) {
          return Error{At(path, figure.first), "figures." + figure_key + " appears twice"};
        }
        INGRESS_RETURN_IF_ERROR(ReadFigure(path, figure_key, figure.second, entry));
      }
    } else {
      return Error{At(path, item.first), "unknown key '" + key + "'"};
    }
  }
  if (entry.spec.name.empty()) return Error{path, "no name"};
  if (entry.spec.display_name.empty()) return Error{path, "no display_name"};
  for (const FigureField& field : kFigures) {
    if (entry.provenance.count(std::string(field.key)) == 0) {
      return Error{path, "missing figure 'figures." + std::string(field.key) + "'"};
    }
  }
  if (Status geometry = CheckGeometry(entry.spec); !geometry.ok()) {
    return Error{path, "figures." + geometry.error().where + ": " + geometry.error().what};
  }
  return entry;
}

Status CheckGeometry(const VehicleSpec& s) {
  for (const FigureField& field : kFigures) {
    const double value = FigureValue(s, std::string(field.key));
    if (!std::isfinite(value) || value < field.min || value > field.max) {
      return Error{std::string(field.key), Number(value) + " is outside [" + Number(field.min) +
                                               ", " + Number(field.max) + "]"};
    }
  }
  const VehicleLayout l = ComputeLayout(s);
  const double tyre_radius = s.tyre_diameter / 2;
  const double wheel_radius = s.steering_wheel_diameter / 2;
  if (s.wheelbase + s.tyre_diameter > s.length) {
    return Fail("wheelbase", "wheelbase + tyre diameter (" + Cm(s.wheelbase + s.tyre_diameter) +
                                 ") is longer than the vehicle (" + Cm(s.length) + ")");
  }
  if (s.track + s.tyre_width > s.width + 1e-9) {
    return Fail("track", "track + tyre width (" + Cm(s.track + s.tyre_width) +
                             ") is wider than the vehicle (" + Cm(s.width) + ")");
  }
  if (s.ground_clearance >= tyre_radius) {
    return Fail("ground_clearance", "the chassis is above the axles (clearance " +
                                        Cm(s.ground_clearance) + ", tyre radius " +
                                        Cm(tyre_radius) + ")");
  }
  if (s.floor_height - l.floor_thickness <= s.ground_clearance) {
    return Fail("floor_height", "the floor panel (" + Cm(s.floor_height) +
                                    ") does not clear the chassis underside (" +
                                    Cm(s.ground_clearance) + ")");
  }
  if (l.seat_rear_x < l.bed_front_x) {
    return Fail("bed_length", "hood, dashboard, floor, seat and bed (" +
                                  Cm(s.hood_length + s.dashboard_depth + s.floor_length +
                                     s.seat_depth + s.bed_length) +
                                  ") do not fit in the length (" + Cm(s.length) + ")");
  }
  if (s.floor_width > s.width || s.seat_width > s.width || s.bed_width > s.width) {
    return Fail("floor_width", "the floor, seat or bed is wider than the vehicle");
  }
  if (s.seat_height - l.cushion_thickness <= s.floor_height) {
    return Fail("seat_height", "the seat cushion (top " + Cm(s.seat_height) +
                                   ") is not above the floor (" + Cm(s.floor_height) + ")");
  }
  if (s.dashboard_height <= s.floor_height + s.pedal_height) {
    return Fail("dashboard_height", "the dashboard is not above the floor and pedals");
  }
  if (s.hood_height <= s.ground_clearance || s.hood_height > s.dashboard_height + 0.3) {
    return Fail("hood_height",
                "the hood top must be above the chassis and not far above the "
                "dashboard");
  }
  if (l.wheel_max_x >= l.dashboard_rear_x) {
    return Fail("steering_wheel_setback",
                "the steering wheel reaches into the dashboard (rim front at x = " +
                    Cm(l.wheel_max_x) + ", dashboard face at x = " + Cm(l.dashboard_rear_x) + ")");
  }
  if (l.wheel_min_x <= l.seat_front_x) {
    return Fail("steering_wheel_setback", "the steering wheel reaches over the seat");
  }
  if (l.wheel_min_z <= s.seat_height) {
    return Fail("steering_wheel_height", "the steering wheel's lowest point (" + Cm(l.wheel_min_z) +
                                             ") is not above the seat (" + Cm(s.seat_height) + ")");
  }
  if (s.steering_wheel_offset + wheel_radius + s.steering_wheel_tube_radius > s.width / 2) {
    return Fail("steering_wheel_offset", "the steering wheel sticks out of the vehicle's side");
  }
  if (s.steering_wheel_offset > s.seat_width / 2) {
    return Fail("steering_wheel_offset", "the steering wheel is not in front of the seat");
  }
  const double pedal_outer =
      s.steering_wheel_offset + (s.pedal_count - 1) * s.pedal_spacing / 2 + s.pedal_width / 2;
  if (pedal_outer > s.floor_width / 2) {
    return Fail("pedal_spacing", "the pedals do not fit on the floor");
  }
  if (s.pedal_setback >= s.floor_length) {
    return Fail("pedal_setback", "the pedals are behind the floor");
  }
  const double seat_back_top = s.seat_height + s.seat_back_height;
  const double tallest = std::max({l.wheel_max_z, seat_back_top, s.dashboard_height, s.hood_height,
                                   s.bed_height + s.bed_wall_height});
  if (tallest > s.height + 0.02) {
    return Fail("height", "a part reaches " + Cm(tallest) + ", above the vehicle's height (" +
                              Cm(s.height) + ")");
  }
  if (s.bed_length > 0 && s.bed_height <= s.ground_clearance) {
    return Fail("bed_height", "the cargo bed floor is below the chassis");
  }
  if (s.roll_bar && s.roll_bar_height <= seat_back_top) {
    return Fail("roll_bar_height", "the roll bar is not above the seat back");
  }
  return CheckFeatures(s);
}

}  // namespace ingress::models

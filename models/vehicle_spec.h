// VehicleSpec: every dimension the parametric vehicle builder needs, with where each figure came
// from. One catalog file per vehicle (models/catalog/NAME.yaml) holds one spec.
//
// Vehicle frame (DESIGN.md, Frames): origin on the ground under the centre of the footprint, +x to
// the hood, +y to the vehicle's left, +z up. Along x the interior is laid out front to back as
// hood, dashboard, floor, seat, cargo bed; the spec gives their lengths and the builder stacks them
// from the front bumper (x = length / 2) backwards. Metres and radians inside; catalog files may
// write m, mm, in, ft and deg, converted when read.
#ifndef INGRESS_MODELS_VEHICLE_SPEC_H_
#define INGRESS_MODELS_VEHICLE_SPEC_H_

#include <map>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/vehicle_features.h"

namespace ingress::models {

enum class DriveSide { kLeft, kRight };  // left-hand drive has its steering wheel at +y

struct VehicleSpec {
  std::string name;          // file stem, e.g. "golf_cart"
  std::string display_name;  // e.g. "Two-seat golf cart (Club Car Tempo class)"
  DriveSide drive = DriveSide::kLeft;
  bool roll_bar = false;

  // Overall.
  double length = 0;     // bumper to bumper
  double width = 0;      // widest point
  double height = 0;     // top of the highest part, roll bar excluded
  double wheelbase = 0;  // front to rear axle
  double track = 0;      // left to right tyre centre
  double tyre_diameter = 0;
  double tyre_width = 0;
  double ground_clearance = 0;  // underside of the chassis
  // Floor: the step-in panel between the seat front and the dashboard.
  double floor_height = 0;  // top surface above the ground
  double floor_length = 0;  // along x, dashboard to seat front
  double floor_width = 0;   // across the interior
  // Seat (a bench).
  double seat_height = 0;  // top of the cushion above the ground
  double seat_depth = 0;   // cushion along x
  double seat_width = 0;
  double seat_back_height = 0;  // above the cushion
  double seat_back_angle = 0;   // rad, leaning back from vertical
  // Dashboard and hood.
  double dashboard_height = 0;  // top above the ground
  double dashboard_depth = 0;   // along x
  double hood_length = 0;       // along x, front bumper to the dashboard
  double hood_height = 0;       // top above the ground
  // Steering.
  double steering_wheel_diameter = 0;     // rim centreline
  double steering_wheel_tilt = 0;         // rad, wheel plane from the ground plane (paper IV-B)
  double steering_wheel_tube_radius = 0;  // rim cross-section
  int steering_spokes = 0;
  double steering_wheel_height = 0;   // centre above the ground
  double steering_wheel_setback = 0;  // centre behind the dashboard's rear face, along -x
  double steering_wheel_offset = 0;   // centre from the centreline, toward the driver side
  double steering_column_radius = 0;
  // Pedals, on the driver side in front of the driver, standing on the floor.
  int pedal_count = 0;
  double pedal_width = 0;
  double pedal_height = 0;   // top above the floor
  double pedal_setback = 0;  // behind the dashboard's rear face
  double pedal_spacing = 0;  // centre to centre, across
  // Cargo bed behind the seat (length 0: none).
  double bed_length = 0;
  double bed_width = 0;
  double bed_height = 0;  // bed floor above the ground
  double bed_wall_height = 0;
  // Roll bar, when roll_bar is true.
  double roll_bar_height = 0;  // top above the ground
  // What real vehicles add to the template (all off in the catalog; a scenario draws them).
  VehicleFeatures features;
};

// Where one figure came from: a published source, or an estimate and what it was based on.
struct Provenance {
  bool estimated = false;
  std::string note;  // the source, or the basis of the estimate
};

struct CatalogEntry {
  VehicleSpec spec;
  std::map<std::string, Provenance> provenance;  // by figure key, e.g. "wheelbase"
  std::string path;                              // the file it was read from
};

// One numeric figure of a spec as the catalog file names it.
struct FigureInfo {
  std::string key;   // "wheelbase"
  std::string kind;  // "length", "angle" or "count"
  double min;        // valid range, SI units (radians for angles)
  double max;
};
std::vector<FigureInfo> ListFigures();

// Reads a catalog file and checks it: every figure present exactly once with a known unit of the
// right kind, a value in range and a source or an estimate; then the geometry (CheckGeometry).
// Errors name the file, the line and the field.
Result<CatalogEntry> LoadVehicleFile(const std::string& path);

// Checks that the spec describes a vehicle that can exist: parts fit inside the footprint and
// above the ground, in the right order (wheelbase shorter than the vehicle, seat above the floor,
// steering wheel behind the dashboard and clear of floor and seat, ...), and its features fit it
// (CheckFeatures). The Error's `where` is the field at fault.
Status CheckGeometry(const VehicleSpec& spec);

// Each figure's numeric value, by key (angles in radians), for code that treats figures alike
// (bounds, jitter, reports).
double FigureValue(const VehicleSpec& spec, const std::string& key);
void SetFigureValue(VehicleSpec& spec, const std::string& key, double value);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_SPEC_H_

// VehicleFeatures: the shapes real carts and UTVs have that the catalog's template does not (issue
// 31): a roll cage and a roof, a dashboard lip over a recessed footwell, a column shroud, an
// instrument hump, a console, a sloped floor, a kick panel, a floor mat, bucket seats, sloped
// cushions, headrests, pedals under the lip and off the wheel's line, a curved hood and fenders,
// doors or side nets, a brush guard, a bed wider than the body, an open tailgate, things left in
// the cab. Every option is off (0) by default, so a catalog spec builds as it always did; a
// scenario draws them per scene (scenarios/scenario.h, `features:`).
#ifndef INGRESS_MODELS_VEHICLE_FEATURES_H_
#define INGRESS_MODELS_VEHICLE_FEATURES_H_

#include <string>
#include <vector>

#include "core/result.h"

namespace ingress::models {

struct VehicleSpec;

// Counts and flags are stored as doubles (a flag is 0 or 1) so that every option is read, drawn,
// checked and written the same way (FeatureOptions).
struct VehicleFeatures {
  // Cab frame (label roll_bar): A-pillars rising beside the dashboard's rear corners and B-pillars
  // behind the seat back, joined by rails at cage_height; a roof panel on them.
  double cage = 0;         // flag
  double cage_height = 0;  // m, the rails' top above the ground (with the cage)
  double roof = 0;         // flag, needs the cage
  double grab_bar = 0;     // flag: a bar above the dashboard in front of the passenger
  // Dashboard (label dashboard unless said).
  double lip_depth = 0;      // m: the footwell reaches this far under the dashboard's lip, ahead of
                             // the floor's front edge (the dashboard's face the truth gives)
  double column_shroud = 0;  // flag: a wide cover round the column where it leaves the dashboard
  double hump_radius = 0;    // m, a round instrument hump on the dashboard's top (0: none)
  double gauges = 0;         // count: round gauges on the dashboard's face behind the wheel
  double console = 0;        // flag: a centre console (label body) on the floor between the seats
  // Floor.
  double floor_slope = 0;  // rad: the floor rises toward the rear (> 0) or the front (< 0) about
                           // its centre; the truth's height is the one at its centre
  double kick_panel = 0;   // m: a toe board rising at 45 deg from the floor to the footwell's
                           // wall over this run; the flat floor (the truth's) ends at its foot
  double floor_mat = 0;    // m thick: a rubber liner over the floor, on which the truth's
                           // height and the pedals stand
  // Seats.
  double seat_cushions = 0;  // count: 0 or 1 a bench, 2 buckets, 3 cushions side by side
  double seat_gap = 0;       // m between cushions
  double cushion_rise = 0;   // m: the cushion's front edge above its rear, about its middle;
                             // the truth's height is 6 cm behind the front (kSeatHeightSetback)
  double headrests = 0;      // flag: one on the seat back over each cushion
  // Pedals.
  double pedal_forward = 0;  // m: the pads this far ahead of where the spec puts them
  double pedal_lateral = 0;  // m: the pedals' group moved this far toward the vehicle's centre
                             // line from the wheel's (negative: toward the driver's door)
  double pedal_arms = 0;     // flag: each pad hangs on an arm from under the dashboard
  // Body.
  double curved_hood = 0;  // flag: a smooth hood as a triangle mesh
  double fenders = 0;      // flag: curved arches over the four road wheels, triangle meshes
  double doors = 0;        // flag: half doors closing the cab's sides
  double side_nets = 0;    // flag: nets between the cage's pillars (needs the cage, no doors)
  double brush_guard = 0;  // flag: a tube frame ahead of the front bumper (lengthens the footprint)
  double bed_overhang = 0;   // m: the bed's sides this far past the body's sides (each side)
  double tailgate_open = 0;  // flag: the bed's rear wall folded down flat behind the bed
                             // (lengthens the footprint)
  // Things left in the cab (label clutter).
  double bag_on_seat = 0;  // flag
  double bottle = 0;       // flag: in a holder on the dashboard's face
  double jacket = 0;       // flag: on the floor beside the pedals

  bool operator==(const VehicleFeatures&) const = default;
};

// One option as a scenario names it.
struct FeatureOption {
  std::string key;   // "lip_depth"
  std::string kind;  // "flag", "length", "angle" or "count"
  double min, max;   // valid range when on, SI (radians for angles); 0 is always off
  std::string doc;
};
const std::vector<FeatureOption>& FeatureOptions();
const FeatureOption* FindFeatureOption(const std::string& key);
double FeatureValue(const VehicleFeatures& features, const std::string& key);
void SetFeatureValue(VehicleFeatures& features, const std::string& key, double value);
bool AnyFeature(const VehicleFeatures& features);

// How far a vehicle's options take it past its spec's bumpers and sides: a brush guard ahead, an
// open tailgate behind, a bed wider than the body (the truth's footprint, vehicle_truth.h).
struct FeatureReach {
  double front = 0, rear = 0;  // m, past each bumper
  double width = 0;            // m, in all
  double length() const { return front + rear; }
};
FeatureReach FootprintReach(const VehicleSpec& spec);
// ... with those options at their largest: what a scheme that learns the vehicle bounds from the
// catalog must add to admit them (models/catalog.h ComputeBounds).
FeatureReach MaxFeatureReach(const VehicleSpec& spec);

// Clears the options whose parent is off: the roof and the cage's height without the cage, the
// gap between cushions on a bench, the bed's overhang without a bed. A scenario draws each option
// on its own; this keeps the draws a vehicle can have.
void DropOrphanFeatures(VehicleSpec& spec);

// Checks the options' ranges and how they fit the spec (a roof needs the cage, the cage clears
// the seat back, pedals pushed forward stay in the footwell, ...). The Error's `where` is
// "features.KEY".
Status CheckFeatures(const VehicleSpec& spec);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_FEATURES_H_

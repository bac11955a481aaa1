// Orthographic label images of a vehicle, for figures a person can check: the top view (looking
// down -z, +x to the right, +y up) and the side view from the vehicle's left (looking along -y,
// +x to the right, +z up). Each pixel holds the label of the nearest part, or kNone.
#ifndef INGRESS_MODELS_VEHICLE_VIEWS_H_
#define INGRESS_MODELS_VEHICLE_VIEWS_H_

#include <vector>

#include "models/part_label.h"
#include "models/vehicle_geometry.h"

namespace ingress::models {

struct LabelImage {
  int width = 0;
  int height = 0;
  double pixel_size = 0;          // metres per pixel
  double origin_u = 0;            // world coordinate (x) of the left edge
  double origin_v = 0;            // world coordinate (y or z) of the bottom edge
  std::vector<PartLabel> labels;  // row-major, row 0 at the top
  PartLabel at(int column, int row) const { return labels[row * width + column]; }
};

enum class View { kTop, kLeftSide };

// Rasterizes the model by sampling every primitive's surface at a third of a pixel.
LabelImage RenderView(const VehicleModel& model, View view, double pixel_size = 0.01);

}  // namespace ingress::models

#endif  // INGRESS_MODELS_VEHICLE_VIEWS_H_

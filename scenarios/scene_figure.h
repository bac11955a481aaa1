// A scene's figures (the paper's Figs. 8-11): a source's vehicle points seen from
// above as a heightmap in the truth's vehicle frame (+x front to the right, +y left up, metres on
// both axes, a colour bar of the height in metres, a 0.5 m scale bar, cells without data left
// white), with the truth drawn in blue and the source's estimates in orange over it: the vehicle
// rectangle (where the model's outline lies for a view), the floor rectangle with its outlier
// cells, the seat's front edge, the dashboard's face, the steering wheel's footprint ellipse and
// the pedal boxes. The heights that a view from above cannot show (floor, seat, dashboard top,
// wheel centre) are printed under the plot, estimate against truth. Drawn by gnuplot.
//
//   figures/model.png             the walkaround model and its parts
//   figures/VIEW_SENSOR.png       one registered view, its points and its own parts
#ifndef INGRESS_SCENARIOS_SCENE_FIGURE_H_
#define INGRESS_SCENARIOS_SCENE_FIGURE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <string>

#include "core/result.h"
#include "models/vehicle_truth.h"
#include "perception/vehicle_parts.h"

namespace ingress::scenarios {

struct SceneFigure {
  std::string title;  // "scene_0000 PassengerMid_xtion: registered 4.1 mm, 0.12 deg"
  // The source's points, in the frame `truth_from_points` takes into the truth's.
  const pcl::PointCloud<pcl::PointXYZ>* points = nullptr;
  Eigen::Isometry3d truth_from_points = Eigen::Isometry3d::Identity();
  // The vehicle rectangle found on the model (length x width, centred in its frame).
  double rectangle_length = 0, rectangle_width = 0;
  Eigen::Isometry3d truth_from_rectangle = Eigen::Isometry3d::Identity();
  // The source's parts, in the frame TruthFromParts (grading.h) gives.
  const perception::VehicleParts* parts = nullptr;
  Eigen::Isometry3d truth_from_parts = Eigen::Isometry3d::Identity();
  double cell = 0.02;       // m, the heightmap's cell
  double max_height = 1.5;  // m, the colour bar's top
};

// The figure's file name in a scene's figures/ folder for a graded row's source and sensor:
// "model.png" for the walkaround model, else "VIEW_SENSOR.png" ("PassengerMid_xtion.png").
std::string SceneFigureFile(const std::string& source, const std::string& sensor);

// Writes the figure to `path` (PNG, atomically).
Status WriteSceneFigure(const SceneFigure& figure, const models::VehicleTruth& truth,
                        const std::string& path);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_SCENE_FIGURE_H_

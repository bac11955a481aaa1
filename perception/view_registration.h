// Registering one sensor view to the vehicle model (DESIGN.md step 4; paper III-B, Figs. 8-9).
//
// The model is the vehicle heightmap H_veh and the vehicle's points, in the vehicle frame of the
// rectangle (x along the length, the ground at z = 0). A view is a rectified cloud (RectifyView:
// ground at z = 0, yaw unknown). The registration finds T = (dx, dy, dtheta), the vehicle frame
// from the view frame, that maximises the number of matching heightmap cells
// (correlative_search.h), refines it by ICP in (x, y, yaw) on the points (planar_icp.h), then
// (ours) by ICP in all six degrees for the tilt and height the rectification got wrong, and trims
// the view to the vehicle rectangle: the paper's H_s^DS, H_s^PS, H_s^PR, H_s^PM.
//
// The search has the paper's two stages (III-B): over the whole turn at 1/4 resolution (1 cell
// steps), then at 1/2 resolution within +-5 deg of the first result and within
// registration.fine_translation_range of where it put the view (the paper gives no range). Three
// ways to run them, the same score:
//  - the default: each stage an exact branch and bound, its angular step chosen from the view's
//    extent so that the farthest cell moves at most one cell per step; after stage 1, the best
//    peak at least registration.peak_separation or peak_separation_angle away from its optimum
//    (the second peak); when it scores nearly as well, it is refined too and ICP's fitness
//    decides between the two, or, when they fit alike, says the view is ambiguous (a symmetric
//    vehicle seen from the side);
//  - exhaustive: the same candidates, every one scored: the oracle the default must equal;
//  - the paper's: exhaustive, in the paper's fixed steps of 1 deg and 0.5 deg; no second peak.
//
// Nothing here fails on bad data: a view with too little of the vehicle in it comes back "not
// registered" with the reason.
#ifndef INGRESS_PERCEPTION_VIEW_REGISTRATION_H_
#define INGRESS_PERCEPTION_VIEW_REGISTRATION_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/result.h"
#include "perception/config.h"
#include "perception/heightmap.h"
#include "perception/registration_types.h"
#include "perception/scene_vehicle.h"

namespace ingress::perception {

class MatchModel;  // internal/correlative_search.h
class PlanarIcp;   // internal/planar_icp.h

// What a view is registered to, prepared once per vehicle model.
class RegistrationTarget {
 public:
  // From the vehicle's points in the vehicle frame and the rectangle's length and width: H_veh
  // from those in the rectangle, ICP's target from those within registration.model_margin of it.
  // Fails when no point lies in the rectangle above the ground.
  static Result<RegistrationTarget> Build(const pcl::PointCloud<pcl::PointXYZ>& vehicle_points,
                                          double length, double width, const Config& config);
  // From the first stage's result (its points above the ground and its rectangle).
  static Result<RegistrationTarget> FromScene(const SceneVehicle& scene, const Config& config);

  double length() const { return length_; }
  double width() const { return width_; }
  // H_veh at heightmap.resolution, vehicle frame, covering the rectangle.
  const Heightmap& heightmap() const { return heightmap_; }
  // H_veh pooled to the two stages' resolutions, with their bound pyramids.
  const MatchModel& coarse_model() const { return *coarse_model_; }
  const MatchModel& fine_model() const { return *fine_model_; }
  // ICP's target: the points in the rectangle and its margin.
  const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& points() const { return points_; }
  const PlanarIcp& icp() const { return *icp_; }

 private:
  RegistrationTarget(Heightmap heightmap, double length, double width)
      : length_(length), width_(width), heightmap_(std::move(heightmap)) {}

  double length_, width_;
  Heightmap heightmap_;
  std::shared_ptr<const MatchModel> coarse_model_, fine_model_;
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr points_;
  std::shared_ptr<const PlanarIcp> icp_;
};

enum class RegistrationStatus {
  kRegistered,
  kAmbiguous,      // registered, but a distinct second peak scores and fits nearly as well, or
                   // the view's surfaces leave it free to slide in some direction
  kNotRegistered,  // too little of the vehicle in view; `reason` says what was missing
};
std::string_view RegistrationStatusName(RegistrationStatus status);  // "registered", ...

enum class SearchMethod { kBranchAndBound, kExhaustive, kPaperExhaustive };

struct RegistrationPeak {
  Transform2D vehicle_from_view;
  int score = 0;          // matching cells
  double resolution = 0;  // m per cell of the stage that found it
  double MatchedArea() const { return score * resolution * resolution; }
};

struct ViewRegistration {
  RegistrationStatus status = RegistrationStatus::kNotRegistered;
  std::string reason;  // why not registered or why ambiguous; empty when registered
  // The final estimate: vehicle frame from the rectified view frame, after ICP and, when it was
  // kept, the six-degree ICP's tilt and height correction; vehicle_from_view is its planar part.
  // The sensor's pose in the vehicle frame is vehicle_from_rectified * rectified_from_input.
  Eigen::Isometry3d vehicle_from_rectified = Eigen::Isometry3d::Identity();
  Transform2D vehicle_from_view;
  RegistrationPeak best;    // the search's optimum (stage 2), before ICP
  RegistrationPeak coarse;  // stage 1's optimum
  // Stage 1's best distinct peak among those scoring at least registration.second_peak_floor of
  // the best (score 0: none, or not searched).
  RegistrationPeak second;
  double peak_ratio = 0;  // second.score / coarse.score (over 1: ICP chose the lower)
  int view_cells = 0;     // view cells with data at stage 2's resolution
  int rotations = 0;  // rotations searched: both stages (and a contending second peak's stage 2)
  SearchStats search_stats;  // for the branch and bound
  PlanarFit icp;
  // A second peak scoring at least registration.ambiguity_ratio of the best contends: it is
  // refined as the best was (stage 2, then ICP), fitness 0 otherwise. When it ends more than
  // registration.icp_max_distance from the best anywhere in the view, it is distinct, and the
  // higher ICP fitness wins by registration.icp_fitness_margin, else the view is ambiguous. When
  // the second wins, `coarse`, `best` and `icp` are its and `second`, `second_icp` the loser's.
  PlanarFit second_icp;
  bool second_distinct = false;
  // The six-degree ICP from the planar result (registration.tilt_icp_iterations): how far it
  // tilted and raised the view, and whether that was kept (within registration.max_tilt_correction
  // and max_height_correction, and fitting as much of the view to within tilt_icp_fitness_slack).
  RigidFit rigid_icp;
  double tilt_correction = 0;    // rad
  double height_correction = 0;  // m, upward, of the rectified frame's origin (under the sensor)
  bool tilt_corrected = false;
  // How well the final estimate's matched surfaces fix the view's horizontal position
  // (planar_icp.h); under registration.min_translation_constraint the view is ambiguous.
  TranslationConstraint constraint;
  // Ours: added to the trimmed view's heights so that they match the model's (HeightOffset: the
  // median difference over the cells where the view's points are level): what the
  // six-degree ICP left or, when it was not kept, the reported head height's error that a view
  // seeing little ground keeps from its rough rectification.
  double height_offset = 0;
  pcl::PointCloud<pcl::PointXYZ> trimmed;  // view points in the vehicle frame, in the rectangle
  Heightmap trimmed_heightmap{{0, 0}, 1, 0, 0};  // those on H_veh's grid
  struct Timing {
    double heightmap_ms = 0, search_ms = 0, icp_ms = 0, trim_ms = 0;
    double second_peak_ms = 0;  // its search, and its refinement when it contends
    double tilt_icp_ms = 0;
  } timing;
};

// Registers the rectified view's points above the ground (RectifyView's above_ground).
ViewRegistration RegisterView(const RegistrationTarget& target,
                              const pcl::PointCloud<pcl::PointXYZ>& view, const Config& config,
                              SearchMethod method = SearchMethod::kBranchAndBound);

// The view's points in the vehicle frame that lie inside the rectangle, and their heightmap on
// the grid of `target.heightmap()`, without a height correction.
void TrimToVehicle(const RegistrationTarget& target, const pcl::PointCloud<pcl::PointXYZ>& view,
                   const Eigen::Isometry3d& vehicle_from_view,
                   pcl::PointCloud<pcl::PointXYZ>& trimmed, Heightmap& trimmed_heightmap);

// The median over the model's cells of the model's height less the median height of the view's
// points (in the model's frame) in the cell within `tolerance` of it, over the cells where those
// points are level: at least `min_cell_points`, spread from the lowest tenth to the highest tenth
// by at most `max_spread` (not a side face). 0 when fewer than `min_cells` such cells exist. A
// cell's height is its highest point: the highest of a view's many noisy points in a cell stands
// above the surface (on the accuracy suite's views by about 4 mm, which made every view's floor
// that much low), while the fused model's point or two in a cell, nearly free of noise, do not.
double HeightOffset(const Heightmap& model, const pcl::PointCloud<pcl::PointXYZ>& view,
                    double tolerance, double max_spread, int min_cells, int min_cell_points);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_VIEW_REGISTRATION_H_

// Why a part is missing from a registered view: out of the view, or hidden behind
// something nearer. The parts detectors only see points; this looks along the sensor's rays.
//
// The view's points (vehicle frame) are binned by their direction from the sensor, keeping the
// nearest range per bin. A place where the whole vehicle model has the part is then
//   - out of view when it is farther than the view keeps (ground.view_max_range), or no point of
//     the view lies in its direction or the directions around it while the ray would not have
//     met the ground within that range either (the ground is removed from the view's points);
//   - occluded when a point in its direction lies nearer than it by visibility margin;
//   - seen otherwise (the ray reached it: if the part is not found, it is not there).
// A part is out of view or occluded when most of its places are one or the other.
#ifndef INGRESS_PERCEPTION_PART_VISIBILITY_H_
#define INGRESS_PERCEPTION_PART_VISIBILITY_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "perception/ground.h"
#include "perception/part_status.h"
#include "perception/view_registration.h"

namespace ingress::perception {

// A registered view as its sensor saw it, in the vehicle rectangle's frame.
struct ViewSensor {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  pcl::PointCloud<pcl::PointXYZ> points;  // the view's points above the ground
  double max_range = 0;                   // the view keeps points this close to the sensor
};

// The sensor of `view` registered by `registration` (which must be registered or ambiguous).
ViewSensor SensorOfView(const RectifiedCloud& view, const ViewRegistration& registration,
                        const GroundConfig& ground);

enum class Visibility { kSeen, kOccluded, kOutOfView };

class DirectionMap {
 public:
  // `bin` (rad) is the angular cell; `margin` (m) how much nearer a point must be to occlude.
  DirectionMap(const ViewSensor& sensor, double bin, double margin);
  Visibility At(const Eigen::Vector3d& place) const;
  // When most of `places` are out of view or occluded, the more common of the two (out of view
  // on a tie); else nothing.
  std::optional<PartStatus> WhyMissing(const std::vector<Eigen::Vector3d>& places) const;

 private:
  // (azimuth, elevation) bin of direction `d` (length `range` > 0) from the sensor.
  std::pair<int, int> Bin(const Eigen::Vector3d& d, double range) const;
  int Index(int azimuth, int elevation) const;
  Eigen::Vector3d origin_;
  double max_range_, bin_, margin_;
  int azimuth_bins_, elevation_bins_;
  std::vector<float> nearest_;  // per bin; +infinity when empty
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PART_VISIBILITY_H_

// A horizontal plane in a cloud: PCL's RANSAC with an axis constraint, then a least-squares refit
// on its inliers. The ground (paper III-A, III-B) and the floor (paper IV-A) are both found so.
#ifndef INGRESS_PERCEPTION_INTERNAL_HORIZONTAL_PLANE_H_
#define INGRESS_PERCEPTION_INTERNAL_HORIZONTAL_PLANE_H_

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "perception/ground_plane.h"

namespace ingress::perception {

struct HorizontalPlaneSearch {
  double max_tilt = 0;  // rad, > 0: the normal within this of +z (0 would disable the test)
  // rad, in (0, max_tilt]: the sampled planes' normals within this of +z; 0 is max_tilt. The
  // refitted plane may tilt up to max_tilt.
  double sample_max_tilt = 0;
  double threshold = 0;    // m: RANSAC inlier distance
  int max_iterations = 0;  // RANSAC iterations
  // > 0: RANSAC hypothesizes and scores on an even subset of at most this many points, and the
  // plane's inliers are then taken from the whole cloud; 0: on every point. The plane's support
  // is a share of the cloud, which a subset keeps, and the time is proportional to the points.
  int max_sample_points = 0;
  // > 0 with refit_rounds > 0: the refitted plane is fitted again, up to refit_rounds times, to
  // the points within refit_threshold of it, until they stay the same.
  double refit_threshold = 0;
  int refit_rounds = 0;
};

struct HorizontalPlaneFit {
  GroundPlane plane;
  std::vector<int> inliers;  // indices into the cloud, of the RANSAC plane (all of the cloud's)
  // The points a refit fitted the plane to (those within refit_threshold of the fit before the
  // last refit); empty when it was not refitted.
  std::vector<int> refitted;
  // The points the plane was fitted to: the refit's, or the inliers.
  const std::vector<int>& FittedPoints() const { return refitted.empty() ? inliers : refitted; }
};

// The least-squares plane through the points `indices` (normal up). Contract: three or more.
GroundPlane LeastSquaresPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                              const std::vector<int>& indices);

// How much a prior belief in level ground weighs against the points (PlaneWithTiltPrior).
struct TiltPrior {
  double sigma = 0;       // rad, > 0: the standard deviation of the tilt believed a priori
  double noise_cell = 0;  // m, > 0: points closer than this are counted as one measurement
};

// The plane z = a x + b y + c through the points `indices` by least squares on their heights,
// with a zero-mean Gaussian prior of standard deviation prior.sigma on the slopes a and b: level,
// in the cloud's frame, is believed a priori. Where the points spread widely they decide the tilt;
// where they lie along a narrow strip, the tilt across it stays near level. The points' noise
// variance is their mean squared height residual, and their information is scaled to one
// measurement per occupied prior.noise_cell square, because nearby points of a depth camera share
// their error (disparity quantization, the correlation window) and would otherwise claim a
// precision they do not have. Contract: three or more indices, a positive sigma and cell.
GroundPlane PlaneWithTiltPrior(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const std::vector<int>& indices, const TiltPrior& prior);

// Nothing when the cloud has fewer than three points or no plane within the tilt holds three.
// Deterministic: PCL seeds its sampler with a constant.
std::optional<HorizontalPlaneFit> FitHorizontalPlane(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const HorizontalPlaneSearch& search);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_HORIZONTAL_PLANE_H_

// What every part detector (paper IV) shares: the vehicle it searches in, and why a part it did not
// find is missing.
#ifndef INGRESS_PERCEPTION_PART_STATUS_H_
#define INGRESS_PERCEPTION_PART_STATUS_H_

#include <Eigen/Core>
#include <string_view>

namespace ingress::perception {

// The vehicle rectangle's size: the detectors work in its frame (origin on the ground at the
// centre, +x along the length, +y across; front and back not yet told apart).
struct VehicleExtent {
  double length = 0;
  double width = 0;
};

enum class PartStatus {
  kFound,
  kNoData,       // nothing was measured where the part can be (no sensor to say why)
  kOutOfView,    // where the vehicle model has it lies outside what the view's sensor saw
  kOccluded,     // ... and something nearer the sensor stands in front of it
  kNoEvidence,   // there are points, but they do not look like the part
  kNotSearched,  // a part it depends on was not found
};

constexpr std::string_view PartStatusName(PartStatus status) {
  switch (status) {
    case PartStatus::kFound:
      return "found";
    case PartStatus::kNoData:
      return "no data";
    case PartStatus::kOutOfView:
      return "out of view";
    case PartStatus::kOccluded:
      return "occluded";
    case PartStatus::kNoEvidence:
      return "no evidence";
    case PartStatus::kNotSearched:
      return "not searched";
  }
  return "unknown";
}

// Every part's `confidence`, in [0, 1] and 0 when not found, is how much of the evidence the
// part's own measure holds:
//   floor      the share of its rectangle's cells that are floor (inlier_fraction);
//   wheel      the ellipse score P (at least wheel.min_score when found);
//   seat       the share of the cushion's band (parts.band behind its front edge, across the
//              floor) whose top lies within parts.seat_tolerance of the cushion height;
//   dashboard  the share of the band in front of its rear face (parts.band deep, across the
//              floor) whose top stands more than parts.seat_tolerance above the floor;
//   pedals     the share of the pedal zone (parts.pedal_zone deep at the floor's front edge, under
//              the wheel when there is one) that holds data.

// An axis-aligned box in the vehicle frame.
struct PartBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PART_STATUS_H_

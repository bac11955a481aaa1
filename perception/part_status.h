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
  kNoData,       // nothing was measured where the part can be: out of view or occluded
  kNoEvidence,   // there are points, but they do not look like the part
  kNotSearched,  // a part it depends on was not found
};

constexpr std::string_view PartStatusName(PartStatus status) {
  switch (status) {
    case PartStatus::kFound:
      return "found";
    case PartStatus::kNoData:
      return "no data";
    case PartStatus::kNoEvidence:
      return "no evidence";
    case PartStatus::kNotSearched:
      return "not searched";
  }
  return "unknown";
}

// An axis-aligned box in the vehicle frame.
struct PartBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PART_STATUS_H_

// The view half of `ingress perceive`: a sensor view registered to the vehicle model found in a
// scene cloud (paper III-B), as JSON and figures.
#ifndef INGRESS_TOOLS_PERCEIVE_VIEW_H_
#define INGRESS_TOOLS_PERCEIVE_VIEW_H_

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/result.h"
#include "perception/ground.h"
#include "perception/pipeline.h"

namespace ingress::tools {

inline constexpr double kDegreesPerRadian = 180 / std::numbers::pi;

// A pose as its 4 x 4 matrix, row by row.
nlohmann::json MatrixJson(const Eigen::Isometry3d& pose);

// The vehicle model perceived from a scene PCD (ReadPcdXyz, then perception::PerceiveModel); an
// error names the file.
Result<perception::ModelPerception> PerceiveModelFile(const std::string& path,
                                                      const perception::Config& config);

// The registration's JSON: status and reason, the final transform (vehicle frame from the
// rectified view, and from the sensor), both peaks, ICP fit, search counts and timing.
nlohmann::json RegistrationJson(const perception::RectifiedCloud& view,
                                const perception::ViewRegistration& registration);

// Reads the head report from the JSON a capture writes beside each view (clouds/VIEW.json,
// "reported_head": height, pitch, roll in metres and radians).
Result<perception::HeadReport> ReadHeadReport(const std::string& path);

// Writes into `folder`: view_trimmed_heightmap.png (the trimmed view on H_veh's grid, the
// paper's H_s) and view_registration.png (H_veh with the trimmed view's cells over it: green
// where the heights match within tolerance, red where they do not).
Status WriteRegistrationFigures(const perception::RegistrationTarget& target,
                                const perception::ViewRegistration& registration,
                                double height_tolerance, double max_height,
                                const std::string& folder);

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_PERCEIVE_VIEW_H_

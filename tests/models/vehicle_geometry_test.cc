#include "models/vehicle_geometry.h"

#include <gtest/gtest.h>

#include <set>

#include "models/catalog.h"
#include "models/vehicle_truth.h"
#include "tests/support/catalog.h"

namespace ingress::models {
namespace {

using testing::Catalog;

TEST(VehicleGeometryTest, EveryPartKindIsBuiltWithUniqueNames) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    std::set<std::string> names;
    std::set<PartLabel> labels;
    for (const Part& part : model.parts) {
      EXPECT_TRUE(names.insert(part.name).second) << part.name;
      EXPECT_FALSE(part.primitives.empty()) << part.name;
      labels.insert(part.label);
    }
    for (PartLabel label :
         {PartLabel::kBody, PartLabel::kWheel, PartLabel::kFloor, PartLabel::kSeatCushion,
          PartLabel::kSeatBack, PartLabel::kDashboard, PartLabel::kHood, PartLabel::kSteeringColumn,
          PartLabel::kSteeringRim, PartLabel::kSteeringSpoke, PartLabel::kSteeringHub,
          PartLabel::kPedal, PartLabel::kCargoBed}) {
      EXPECT_EQ(labels.count(label), 1u) << entry.spec.name << " " << PartLabelName(label);
    }
    EXPECT_EQ(labels.count(PartLabel::kRollBar), entry.spec.roll_bar ? 1u : 0u);
  }
}

// Everything stays inside the footprint, above the ground and under the height.
TEST(VehicleGeometryTest, PartsStayInsideTheVehicleEnvelope) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleSpec& s = entry.spec;
    const double top = s.roll_bar ? s.roll_bar_height : s.height;
    constexpr double kRounding = 1e-9;
    const Eigen::AlignedBox3d envelope(
        Eigen::Vector3d(-s.length / 2, -s.width / 2, 0) - Eigen::Vector3d::Constant(kRounding),
        Eigen::Vector3d(s.length / 2, s.width / 2, top + 0.02));
    for (const Part& part : BuildVehicle(s).parts) {
      for (const Primitive& p : part.primitives) {
        const Eigen::AlignedBox3d box = BoundingBox(p);
        EXPECT_TRUE(envelope.contains(box.min()) && envelope.contains(box.max()))
            << s.name << " " << part.name << " " << box.min().transpose() << " / "
            << box.max().transpose();
      }
    }
  }
}

// No box of the body cuts into a road wheel (the wheel wells), as on a real vehicle.
TEST(VehicleGeometryTest, NothingInterpenetratesTheRoadWheels) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    std::vector<Eigen::AlignedBox3d> wheels;
    for (const Part& part : model.parts) {
      if (part.label == PartLabel::kWheel) wheels.push_back(BoundingBox(part.primitives[0]));
    }
    ASSERT_EQ(wheels.size(), 4u);
    for (const Part& part : model.parts) {
      if (part.label == PartLabel::kWheel) continue;
      for (const Primitive& p : part.primitives) {
        for (const Eigen::AlignedBox3d& wheel : wheels) {
          const Eigen::AlignedBox3d overlap = BoundingBox(p).intersection(wheel);
          const bool touches = !overlap.isEmpty() && (overlap.sizes().array() > 1e-9).all();
          EXPECT_FALSE(touches) << entry.spec.name << ": " << part.name << " cuts a wheel";
        }
      }
    }
  }
}

// The rim's capsules stand for the truth's torus: their axes, sampled along their length, lie at
// the truth's radius from its centre on average (the corners outside it, the chords' middles
// inside), in its plane, and the tube is the truth's.
TEST(VehicleGeometryTest, RimCapsulesLieOnTheTruthsCircleOnAverage) {
  for (const CatalogEntry& entry : Catalog()) {
    const VehicleModel model = BuildVehicle(entry.spec);
    const auto wheel = ComputeTruth(entry.spec).steering_wheel;
    double sum = 0;
    int samples = 0;
    for (const Part& part : model.parts) {
      if (part.label != PartLabel::kSteeringRim) continue;
      for (const Primitive& p : part.primitives) {
        ASSERT_EQ(p.shape, Shape::kCapsule);
        EXPECT_NEAR(p.half_size.x(), wheel.tube_radius, 1e-12);
        constexpr int kAlongAxis = 100;  // at the middles of equal steps along the axis
        for (int k = 0; k < kAlongAxis; ++k) {
          const double t = -1 + (2.0 * k + 1) / kAlongAxis;
          const Eigen::Vector3d q =
              p.pose * Eigen::Vector3d(0, 0, t * p.half_size.z()) - wheel.centre;
          EXPECT_NEAR(q.dot(wheel.normal), 0, 1e-9) << entry.spec.name;
          sum += q.norm();
          ++samples;
        }
      }
    }
    ASSERT_GT(samples, 0) << entry.spec.name;
    EXPECT_NEAR(sum / samples, wheel.radius, 1e-5) << entry.spec.name;
  }
}

TEST(VehicleGeometryTest, SpokeAnglesAreSymmetric) {
  EXPECT_EQ(SpokeAngles(2).size(), 2u);
  EXPECT_EQ(SpokeAngles(3).size(), 3u);
  EXPECT_EQ(SpokeAngles(4).size(), 4u);
  for (int n : {2, 4}) {  // symmetric wheels: the spokes' directions sum to zero
    double sx = 0, sy = 0;
    for (double a : SpokeAngles(n)) sx += std::cos(a), sy += std::sin(a);
    EXPECT_NEAR(sx, 0, 1e-12);
    EXPECT_NEAR(sy, 0, 1e-12);
  }
}

}  // namespace
}  // namespace ingress::models

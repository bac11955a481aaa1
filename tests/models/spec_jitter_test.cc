#include "models/spec_jitter.h"

#include <gtest/gtest.h>

#include "models/catalog.h"
#include "models/vehicle_geometry.h"
#include "tests/support/catalog.h"

namespace ingress::models {
namespace {

VehicleSpec GolfCart() { return testing::CatalogSpec("golf_cart"); }

TEST(SpecJitterTest, SameSeedSameVehicleOtherSeedOtherVehicle) {
  const VehicleSpec cart = GolfCart();
  auto a = JitterSpec(cart, 0.05, 42);
  auto b = JitterSpec(cart, 0.05, 42);
  auto c = JitterSpec(cart, 0.05, 43);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  int differ = 0;
  for (const FigureInfo& figure : ListFigures()) {
    EXPECT_EQ(FigureValue(a.value(), figure.key), FigureValue(b.value(), figure.key));
    differ += FigureValue(a.value(), figure.key) != FigureValue(c.value(), figure.key);
  }
  EXPECT_GT(differ, 30);
}

TEST(SpecJitterTest, AThousandJitteredVehiclesAreValidAndInsideTheirLimits) {
  auto catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok());
  constexpr double kFraction = 0.08;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const VehicleSpec& base = catalog.value()[seed % catalog.value().size()].spec;
    auto jittered = JitterSpec(base, kFraction, seed);
    ASSERT_TRUE(jittered.ok()) << base.name << " seed " << seed << ": "
                               << jittered.error().Message();
    EXPECT_TRUE(CheckGeometry(jittered.value()).ok());
    for (const FigureInfo& figure : ListFigures()) {
      const double original = FigureValue(base, figure.key);
      const double value = FigureValue(jittered.value(), figure.key);
      if (figure.kind == "count") {
        EXPECT_EQ(value, original) << figure.key;
      } else {
        EXPECT_LE(std::abs(value - original), kFraction * std::abs(original) + 1e-12)
            << base.name << " " << figure.key;
      }
    }
    EXPECT_FALSE(BuildVehicle(jittered.value()).parts.empty());
  }
}

TEST(SpecJitterTest, ZeroIsIdentityAndOutOfRangeIsAnError) {
  const VehicleSpec cart = GolfCart();
  auto same = JitterSpec(cart, 0.0, 7);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.value().length, cart.length);
  EXPECT_FALSE(JitterSpec(cart, 0.5, 7).ok());
  EXPECT_FALSE(JitterSpec(cart, -0.1, 7).ok());
}

}  // namespace
}  // namespace ingress::models

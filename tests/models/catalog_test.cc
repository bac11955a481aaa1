#include "models/catalog.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "models/vehicle_spec.h"
#include "models/vehicle_truth.h"
#include "perception/config.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

TEST(CatalogTest, HasTheEightVehicles) {
  auto catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok()) << catalog.error().Message();
  std::vector<std::string> names;
  for (const CatalogEntry& entry : catalog.value()) names.push_back(entry.spec.name);
  EXPECT_EQ(names, (std::vector<std::string>{"bobcat_4200", "cushman_hauler_800", "deere_gator_hpx",
                                             "deere_r_gator", "golf_cart", "honda_big_red",
                                             "kawasaki_mule_4000", "polaris_ranger_ev"}));
  EXPECT_TRUE(FindVehicle(catalog.value(), "golf_cart").ok());
  auto missing = FindVehicle(catalog.value(), "tractor");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().what.find("known: bobcat_4200"), std::string::npos);
}

// Paper III-A: min and max over the set, scaled by 0.9 and 1.1; every vehicle inside.
TEST(CatalogTest, BoundsAreTheScaledExtremesAndAdmitEveryVehicle) {
  auto catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok());
  const DimensionBounds b = ComputeBounds(catalog.value());
  double min_length = 1e9, max_length = 0, min_aspect = 1e9, max_aspect = 0, max_width = 0;
  for (const CatalogEntry& e : catalog.value()) {
    // The longest and widest each vehicle gets: a brush guard, the tailgate down, the bed's sides
    // at their widest past the body (the truth's footprint of the built vehicle).
    VehicleSpec longest = e.spec, widest = e.spec;
    longest.features.brush_guard = 1;
    longest.features.tailgate_open = e.spec.bed_length > 0 && e.spec.bed_wall_height > 0;
    widest.features.bed_overhang = e.spec.bed_length > 0 ? 0.08 : 0;
    ASSERT_TRUE(CheckGeometry(longest).ok()) << e.spec.name;
    ASSERT_TRUE(CheckGeometry(widest).ok()) << e.spec.name;
    const double long_length = ComputeTruth(longest).footprint.length;
    const double wide_width = ComputeTruth(widest).footprint.width;
    min_length = std::min(min_length, e.spec.length);
    max_length = std::max(max_length, long_length);
    max_width = std::max(max_width, wide_width);
    min_aspect = std::min(min_aspect, e.spec.length / wide_width);
    max_aspect = std::max(max_aspect, long_length / e.spec.width);
    EXPECT_GE(e.spec.width, b.width.min);
    EXPECT_LE(e.spec.width, b.width.max);
    EXPECT_GE(e.spec.steering_wheel_diameter / 2, b.wheel_radius.min);
    EXPECT_LE(e.spec.steering_wheel_diameter / 2, b.wheel_radius.max);
  }
  EXPECT_DOUBLE_EQ(b.length.min, 0.9 * min_length);
  EXPECT_NEAR(b.length.max, 1.1 * max_length, 1e-12);
  EXPECT_NEAR(b.width.max, 1.1 * max_width, 1e-12);
  EXPECT_NEAR(b.aspect.min, 0.9 * min_aspect, 1e-12);
  EXPECT_NEAR(b.aspect.max, 1.1 * max_aspect, 1e-12);
  EXPECT_NEAR(b.length.min, 0.9 * 91.5 * 0.0254, 1e-12) << "the golf cart is the shortest";
}

// The tools keep the paper's floor slice as the default; it must contain every catalog floor.
TEST(CatalogTest, ThePapersFloorSliceContainsEveryCatalogFloor) {
  auto catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok());
  const perception::Config config;
  for (const CatalogEntry& e : catalog.value()) {
    EXPECT_GE(e.spec.floor_height, config.floor.z_min) << e.spec.name;
    EXPECT_LE(e.spec.floor_height, config.floor.z_max) << e.spec.name;
  }
}

TEST(CatalogTest, BadFolders) {
  testing::TempDir dir;
  EXPECT_FALSE(LoadCatalog(dir.File("none")).ok());
  auto empty = LoadCatalog(dir.path().string());
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().what.find("no *.yaml"), std::string::npos);
  const std::string text = testing::ReadFile(DefaultCatalogDirectory() + "/golf_cart.yaml");
  dir.Write("renamed.yaml", text);
  auto renamed = LoadCatalog(dir.path().string());
  ASSERT_FALSE(renamed.ok());
  EXPECT_NE(renamed.error().what.find("differs from the file name"), std::string::npos);
}

}  // namespace
}  // namespace ingress::models

// The default vehicle catalog for tests; a test fails (not crashes) when it cannot be read.
#ifndef INGRESS_TESTS_SUPPORT_CATALOG_H_
#define INGRESS_TESTS_SUPPORT_CATALOG_H_

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/catalog.h"

namespace ingress::testing {

inline std::vector<models::CatalogEntry> Catalog() {
  auto catalog = models::LoadCatalog(models::DefaultCatalogDirectory());
  EXPECT_TRUE(catalog.ok()) << catalog.error().Message();
  return catalog.ok() ? catalog.value() : std::vector<models::CatalogEntry>{};
}

inline models::VehicleSpec CatalogSpec(const std::string& name) {
  auto entry = models::LoadVehicleFile(models::DefaultCatalogDirectory() + "/" + name + ".yaml");
  EXPECT_TRUE(entry.ok()) << entry.error().Message();
  return entry.ok() ? entry.value().spec : models::VehicleSpec{};
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_CATALOG_H_

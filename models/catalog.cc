#include "models/catalog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "models/vehicle_features.h"

#ifndef INGRESS_CATALOG_DIR
#error "INGRESS_CATALOG_DIR is set by models/CMakeLists.txt"
#endif

namespace ingress::models {

std::string DefaultCatalogDirectory() {
  const char* override_dir = std::getenv("INGRESS_CATALOG");
  return override_dir != nullptr && *override_dir != '\0' ? override_dir : INGRESS_CATALOG_DIR;
}

Result<std::vector<CatalogEntry>> LoadCatalog(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return Error{directory, "no such catalog folder"};
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, ec)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  if (ec) return Error{directory, "cannot list the catalog folder: " + ec.message()};
  std::sort(files.begin(), files.end());
  if (files.empty()) return Error{directory, "the catalog folder has no *.yaml vehicle file"};
  std::vector<CatalogEntry> catalog;
  for (const std::string& file : files) {
    Result<CatalogEntry> entry = LoadVehicleFile(file);
    if (!entry.ok()) return entry.error();
    const std::string stem = fs::path(file).stem().string();
    if (entry.value().spec.name != stem) {
      return Error{
          file, "name '" + entry.value().spec.name + "' differs from the file name '" + stem + "'"};
    }
    catalog.push_back(std::move(entry).value());
  }
  return catalog;
}

Result<CatalogEntry> FindVehicle(const std::vector<CatalogEntry>& catalog,
                                 const std::string& name) {
  std::string known;
  for (const CatalogEntry& entry : catalog) {
    if (entry.spec.name == name) return entry;
    known += (known.empty() ? "" : ", ") + entry.spec.name;
  }
  return Error{name, "no such vehicle in the catalog (known: " + known + ")"};
}

DimensionBounds ComputeBounds(const std::vector<CatalogEntry>& catalog, double low_scale,
                              double high_scale) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  DimensionBounds b{{kInf, -kInf}, {kInf, -kInf}, {kInf, -kInf},
                    {kInf, -kInf}, {kInf, -kInf}, {kInf, -kInf}};
  auto extend = [](Range& range, double value) {
    range.min = std::min(range.min, value);
    range.max = std::max(range.max, value);
  };
  for (const CatalogEntry& entry : catalog) {
    const VehicleSpec& s = entry.spec;
    // As built and with what the features can add (a brush guard, an open tailgate, a bed wider
    // than the body), so that the bounds admit a real vehicle of the class with them.
    const FeatureReach reach = MaxFeatureReach(s);
    extend(b.length, s.length);
    extend(b.length, s.length + reach.length());
    extend(b.width, s.width);
    extend(b.width, s.width + reach.width);
    extend(b.aspect, s.length / s.width);
    extend(b.aspect, (s.length + reach.length()) / s.width);
    extend(b.aspect, s.length / (s.width + reach.width));
    extend(b.floor_height, s.floor_height);
    extend(b.wheel_radius, s.steering_wheel_diameter / 2);
    extend(b.wheel_tilt, s.steering_wheel_tilt);
  }
  for (Range* range :
       {&b.length, &b.width, &b.aspect, &b.floor_height, &b.wheel_radius, &b.wheel_tilt}) {
    range->min *= low_scale;
    range->max *= high_scale;
  }
  return b;
}

}  // namespace ingress::models

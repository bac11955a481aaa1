#include "sim/clutter.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace ingress::sim {
namespace {

// Tries per object before the ring counts as full.
constexpr int kMaxTries = 500;

// Sizes (half extents, m) of the kinds; a person is a 1.7 m, 0.4 m wide cylinder, a vehicle block
// is about a UTV's size (specs/vehicles.md class ranges).
ClutterObject Draw(ClutterKind kind, std::mt19937_64& rng) {
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  ClutterObject object;
  switch (kind) {
    case ClutterKind::kBox:
      object.shape = models::Shape::kBox;
      object.half_size = {uniform(0.1, 0.4), uniform(0.1, 0.4), uniform(0.1, 0.5)};
      break;
    case ClutterKind::kBarrel:
      object.shape = models::Shape::kCylinder;
      object.half_size.x() = object.half_size.y() = uniform(0.15, 0.3);
      object.half_size.z() = uniform(0.3, 0.5);
      break;
    case ClutterKind::kWall:
      object.shape = models::Shape::kBox;
      object.half_size = {0.05, uniform(0.8, 1.8), uniform(0.6, 1.2)};
      break;
    case ClutterKind::kPerson:
      object.shape = models::Shape::kCylinder;
      object.half_size = {0.2, 0.2, 0.85};
      break;
    case ClutterKind::kVehicleBlock:
      object.shape = models::Shape::kBox;
      object.half_size = {uniform(1.2, 1.6), uniform(0.6, 0.8), uniform(0.6, 0.9)};
      break;
  }
  object.yaw = uniform(-std::numbers::pi, std::numbers::pi);
  return object;
}

}  // namespace

double ClutterRadius(const ClutterObject& object) {
  return object.shape == models::Shape::kBox
             ? std::hypot(object.half_size.x(), object.half_size.y())
             : object.half_size.x();
}

Result<std::vector<ClutterObject>> PlaceClutter(const ClutterRequest& request,
                                                const models::VehicleTruth& truth,
                                                const models::WorldPlacement& placement,
                                                std::uint64_t seed) {
  std::vector<ClutterObject> placed;
  if (request.count <= 0) return placed;
  if (request.kinds.empty()) return Error{"clutter", "no kinds to draw from"};
  std::mt19937_64 rng(seed);
  const double half_length = truth.footprint.length / 2, half_width = truth.footprint.width / 2;
  const double reach = std::max(half_length, half_width) + request.max_distance;
  std::uniform_real_distribution<double> coordinate(-reach, reach);
  std::uniform_int_distribution<std::size_t> pick(0, request.kinds.size() - 1);
  const double cos_yaw = std::cos(placement.yaw), sin_yaw = std::sin(placement.yaw);
  for (int n = 0; n < request.count; ++n) {
    ClutterObject object = Draw(request.kinds[pick(rng)], rng);
    const double radius = ClutterRadius(object);
    bool done = false;
    for (int attempt = 0; attempt < kMaxTries && !done; ++attempt) {
      // A centre in the vehicle frame, kept out of the footprint grown by clearance + radius.
      const double x = coordinate(rng), y = coordinate(rng);
      const double dx = std::max(0.0, std::abs(x) - half_length);
      const double dy = std::max(0.0, std::abs(y) - half_width);
      const double gap = std::hypot(dx, dy);
      if (gap < request.clearance + radius || gap + radius > request.max_distance) continue;
      object.x = placement.x + cos_yaw * x - sin_yaw * y;
      object.y = placement.y + sin_yaw * x + cos_yaw * y;
      bool clear = true;
      for (const ClutterObject& other : placed) {
        clear &= std::hypot(other.x - object.x, other.y - object.y) >=
                 radius + ClutterRadius(other) + request.spacing;
      }
      done = clear;
    }
    if (!done) {
      return Error{"clutter", "placed " + std::to_string(placed.size()) + " of " +
                                  std::to_string(request.count) +
                                  " objects: no room left around the vehicle"};
    }
    placed.push_back(object);
  }
  return placed;
}

}  // namespace ingress::sim

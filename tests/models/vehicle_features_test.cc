#include "models/vehicle_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "models/feature_parts.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_layout.h"
#include "models/vehicle_spec.h"
#include "models/vehicle_truth.h"
#include "tests/support/catalog.h"

namespace ingress::models {
namespace {

using testing::Catalog;
using testing::CatalogSpec;

constexpr double kDeg = std::numbers::pi / 180;

const Part* FindPart(const VehicleModel& model, const std::string& name) {
  for (const Part& part : model.parts) {
    if (part.name == name) return &part;
  }
  return nullptr;
}

// The top face's corner of a box primitive at local (sx hx, sy hy, +hz).
Eigen::Vector3d TopCorner(const Primitive& p, double sx, double sy) {
  return p.pose * Eigen::Vector3d(sx * p.half_size.x(), sy * p.half_size.y(), p.half_size.z());
}

TEST(VehicleFeaturesTest, TheCatalogHasNone) {
  for (const CatalogEntry& entry : Catalog()) {
    EXPECT_FALSE(AnyFeature(entry.spec.features)) << entry.spec.name;
    EXPECT_TRUE(CheckFeatures(entry.spec).ok()) << entry.spec.name;
  }
  std::set<std::string> keys;
  for (const FeatureOption& option : FeatureOptions()) {
    EXPECT_TRUE(keys.insert(option.key).second) << option.key;
    ASSERT_NE(FindFeatureOption(option.key), nullptr);
    EXPECT_EQ(FindFeatureOption(option.key)->kind, option.kind);
    EXPECT_LT(option.min, option.max) << option.key;
  }
  EXPECT_EQ(FindFeatureOption("nope"), nullptr);
}

// Each option on by itself (with what it needs) builds a valid vehicle holding its part.
TEST(VehicleFeaturesTest, EachOptionBuildsItsPart) {
  struct Case {
    std::map<std::string, double> options;
    std::vector<std::string> parts;  // the parts it adds, none when it changes template parts
  };
  const std::vector<Case> cases = {
      {{{"cage", 1}, {"cage_height", 2.0}}, {"cage"}},
      {{{"cage", 1}, {"cage_height", 2.0}, {"roof", 1}}, {"cage"}},
      {{{"grab_bar", 1}}, {"grab_bar"}},
      {{{"lip_depth", 0.1}}, {}},
      {{{"column_shroud", 1}}, {"column_shroud"}},
      {{{"hump_radius", 0.18}}, {"instrument_hump"}},
      {{{"gauges", 3}}, {"gauges"}},
      {{{"console", 1}}, {"console"}},
      {{{"floor_slope", 5 * kDeg}}, {}},
      {{{"lip_depth", 0.1}, {"kick_panel", 0.08}}, {"kick_panel"}},
      {{{"floor_mat", 0.012}}, {"floor_mat"}},
      {{{"seat_cushions", 2}, {"seat_gap", 0.15}}, {}},
      {{{"cushion_rise", 0.05}}, {}},
      {{{"headrests", 1}, {"seat_cushions", 2}, {"seat_gap", 0.05}}, {"headrests"}},
      {{{"lip_depth", 0.15}, {"pedal_forward", 0.15}}, {}},
      {{{"pedal_lateral", 0.2}}, {}},
      {{{"pedal_arms", 1}, {"lip_depth", 0.1}}, {"pedal_arms"}},
      {{{"curved_hood", 1}}, {}},
      {{{"fenders", 1}}, {"fenders"}},
      {{{"doors", 1}}, {"doors"}},
      {{{"cage", 1}, {"cage_height", 2.0}, {"side_nets", 1}}, {"cage", "side_nets"}},
      {{{"brush_guard", 1}}, {"brush_guard"}},
      {{{"bed_overhang", 0.05}}, {}},
      {{{"tailgate_open", 1}}, {}},
      {{{"bag_on_seat", 1}}, {"bag_on_seat"}},
      {{{"bottle", 1}}, {"bottle"}},
      {{{"jacket", 1}}, {"jacket"}},
  };
  std::set<std::string> covered;
  for (const std::string name : {"golf_cart", "deere_gator_hpx"}) {
    for (const Case& c : cases) {
      VehicleSpec spec = CatalogSpec(name);
      for (const auto& [key, value] : c.options) {
        SetFeatureValue(spec.features, key, value);
        covered.insert(key);
      }
      const Status check = CheckGeometry(spec);
      ASSERT_TRUE(check.ok()) << name << " " << c.options.begin()->first << ": "
                              << check.error().Message();
      const VehicleModel model = BuildVehicle(spec);
      const std::size_t template_parts = BuildVehicle(CatalogSpec(name)).parts.size();
      EXPECT_EQ(model.parts.size(), template_parts + c.parts.size()) << c.options.begin()->first;
      for (const std::string& part : c.parts) EXPECT_NE(FindPart(model, part), nullptr) << part;
    }
  }
  EXPECT_EQ(covered.size(), FeatureOptions().size()) << "every option has a case";
  VehicleSpec gauges = CatalogSpec("golf_cart");
  gauges.features.gauges = 3;
  EXPECT_EQ(FindPart(BuildVehicle(gauges), "gauges")->primitives.size(), 3u);
  VehicleSpec roof = CatalogSpec("golf_cart");
  roof.features.cage = 1, roof.features.cage_height = 2.0, roof.features.roof = 1;
  const Eigen::AlignedBox3d cage = BoundingBox(*FindPart(BuildVehicle(roof), "cage"));
  EXPECT_NEAR(cage.max().z(), 2.0 + 0.04, 1e-9) << "the roof panel on the rails";
}

// The floor's top passes through the truth's height at its centre and rises toward the rear by
// the slope: the top face's corners, in closed form.
TEST(VehicleFeaturesTest, ASlopedFloorMeetsItsTruthAtItsCentre) {
  for (const double slope : {5 * kDeg, -6 * kDeg}) {
    VehicleSpec spec = CatalogSpec("deere_gator_hpx");
    spec.features.floor_slope = slope;
    ASSERT_TRUE(CheckGeometry(spec).ok());
    const VehicleTruth truth = ComputeTruth(spec);
    EXPECT_EQ(truth.floor.slope, slope);
    EXPECT_EQ(truth.floor.height, spec.floor_height);
    const VehicleModel model = BuildVehicle(spec);
    const Primitive& panel = FindPart(model, "floor")->primitives.at(0);
    const Eigen::Vector3d front = TopCorner(panel, 1, 0), rear = TopCorner(panel, -1, 0);
    EXPECT_NEAR(front.x(), truth.floor.x_max, 1e-9);
    EXPECT_NEAR(rear.x(), truth.floor.x_min, 1e-9);
    EXPECT_NEAR(rear.z() - front.z(), std::tan(slope) * (front.x() - rear.x()), 1e-9);
    EXPECT_NEAR((front.z() + rear.z()) / 2, truth.floor.height, 1e-9);
  }
}

TEST(VehicleFeaturesTest, ARisingCushionsHeightIsTakenWhereTheThighsRest) {
  VehicleSpec spec = CatalogSpec("golf_cart");
  spec.features.cushion_rise = 0.05;
  spec.features.seat_cushions = 2, spec.features.seat_gap = 0.1;
  ASSERT_TRUE(CheckGeometry(spec).ok());
  const VehicleTruth truth = ComputeTruth(spec);
  const VehicleModel model = BuildVehicle(spec);
  const Part& cushion = *FindPart(model, "seat_cushion");
  ASSERT_EQ(cushion.primitives.size(), 2u);
  for (const Primitive& p : cushion.primitives) {
    const Eigen::Vector3d front = TopCorner(p, 1, 1), rear = TopCorner(p, -1, 1);
    EXPECT_NEAR(front.z() - rear.z(), 0.05, 1e-9);
    EXPECT_NEAR((front.z() + rear.z()) / 2, spec.seat_height, 1e-9);  // the spec's, at the middle
    const double t = kSeatHeightSetback / (front.x() - rear.x());
    EXPECT_NEAR(front.z() + t * (rear.z() - front.z()), truth.seat.height, 1e-9);
    EXPECT_NEAR(front.x(), truth.seat.front_x, 1e-9);
    EXPECT_LE(front.z(), truth.seat.cushion.max.z() + 1e-9);
  }
  // The gap between the two cushions.
  const double inner0 = TopCorner(cushion.primitives[0], 1, 1).y();
  const double inner1 = TopCorner(cushion.primitives[1], 1, -1).y();
  EXPECT_NEAR(inner1 - inner0, 0.1, 1e-9);
}

// The pads move by what the options say; the truth follows them.
TEST(VehicleFeaturesTest, PedalsMoveForwardAndAcross) {
  for (const DriveSide drive : {DriveSide::kLeft, DriveSide::kRight}) {
    VehicleSpec plain = CatalogSpec("golf_cart");
    plain.drive = drive;
    VehicleSpec moved = plain;
    moved.features.lip_depth = 0.12, moved.features.pedal_forward = 0.1;
    moved.features.pedal_lateral = 0.15;
    ASSERT_TRUE(CheckGeometry(moved).ok());
    const VehicleTruth a = ComputeTruth(plain), b = ComputeTruth(moved);
    ASSERT_EQ(a.pedals.size(), b.pedals.size());
    const double toward_centre = drive == DriveSide::kLeft ? -1 : 1;
    for (std::size_t i = 0; i < a.pedals.size(); ++i) {
      EXPECT_NEAR(b.pedals[i].min.x() - a.pedals[i].min.x(), 0.1, 1e-9);
      EXPECT_NEAR(b.pedals[i].min.y() - a.pedals[i].min.y(), 0.15 * toward_centre, 1e-9);
      EXPECT_GT(b.pedals[i].max.x(), b.dashboard.rear_x) << "under the lip";
    }
  }
}

TEST(VehicleFeaturesTest, ABedWiderThanTheBodyWidensTheFootprint) {
  VehicleSpec spec = CatalogSpec("deere_gator_hpx");
  spec.features.bed_overhang = 0.05;
  ASSERT_TRUE(CheckGeometry(spec).ok());
  const VehicleTruth truth = ComputeTruth(spec);
  EXPECT_NEAR(truth.footprint.width, spec.width + 0.1, 1e-12);
  const Eigen::AlignedBox3d bed = BoundingBox(*FindPart(BuildVehicle(spec), "cargo_bed"));
  EXPECT_NEAR(bed.sizes().y(), spec.width + 0.1, 1e-9) << "5 cm past the body's sides";
}

// The footprint is what the built vehicle covers along x: from the folded tailgate's end to the
// guard's front tubes; its centre moves with them.
TEST(VehicleFeaturesTest, ABrushGuardAndAnOpenTailgateLengthenTheFootprint) {
  VehicleSpec spec = CatalogSpec("deere_gator_hpx");
  spec.features.brush_guard = 1, spec.features.tailgate_open = 1;
  ASSERT_TRUE(CheckGeometry(spec).ok());
  const VehicleTruth truth = ComputeTruth(spec);
  const Eigen::AlignedBox3d box = BoundingBox(BuildVehicle(spec));
  EXPECT_NEAR(truth.footprint.x - truth.footprint.length / 2, box.min().x(), 1e-9);
  EXPECT_NEAR(truth.footprint.x + truth.footprint.length / 2, box.max().x(), 1e-9);
  EXPECT_NEAR(box.min().x(), -spec.length / 2 - spec.bed_wall_height, 1e-9);
  EXPECT_GT(truth.footprint.length, spec.length + 0.1);
  const FeatureReach reach = MaxFeatureReach(spec);
  EXPECT_NEAR(truth.footprint.length, spec.length + reach.length(), 1e-9);
  // The tailgate down is a flat panel at the bed floor's height, the bed no higher behind.
  const VehicleModel model = BuildVehicle(spec);
  const Eigen::AlignedBox3d bed = BoundingBox(*FindPart(model, "cargo_bed"));
  EXPECT_NEAR(bed.min().x(), box.min().x(), 1e-9);
}

// A toe board rises at 45 deg from the flat floor's end to the footwell's wall; the truth's floor
// ends at its foot. A mat lifts the floor's truth and the pads by its thickness.
TEST(VehicleFeaturesTest, AKickPanelEndsTheFloorAndAMatLiftsIt) {
  VehicleSpec spec = CatalogSpec("deere_gator_hpx");
  const VehicleTruth plain = ComputeTruth(spec);
  spec.features.lip_depth = 0.1, spec.features.kick_panel = 0.07, spec.features.floor_mat = 0.012;
  ASSERT_TRUE(CheckGeometry(spec).ok());
  const VehicleTruth truth = ComputeTruth(spec);
  const VehicleModel model = BuildVehicle(spec);
  const double wall_x = plain.dashboard.rear_x + 0.1;
  EXPECT_NEAR(truth.floor.x_max, wall_x - 0.07, 1e-12);
  EXPECT_NEAR(truth.floor.height, spec.floor_height + 0.012, 1e-12);
  const Primitive& board = FindPart(model, "kick_panel")->primitives.at(0);
  const Eigen::Vector3d foot = TopCorner(board, -1, 0), top = TopCorner(board, 1, 0);
  EXPECT_NEAR(foot.x(), wall_x - 0.07, 1e-9);
  EXPECT_NEAR(foot.z(), spec.floor_height, 1e-9);
  EXPECT_NEAR(top.x(), wall_x, 1e-9);
  EXPECT_NEAR(top.z(), spec.floor_height + 0.07, 1e-9);
  const Primitive& mat = FindPart(model, "floor_mat")->primitives.at(0);
  EXPECT_NEAR(TopCorner(mat, 1, 1).z(), truth.floor.height, 1e-9);
  EXPECT_NEAR(TopCorner(mat, 1, 1).x(), truth.floor.x_max, 1e-9);
  ASSERT_EQ(truth.pedals.size(), plain.pedals.size());
  for (std::size_t i = 0; i < truth.pedals.size(); ++i) {
    EXPECT_NEAR(truth.pedals[i].min.z(), plain.pedals[i].min.z() + 0.012, 1e-9) << "on the mat";
    EXPECT_LE(truth.pedals[i].max.x(), truth.floor.x_max) << "behind the board's foot";
  }
}

TEST(VehicleFeaturesTest, BadOptionsNameTheirKey) {
  const VehicleSpec cart = CatalogSpec("golf_cart");
  auto where = [&](auto change) {
    VehicleSpec spec = cart;
    change(spec.features);
    const Status status = CheckGeometry(spec);
    return status.ok() ? std::string("ok") : status.error().where;
  };
  EXPECT_EQ(where([](VehicleFeatures& f) { f.roof = 1; }), "features.roof");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.cage = 1; }), "features.cage_height");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.cage = 1, f.cage_height = 1.31; }),
            "features.cage_height");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.gauges = 1.5; }), "features.gauges");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.lip_depth = std::nan(""); }), "features.lip_depth");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.pedal_forward = 0.15; }), "features.pedal_forward");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.pedal_lateral = -0.45; }), "features.pedal_lateral");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.floor_slope = 7 * kDeg; }), "features.floor_slope");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.seat_cushions = 3, f.seat_gap = 0.3; }),
            "features.seat_gap");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.side_nets = 1; }), "features.side_nets");
  EXPECT_EQ(where([](VehicleFeatures& f) {
              f.cage = 1, f.cage_height = 2, f.side_nets = 1, f.doors = 1;
            }),
            "features.side_nets");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.kick_panel = 0.06; }), "features.kick_panel");
  EXPECT_EQ(where([](VehicleFeatures& f) { f.floor_mat = 0.05; }), "features.floor_mat");
  VehicleSpec no_bed = cart;
  no_bed.bed_length = 0;
  no_bed.features.bed_overhang = 0.02;
  ASSERT_FALSE(CheckGeometry(no_bed).ok());
  EXPECT_EQ(CheckGeometry(no_bed).error().where, "features.bed_overhang");
  no_bed.features.tailgate_open = 1;
  DropOrphanFeatures(no_bed);
  EXPECT_EQ(no_bed.features.bed_overhang, 0);
  EXPECT_EQ(no_bed.features.tailgate_open, 0);
  no_bed.features.tailgate_open = 1;
  ASSERT_FALSE(CheckGeometry(no_bed).ok());
  EXPECT_EQ(CheckGeometry(no_bed).error().where, "features.tailgate_open");
  VehicleSpec netted = cart;
  netted.features.side_nets = 1, netted.features.doors = 1;
  DropOrphanFeatures(netted);
  EXPECT_EQ(netted.features.side_nets, 0) << "no cage to hang on";
}

// Closed: every edge is walked once each way. Returns the enclosed volume (the divergence theorem,
// positive for outward windings).
double ExpectClosed(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6;
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
  }
  return volume;
}

// The shell fills its box but for the fall-offs.
TEST(VehicleFeaturesTest, TheCurvedHoodIsAClosedShellInItsBox) {
  const TriangleMesh mesh = CurvedHoodMesh(0.8, 1.4, 1.2, 0.6, 0.9);
  const double volume = ExpectClosed(mesh);
  const Eigen::AlignedBox3d box = Bounds(mesh);
  EXPECT_NEAR(box.min().x(), 0.8, 1e-6);
  EXPECT_NEAR(box.max().x(), 1.4, 1e-6);
  EXPECT_NEAR(box.sizes().y(), 1.2, 1e-6);
  EXPECT_NEAR(box.min().z(), 0.6, 1e-6);
  EXPECT_NEAR(box.max().z(), 0.9, 1e-6);
  const double full = 0.6 * 1.2 * 0.3;
  EXPECT_GT(volume, 0.7 * full);
  EXPECT_LT(volume, full);
}

// A half ring's volume, pi / 2 (R^2 - r^2) w, less what its 24 chords cut off; over the wheel.
TEST(VehicleFeaturesTest, AFenderIsAClosedArchOverItsWheel) {
  const TriangleMesh mesh = ArchMesh(1.0, 0.3, 0.33, 0.015, 0.5, 0.8);
  const double volume = ExpectClosed(mesh);
  const double ring = std::numbers::pi / 2 * (0.345 * 0.345 - 0.33 * 0.33) * 0.3;
  EXPECT_GT(volume, 0.99 * ring);
  EXPECT_LT(volume, ring);
  const Eigen::AlignedBox3d box = Bounds(mesh);
  EXPECT_NEAR(box.min().x(), 1.0 - 0.345, 1e-6);
  EXPECT_NEAR(box.max().z(), 0.3 + 0.345, 1e-6);
  EXPECT_NEAR(box.min().z(), 0.3, 1e-6);
  VehicleSpec spec = CatalogSpec("kawasaki_mule_4000");
  spec.features.fenders = 1;
  const VehicleModel model = BuildVehicle(spec);
  const Part& fenders = *FindPart(model, "fenders");
  ASSERT_EQ(fenders.primitives.size(), 4u);
  for (const Primitive& arch : fenders.primitives) {
    ASSERT_EQ(arch.shape, Shape::kMesh);
    EXPECT_GT(Bounds(*arch.mesh).min().z(), spec.tyre_diameter / 2 - 1e-6) << "the top half";
  }
}

TEST(VehicleFeaturesTest, TruthJsonKeepsTheFeatures) {
  VehicleSpec spec = CatalogSpec("deere_gator_hpx");
  spec.features.floor_slope = 4 * kDeg, spec.features.lip_depth = 0.1, spec.features.gauges = 2;
  ASSERT_TRUE(CheckGeometry(spec).ok());
  const VehicleTruth truth = ComputeTruth(spec);
  auto back = TruthFromJson(TruthToJson(truth), "t.json");
  ASSERT_TRUE(back.ok()) << back.error().Message();
  EXPECT_EQ(back.value().features, spec.features);
  EXPECT_DOUBLE_EQ(back.value().floor.slope, 4 * kDeg);
  // A file from before the features reads as the template.
  std::string old = TruthToJson(ComputeTruth(CatalogSpec("golf_cart")));
  old.replace(old.find(",\n  \"features\": {}"), std::string(",\n  \"features\": {}").size(), "");
  auto read = TruthFromJson(old, "old.json");
  ASSERT_TRUE(read.ok()) << read.error().Message();
  EXPECT_FALSE(AnyFeature(read.value().features));
  std::string unknown = TruthToJson(truth);
  unknown.replace(unknown.find("\"gauges\""), 8, "\"gizmos\"");
  auto bad = TruthFromJson(unknown, "bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().what.find("features.gizmos"), std::string::npos) << bad.error().what;
}

}  // namespace
}  // namespace ingress::models

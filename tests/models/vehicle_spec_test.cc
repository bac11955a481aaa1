#include "models/vehicle_spec.h"

#include <gtest/gtest.h>

#include <string>

#include "models/catalog.h"
#include "tests/support/temp_dir.h"

namespace ingress::models {
namespace {

using testing::TempDir;

std::string GolfCartText() {
  return testing::ReadFile(DefaultCatalogDirectory() + "/golf_cart.yaml");
}

// `text` with its first line starting with `start` replaced by `line` (removed when empty). No
// std::regex: GCC 12 warns inside it under the sanitizer build's -O1.
std::string ReplaceLine(const std::string& text, const std::string& start,
                        const std::string& line) {
  const std::size_t begin = text.find("\n" + start);
  if (begin == std::string::npos) return text;
  const std::size_t end = text.find('\n', begin + 1);
  return text.substr(0, begin) + (line.empty() ? "" : "\n" + line) +
         (end == std::string::npos ? "" : text.substr(end));
}

// The golf cart file with the figure `key` replaced by `line` (an indented figure line).
std::string WithFigure(const std::string& key, const std::string& line) {
  return ReplaceLine(GolfCartText(), "  " + key + ": ", line.empty() ? "" : "  " + line);
}

struct Corruption {
  const char* name;
  std::string contents;
  const char* expected;
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const Corruption& corruption, std::ostream* out) { *out << corruption.name; }

class CorruptVehicleFileTest : public ::testing::TestWithParam<Corruption> {};

TEST_P(CorruptVehicleFileTest, FailsNamingFileAndField) {
  TempDir dir;
  const std::string path = dir.Write("golf_cart.yaml", GetParam().contents);
  Result<CatalogEntry> entry = LoadVehicleFile(path);
  ASSERT_FALSE(entry.ok()) << GetParam().name;
  EXPECT_EQ(entry.error().where.rfind(path, 0), 0u) << entry.error().Message();
  EXPECT_NE(entry.error().Message().find(GetParam().expected), std::string::npos)
      << GetParam().name << ": " << entry.error().Message();
}

INSTANTIATE_TEST_SUITE_P(
    Files, CorruptVehicleFileTest,
    ::testing::Values(
        Corruption{"missing_field", WithFigure("wheelbase", ""),
                   "missing figure 'figures.wheelbase'"},
        Corruption{"wrong_unit_kind",
                   WithFigure("wheelbase", "wheelbase: {value: 65.5, unit: deg, source: \"x\"}"),
                   "figures.wheelbase: unit 'deg' is not a length unit (m, mm, in, ft)"},
        Corruption{"unknown_unit",
                   WithFigure("length", "length: {value: 2.3, unit: yards, source: \"x\"}"),
                   "unit 'yards' is not a length unit"},
        Corruption{"millimetres_as_metres",
                   WithFigure("length", "length: {value: 2320, unit: m, source: \"x\"}"),
                   "figures.length = 2320 m is outside [1.5, 6] m (wrong unit?)"},
        Corruption{"not_a_number",
                   WithFigure("width", "width: {value: wide, unit: m, source: \"x\"}"),
                   "figures.width: value 'wide' is not a finite number"},
        Corruption{"no_provenance", WithFigure("width", "width: {value: 1.2, unit: m}"),
                   "needs exactly one of 'source'"},
        Corruption{"both_provenances",
                   WithFigure("width", "width: {value: 1.2, unit: m, source: a, estimated: b}"),
                   "needs exactly one of 'source'"},
        Corruption{"wheelbase_longer_than_vehicle",
                   WithFigure("wheelbase", "wheelbase: {value: 2.5, unit: m, source: \"x\"}"),
                   "figures.wheelbase: wheelbase + tyre diameter"},
        Corruption{"seat_below_floor",
                   WithFigure("seat_height", "seat_height: {value: 0.35, unit: m, source: \"x\"}"),
                   "figures.seat_height: the seat cushion (top 0.35 m) is not above the floor"},
        Corruption{"wheel_inside_dashboard",
                   WithFigure("steering_wheel_setback",
                              "steering_wheel_setback: {value: 0.06, unit: m, source: \"x\"}"),
                   "figures.steering_wheel_setback: the steering wheel reaches into the dashboard"},
        Corruption{"fractional_count",
                   WithFigure("steering_spokes",
                              "steering_spokes: {value: 2.5, unit: count, "
                              "source: \"x\"}"),
                   "is not a whole number"},
        Corruption{"unknown_figure", WithFigure("width", "widht: {value: 1.2, unit: m, source: x}"),
                   "unknown figure 'figures.widht'"},
        Corruption{"duplicate_figure",
                   WithFigure("width",
                              "width: {value: 1.2, unit: m, source: x}\n  width: {value: "
                              "1.2, unit: m, source: x}"),
                   "figures.width appears twice"},
        Corruption{"bad_drive", ReplaceLine(GolfCartText(), "drive: ", "drive: centre"),
                   "drive must be 'left' or 'right'"},
        Corruption{"unknown_top_key", GolfCartText() + "colour: red\n", "unknown key 'colour'"},
        Corruption{"empty", "", "must be a YAML mapping"},
        Corruption{"not_yaml", "figures: {length: [1, 2\n", "not valid YAML"},
        Corruption{"non_utf8", std::string("name: \xff\xfe\x00golf", 14), "not valid YAML"}),
    [](const ::testing::TestParamInfo<Corruption>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(VehicleSpecTest, EveryCatalogFilePasses) {
  Result<std::vector<CatalogEntry>> catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok()) << catalog.error().Message();
  ASSERT_EQ(catalog.value().size(), 8u);
  for (const CatalogEntry& entry : catalog.value()) {
    EXPECT_EQ(entry.provenance.size(), ListFigures().size()) << entry.path;
    EXPECT_TRUE(CheckGeometry(entry.spec).ok()) << entry.path;
  }
}

// A corrupted copy of every catalog file fails with the message for what was broken.
TEST(VehicleSpecTest, CorruptedCopiesOfEveryCatalogFileFail) {
  Result<std::vector<CatalogEntry>> catalog = LoadCatalog(DefaultCatalogDirectory());
  ASSERT_TRUE(catalog.ok()) << catalog.error().Message();
  for (const CatalogEntry& entry : catalog.value()) {
    TempDir dir;
    const std::string text = testing::ReadFile(entry.path);
    const std::string dropped = ReplaceLine(text, "  floor_length: ", "");
    Result<CatalogEntry> missing = LoadVehicleFile(dir.Write("a.yaml", dropped));
    ASSERT_FALSE(missing.ok()) << entry.path;
    EXPECT_NE(missing.error().what.find("missing figure 'figures.floor_length'"),
              std::string::npos);

    const double below_floor = entry.spec.floor_height - 0.01;
    const std::string sunk = ReplaceLine(
        text, "  seat_height: ",
        "  seat_height: {value: " + std::to_string(below_floor) + ", unit: m, estimated: x}");
    Result<CatalogEntry> seat = LoadVehicleFile(dir.Write("b.yaml", sunk));
    ASSERT_FALSE(seat.ok()) << entry.path;
    EXPECT_NE(seat.error().what.find("figures.seat_height: the seat cushion"), std::string::npos)
        << seat.error().Message();
  }
}

TEST(VehicleSpecTest, UnitsAreConverted) {
  Result<CatalogEntry> cart = LoadVehicleFile(DefaultCatalogDirectory() + "/golf_cart.yaml");
  ASSERT_TRUE(cart.ok()) << cart.error().Message();
  EXPECT_NEAR(cart.value().spec.length, 91.5 * 0.0254, 1e-12);
  EXPECT_NEAR(cart.value().spec.steering_wheel_tilt, 50 * 3.14159265358979 / 180, 1e-9);
  EXPECT_EQ(cart.value().spec.steering_spokes, 3);
  EXPECT_FALSE(cart.value().provenance.at("wheelbase").estimated);
  EXPECT_TRUE(cart.value().provenance.at("track").estimated);
}

}  // namespace
}  // namespace ingress::models

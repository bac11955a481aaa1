// The bad-input suite: for every file ingress reads, broken copies of a good
// one. Each must be refused by its reader with an error that names the file and says what is
// wrong; where the ingress command reads the file, the command must exit 1 (the documented "bad
// input file" code) with that message, without crashing or hanging. The sanitizer pass of
// `tools/run test` runs this suite too, so a leak or an invalid read on any of them fails it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "models/catalog.h"
#include "models/urdf.h"
#include "models/vehicle_geometry.h"
#include "models/vehicle_spec.h"
#include "models/vehicle_truth.h"
#include "perception/cloud_io.h"
#include "perception/config.h"
#include "scenarios/gates.h"
#include "scenarios/results_file.h"
#include "scenarios/scenario.h"
#include "tests/robustness/bad_file.h"
#include "tests/support/catalog.h"
#include "tests/support/ingress_command.h"
#include "tests/support/temp_dir.h"
#include "tools/perceive_view.h"

namespace ingress {
namespace {

using testing::BadFile;
using testing::CommonBreakages;
using testing::ContainsIgnoringCase;
using testing::Replaced;
using testing::TempDir;

// Generous for a command that only reads a file and fails, even under the sanitizers.
constexpr int kCommandTimeLimitSeconds = 60;

// How a format is read: by its library reader (the error it returns, or nothing when it
// accepted the file), and by the ingress command, given as its arguments with {} for the file
// ("" when no command reads this format).
struct Reader {
  std::function<std::optional<Error>(const std::string& path)> read;
  std::string command;
};

template <typename T>
std::optional<Error> ErrorOf(const Result<T>& result) {
  if (result.ok()) return std::nullopt;
  return result.error();
}

std::string WithFile(std::string command, const std::string& path) {
  return Replaced(command, "{}", path);
}

// The reader's error names the file and says what is wrong.
void ExpectReaderRefuses(const std::optional<Error>& error, const std::string& path,
                         const BadFile& bad) {
  ASSERT_TRUE(error.has_value()) << "accepted";
  EXPECT_TRUE(ContainsIgnoringCase(error->Message(), path)) << error->Message();
  EXPECT_TRUE(ContainsIgnoringCase(error->Message(), bad.says))
      << error->Message() << "\n  should say: " << bad.says;
}

// `ingress ARGS` exits 1 within the time limit, naming the file and what is wrong, no crash.
void ExpectCommandRefuses(const std::string& args, const std::string& path, const BadFile& bad) {
  const testing::CommandRun run = testing::Ingress(args, kCommandTimeLimitSeconds);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_TRUE(ContainsIgnoringCase(run.err, path)) << run.err;
  EXPECT_TRUE(ContainsIgnoringCase(run.err, bad.says)) << run.err;
  EXPECT_FALSE(testing::LooksLikeACrash(run.err)) << run.err;
}

void ExpectEveryOneRefused(const std::vector<BadFile>& cases, const std::string& extension,
                           const Reader& reader) {
  TempDir dir;
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name + extension);
    const std::string path = dir.Write(bad.name + extension, bad.bytes);
    if (!bad.only_the_command_knows) {
      ASSERT_NO_FATAL_FAILURE(ExpectReaderRefuses(reader.read(path), path, bad));
    }
    if (!reader.command.empty()) ExpectCommandRefuses(WithFile(reader.command, path), path, bad);
  }
}

// --- PCD -----------------------------------------------------------------------------------------

std::string PcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                      const std::string& count, const std::string& width, const std::string& points,
                      const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         size + "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + width +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
}

std::string GoodAsciiPcd() {
  return PcdHeader("x y z", "4 4 4", "F F F", "1 1 1", "4", "4", "ascii") +
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
}

std::vector<BadFile> BadPcdFiles() {
  const std::string good = GoodAsciiPcd();
  std::vector<BadFile> cases =
      CommonBreakages(good, "FIELDS x y", "empty", "header", "not a PCD file");
  const std::string binary_header =
      PcdHeader("x y z", "4 4 4", "F F F", "1 1 1", "4", "4", "binary");
  cases.insert(
      cases.end(),
      {
          {"wrong_magic", "PNG\r\n" + good.substr(good.find("VERSION")), "not a PCD file"},
          {"unsigned_fields", Replaced(good, "TYPE F F F", "TYPE U U U"), "ingress reads F 4"},
          {"double_fields", Replaced(good, "SIZE 4 4 4", "SIZE 8 8 8"), "ingress reads F 4"},
          {"no_z_field",
           PcdHeader("x y", "4 4", "F F", "1 1", "4", "4", "ascii") + "0 0\n1 0\n0 1\n0 0\n", "z"},
          {"fewer_rows_than_points", Replaced(good, "0 0 1\n", ""), "rows"},
          {"width_times_height_not_points", Replaced(good, "WIDTH 4", "WIDTH 3"), "WIDTH"},
          {"negative_points",
           Replaced(Replaced(good, "POINTS 4", "POINTS -4"), "WIDTH 4", "WIDTH -4"), "POINTS"},
          {"huge_ascii_points",
           Replaced(Replaced(good, "POINTS 4", "POINTS 4000000000"), "WIDTH 4", "WIDTH 4000000000"),
           "POINTS"},
          {"huge_binary_points",
           Replaced(Replaced(binary_header, "POINTS 4", "POINTS 1000000000"), "WIDTH 4",
                    "WIDTH 1000000000") +
               std::string(48, '\0'),
           "bytes"},
          {"binary_body_cut", binary_header + std::string(20, '\0'), "bytes"},
          {"compressed_body_garbage",
           Replaced(binary_header, "DATA binary", "DATA binary_compressed") +
               std::string("\x10\x00\x00\x00\x30\x00\x00\x00garbage!garbage!", 24),
           "compress"},
          {"unknown_data_kind", Replaced(good, "DATA ascii", "DATA jpeg"), "DATA"},
          {"word_in_body", Replaced(good, "1 0 0\n", "1 zero 0\n"), "number"},
          {"non_utf8_field_name", Replaced(good, "FIELDS x y z", "FIELDS x y \xff\xfe"), "z"},
          {"counts_mismatch", Replaced(good, "COUNT 1 1 1", "COUNT 1 1"), "COUNT"},
      });
  return cases;
}

TEST(BadInputFiles, PcdCloudsAreRefusedByTheReaderAndTheCommand) {
  ExpectEveryOneRefused(
      BadPcdFiles(), ".pcd",
      {[](const std::string& path) { return ErrorOf(perception::ReadPcdXyz(path)); },
       "perceive {}"});
}

// Clouds a PCD reader accepts but that hold nothing to perceive: the command says so.
TEST(BadInputFiles, PcdCloudsWithoutFinitePointsAreExplainedByTheCommand) {
  TempDir dir;
  const std::vector<BadFile> cases = {
      {"all_nan",
       Replaced(GoodAsciiPcd(), "0 0 0\n1 0 0\n0 1 0\n0 0 1\n",
                "nan nan nan\nnan 0 0\n0 nan 0\n0 0 nan\n"),
       "no finite points"},
      {"all_inf",
       Replaced(GoodAsciiPcd(), "0 0 0\n1 0 0\n0 1 0\n0 0 1\n",
                "inf inf inf\n-inf 0 0\n0 inf 0\n0 0 -inf\n"),
       "no finite points"},
      {"no_points", PcdHeader("x y z", "4 4 4", "F F F", "1 1 1", "0", "0", "ascii"),
       "no finite points"},
  };
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string path = dir.Write(bad.name + ".pcd", bad.bytes);
    ASSERT_TRUE(perception::ReadPcdXyz(path).ok());
    ExpectCommandRefuses("perceive " + path, path, bad);
  }
}

// --- YAML: the perception configuration ---------------------------------------------------------

// A cloud the reader takes but perception cannot use: one line on stderr, ours.
TEST(BadInputFiles, PerceiveOnThreePointsSaysOneLine) {
  TempDir dir;
  const std::string path =
      dir.Write("three.pcd", PcdHeader("x y z", "4 4 4", "F F F", "1 1 1", "3", "3", "ascii") +
                                 "0 0 0\n1 0 0\n0 1 0\n");
  const testing::CommandRun run = testing::Ingress("perceive " + path, kCommandTimeLimitSeconds);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(ContainsIgnoringCase(run.err, path)) << run.err;
}

TEST(BadInputFiles, ConfigurationFilesAreRefusedNamingTheKey) {
  const std::string good =
      "# tuned for the golf cart\nfloor:\n  z_min: 0.15\n  z_max: 0.40\nwheel:\n  "
      "particles: 200\nvehicle:\n  length_min: 1.8\n";
  ASSERT_TRUE(perception::ParseConfigYaml(good, "good.yaml").ok());
  const std::vector<BadFile> cases = {
      {"empty", "", "empty"},
      {"comments_only", "# nothing here\n", "empty"},
      {"truncated", "floor:\n  z_min: [0.15,", "not valid YAML"},
      {"not_utf8", Replaced(good, "z_max", "z_\xff\xfe"), "unknown key"},
      {"binary_noise", std::string("\x01\x02\x00\x7f\xfe\xff", 6), "not valid YAML"},
      {"unknown_group", good + "floor_typo:\n  z_max: 0.4\n", "floor_typo"},
      {"unknown_key", Replaced(good, "z_max", "z_maxx"), "z_maxx"},
      {"nan_value", Replaced(good, "0.40", ".nan"), "floor.z_max"},
      {"inf_value", Replaced(good, "0.40", ".inf"), "floor.z_max"},
      {"word_for_number", Replaced(good, "0.40", "high"), "high"},
      {"negative_height", Replaced(good, "0.15", "-0.15"), "floor.z_min"},
      {"millimetres", Replaced(good, "0.40", "400"), "floor.z_max"},
      {"map_for_number", Replaced(good, "200", "{a: 1}"), "wheel.particles"},
      {"fraction_for_count", Replaced(good, "200", "20.5"), "wheel.particles"},
      {"huge_count", Replaced(good, "200", "4000000000"), "wheel.particles"},
      {"list_at_the_top", "- floor\n- wheel\n", "mapping"},
  };
  ExpectEveryOneRefused(
      cases, ".yaml",
      {[](const std::string& path) { return ErrorOf(perception::LoadConfigFile(path)); },
       "config dump --config {}"});
}

// --- YAML: scenarios ----------------------------------------------------------------------------

std::string GoodScenario() {
  return "name: robust\nseed: 3\ncount: 2\nvehicles: [golf_cart]\njitter: 0.05\n"
         "pose:\n  x: [-0.5, 0.5]\n  yaw_deg: [0, 360]\nground:\n  kind: tilted\n  tilt_deg: [0, "
         "4]\n"
         "clutter:\n  count: [0, 3]\nwalkaround:\n  frames: 20\nsensors: [xtion]\n"
         "views:\n  presets: [PassengerMid]\n  random: 1\n  standoff: [0.5, 1.2]\n"
         "gates:\n  - metric: registered\n    statistic: rate\n    min: 0.9\n";
}

TEST(BadInputFiles, ScenarioFilesAreRefusedBeforeAnythingRuns) {
  const std::string good = GoodScenario();
  {
    const auto parsed = scenarios::ParseScenarioYaml(good, "good.yaml", ".");
    ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  }
  const std::vector<BadFile> cases = {
      {"empty", "", "empty"},
      {"truncated", good.substr(0, good.find("[-0.5,") + 6), "not valid YAML"},
      {"not_utf8", Replaced(good, "vehicles", "vehicl\xff\xfe"), "unknown key"},
      {"binary_noise", std::string("\x01\x02\x00\x7f\xfe\xff", 6), "not valid YAML"},
      {"unknown_key", good + "vehicle: golf_cart\n", "vehicle"},
      {"unknown_vehicle", Replaced(good, "[golf_cart]", "[golf_kart]"), "golf_kart", true},
      {"nan_jitter", Replaced(good, "0.05", ".nan"), "jitter"},
      {"inf_seed", Replaced(good, "seed: 3", "seed: .inf"), "seed"},
      {"negative_count", Replaced(good, "count: 2", "count: -2"), "count"},
      {"huge_count", Replaced(good, "count: 2", "count: 100000000000"), "count"},
      {"absurd_standoff", Replaced(good, "[0.5, 1.2]", "[500, 1200]"), "standoff"},
      {"reversed_range", Replaced(good, "[-0.5, 0.5]", "[0.5, -0.5]"), "x"},
      {"word_for_number", Replaced(good, "frames: 20", "frames: many"), "frames"},
      {"unknown_sensor", Replaced(good, "[xtion]", "[kinect]"), "kinect"},
      {"unknown_view", Replaced(good, "[PassengerMid]", "[Roof]"), "Roof"},
      {"unknown_ground", Replaced(good, "kind: tilted", "kind: icy"), "icy"},
      {"slope_too_steep", Replaced(good, "[0, 4]", "[0, 80]"), "tilt_deg"},
      {"gate_unknown_metric", Replaced(good, "metric: registered", "metric: happiness"),
       "happiness"},
      {"gate_without_bound", Replaced(good, "    min: 0.9\n", ""), "gate"},
      {"list_at_the_top", "- name\n- seed\n", "mapping"},
      // An alias bomb (YAML's "billion laughs"): nine levels of nine references each.
      {"alias_bomb",
       "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
       "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
       "vehicles: [*d, *d, *d, *d, *d, *d, *d, *d, *d]\n",
       "unknown key"},
  };
  TempDir out;
  ExpectEveryOneRefused(
      cases, ".yaml",
      {[](const std::string& path) { return ErrorOf(scenarios::LoadScenario(path)); },
       "run {} --out " + out.File("batch")});
  EXPECT_FALSE(std::filesystem::exists(out.File("batch") + "/scenes")) << "a bad scenario ran";
}

TEST(BadInputFiles, GateFilesAreRefusedNamingTheGate) {
  const std::string good =
      "gates:\n  - metric: floor_height_error_m\n    statistic: max\n    sensor: views\n"
      "    max: 0.01\n";
  {
    const auto parsed = scenarios::ParseGatesYaml(good, "good.yaml");
    ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  }
  const std::vector<BadFile> cases = {
      {"empty", "", "empty"},
      {"truncated", "gates:\n  - metric: [floor", "not valid YAML"},
      {"binary_noise", std::string("\x01\x02\x00\x7f\xfe\xff", 6), "not valid YAML"},
      {"not_a_list", "gates: floor_height_error_m\n", "gates"},
      {"unknown_statistic", Replaced(good, "statistic: max", "statistic: mode"), "mode"},
      {"unknown_sensor", Replaced(good, "sensor: views", "sensor: lidar"), "lidar"},
      {"nan_bound", Replaced(good, "0.01", ".nan"), "max"},
      {"word_bound", Replaced(good, "0.01", "small"), "small"},
      {"unknown_key", Replaced(good, "    max: 0.01", "    maxi: 0.01"), "maxi"},
  };
  ExpectEveryOneRefused(
      cases, ".yaml",
      {[](const std::string& path) { return ErrorOf(scenarios::LoadGates(path)); }, ""});
}

// --- YAML: vehicle spec files -------------------------------------------------------------------

TEST(BadInputFiles, VehicleFilesAreRefusedNamingTheFigure) {
  const std::string good = testing::ReadFile(models::DefaultCatalogDirectory() + "/golf_cart.yaml");
  ASSERT_FALSE(good.empty());
  const std::string length = "length: {value: 91.5, unit: in";
  const std::vector<BadFile> cases = {
      {"empty", "", "empty"},
      {"truncated", good.substr(0, good.find("{value: 47.25") + 8), "not valid YAML"},
      {"not_utf8", Replaced(good, "wheelbase", "wheelb\xff\xfe"), "wheelb"},
      {"binary_noise", std::string("\x01\x02\x00\x7f\xfe\xff", 6), "not valid YAML"},
      {"unknown_figure", Replaced(good, "wheelbase:", "wheel_base:"), "wheel_base"},
      {"missing_figure", Replaced(good, "  track: {value: 0.88, unit: m,", "  # "), "track"},
      {"negative_length", Replaced(good, length, "length: {value: -91.5, unit: in"), "length"},
      {"nan_length", Replaced(good, length, "length: {value: .nan, unit: in"), "length"},
      {"inf_length", Replaced(good, length, "length: {value: .inf, unit: in"), "length"},
      {"word_length", Replaced(good, length, "length: {value: long, unit: in"), "length"},
      {"unknown_unit", Replaced(good, length, "length: {value: 91.5, unit: furlong"), "furlong"},
      {"millimetres_as_metres", Replaced(good, length, "length: {value: 2324, unit: m"), "length"},
      {"zero_wheel", Replaced(good, "{value: 0.346, unit: m", "{value: 0, unit: m"),
       "steering_wheel_diameter"},
      {"fractional_pedals", Replaced(good, "{value: 2, unit: count", "{value: 2.5, unit: count"),
       "pedal_count"},
      {"unknown_drive", Replaced(good, "drive: left", "drive: middle"), "middle"},
      {"no_provenance",
       Replaced(good, "{value: 65.5, unit: in, source:", "{value: 65.5, unit: in, x:"),
       "wheelbase"},
      {"list_at_the_top", "- length\n- width\n", "mapping"},
  };
  TempDir out;
  ExpectEveryOneRefused(
      cases, ".yaml",
      {[](const std::string& path) { return ErrorOf(models::LoadVehicleFile(path)); },
       "model {} --out " + out.File("model")});
}

// --- URDF ---------------------------------------------------------------------------------------

TEST(BadInputFiles, UrdfFilesAreRefusedNamingTheLink) {
  const std::string good =
      models::VehicleToUrdf(models::BuildVehicle(testing::CatalogSpec("golf_cart")));
  {
    TempDir dir;
    ASSERT_TRUE(models::ReadUrdfLinks(dir.Write("good.urdf", good)).ok());
  }
  const auto first_box = good.find("<box size=\"");
  ASSERT_NE(first_box, std::string::npos);
  const std::string box = good.substr(first_box, good.find("/>", first_box) - first_box);
  std::vector<BadFile> cases = CommonBreakages(good, "<link name=", "empty", "parse", "parse");
  cases.insert(
      cases.end(),
      {
          {"not_xml", "robot name=golf_cart\n", "parse"},
          {"no_robot", "<?xml version=\"1.0\"?>\n<vehicle name=\"x\"/>\n", "parse"},
          {"nan_origin", Replaced(good, "<origin xyz=\"0.83185", "<origin xyz=\"nan"), "nan"},
          {"word_in_size", Replaced(good, box, "<box size=\"wide 1 1\""), "parse"},
          {"negative_box", Replaced(good, box, "<box size=\"-1 1 1\""), "size"},
          {"nan_box", Replaced(good, box, "<box size=\"nan 1 1\""), "nan"},
          {"joint_to_nowhere", Replaced(good, "<child link=\"", "<child link=\"no_such_link_"),
           "parse"},
      });
  ExpectEveryOneRefused(
      cases, ".urdf",
      {[](const std::string& path) { return ErrorOf(models::ReadUrdfLinks(path)); }, ""});
}

// --- JSON: truth, head reports, scene results ---------------------------------------------------

TEST(BadInputFiles, TruthFilesAreRefusedNamingTheField) {
  const std::string good =
      models::TruthToJson(models::ComputeTruth(testing::CatalogSpec("golf_cart")));
  const auto radius_at = good.find("\"radius\": ");
  ASSERT_NE(radius_at, std::string::npos);
  const std::string radius =
      good.substr(radius_at, good.find_first_of(",\n", radius_at) - radius_at);
  std::vector<BadFile> cases = CommonBreakages(good, "\"floor\"", "JSON", "JSON", "JSON");
  cases.insert(
      cases.end(),
      {
          {"not_truth", "{\"format\": \"ingress.scene\"}", "not an ingress truth file"},
          {"nan_radius", Replaced(good, radius, "\"radius\": NaN"), "JSON"},
          {"string_radius", Replaced(good, radius, "\"radius\": \"big\""), "steering_wheel.radius"},
          {"negative_radius", Replaced(good, radius, "\"radius\": -0.17"), "steering_wheel.radius"},
          {"huge_radius", Replaced(good, radius, "\"radius\": 1e300"), "steering_wheel.radius"},
          {"no_floor_height", Replaced(good, "\"height\"", "\"heigth\""), "floor.height"},
          {"array_at_the_top", "[1, 2, 3]", "not an ingress truth file"},
      });
  ExpectEveryOneRefused(
      cases, ".json",
      {[](const std::string& path) { return ErrorOf(models::ReadTruthFile(path)); }, ""});
}

// A view and a model cloud the head-report cases can be given with; the report is read first.
TEST(BadInputFiles, HeadReportsAreRefusedNamingTheField) {
  TempDir clouds;
  const std::string cloud = clouds.Write("cloud.pcd", GoodAsciiPcd());
  const std::string good = "{\"reported_head\": {\"height\": 1.40, \"pitch\": 0.6, \"roll\": 0.0}}";
  std::vector<BadFile> cases = CommonBreakages(good, "\"height\"", "JSON", "JSON", "JSON");
  cases.insert(
      cases.end(),
      {
          {"no_report", "{\"view\": \"PassengerMid\"}", "reported_head"},
          {"string_height", Replaced(good, "1.40", "\"tall\""), "reported_head.height"},
          {"no_pitch", Replaced(good, "\"pitch\"", "\"pitsch\""), "reported_head.pitch"},
          {"millimetres", Replaced(good, "1.40", "1400"), "reported_head.height"},
          {"negative_height", Replaced(good, "1.40", "-1.40"), "reported_head.height"},
          {"degrees_for_radians", Replaced(good, "0.6", "35"), "reported_head.pitch"},
          {"huge_roll", Replaced(good, "\"roll\": 0.0", "\"roll\": 1e308"), "reported_head.roll"},
      });
  ExpectEveryOneRefused(
      cases, ".json",
      {[](const std::string& path) { return ErrorOf(tools::ReadHeadReport(path)); },
       "perceive " + cloud + " --model " + cloud + " --head-report {}"});
}

TEST(BadInputFiles, SceneResultsAreRefusedByTheReportNamingTheRow) {
  const std::string good =
      "{\"format\": \"ingress.results\", \"version\": 1, \"rows\": [{\"scene\": \"scene_0000\", "
      "\"vehicle\": \"golf_cart\", \"source\": \"model\", \"sensor\": \"xtion\", "
      "\"metrics\": {\"vehicle_found\": 1}}]}";
  std::vector<BadFile> cases = CommonBreakages(good, "\"rows\"", "JSON", "JSON", "JSON");
  cases.insert(
      cases.end(),
      {
          {"not_results", "{\"format\": \"ingress.truth\"}", "not an ingress results"},
          {"number_format", Replaced(good, "\"ingress.results\"", "7"), "not an ingress results"},
          {"string_version", Replaced(good, "\"version\": 1", "\"version\": \"1\""), "version"},
          {"future_version", Replaced(good, "\"version\": 1", "\"version\": 99"), "version"},
          {"rows_not_a_list", Replaced(good, "\"rows\": [", "\"rows\": {\"a\": ["), "rows"},
          {"unknown_metric", Replaced(good, "vehicle_found", "vehicle_fund"), "vehicle_fund"},
          {"string_metric", Replaced(good, "\"vehicle_found\": 1", "\"vehicle_found\": \"yes\""),
           "rows[0].metrics.vehicle_found"},
          {"number_sensor", Replaced(good, "\"xtion\"", "3"), "rows[0].sensor"},
      });
  // The report reads every scenes/*/results.json of a batch folder: one batch per case.
  TempDir batches;
  TempDir dir;
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string folder = batches.File(bad.name) + "/scenes/scene_0000";
    std::filesystem::create_directories(folder);
    const std::string path = folder + "/results.json";
    {
      std::ofstream out(path, std::ios::binary);
      out << bad.bytes;
    }
    ASSERT_NO_FATAL_FAILURE(
        ExpectReaderRefuses(ErrorOf(scenarios::ReadSceneResults(path)), path, bad));
    ExpectCommandRefuses("report " + batches.File(bad.name) + " --out " + dir.File(bad.name), path,
                         bad);
  }
}

}  // namespace
}  // namespace ingress

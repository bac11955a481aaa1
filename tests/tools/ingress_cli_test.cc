// The ingress command as a script sees it: exit codes, stdout, stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "models/vehicle_truth.h"
#include "perception/cloud_io.h"
#include "perception/heightmap_png.h"
#include "tests/support/ingress_command.h"
#include "tests/support/random_cloud.h"
#include "tests/support/temp_dir.h"

namespace ingress {
namespace {

using testing::CommandRun;
using testing::Ingress;
using testing::TempDir;

TEST(IngressCliTest, HelpOnEveryLevel) {
  for (const char* args : {"--help", "config --help", "config dump --help", "cloud --help",
                           "cloud info --help", "cloud convert --help", "heightmap --help"}) {
    const CommandRun run = Ingress(args);
    EXPECT_EQ(run.exit_code, 0) << args;
    EXPECT_NE(run.out.find("Usage:"), std::string::npos) << args << "\n" << run.out;
  }
  EXPECT_NE(Ingress("--help").out.find("Exit codes: 0 ok, 1"), std::string::npos);
}

TEST(IngressCliTest, Version) {
  const CommandRun run = Ingress("--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("ingress ", 0), 0u) << run.out;
}

TEST(IngressCliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(Ingress("").exit_code, 2);
  EXPECT_EQ(Ingress("frobnicate").exit_code, 2);
  EXPECT_EQ(Ingress("config").exit_code, 2);
  EXPECT_EQ(Ingress("config dump --no-such-flag").exit_code, 2);
  EXPECT_EQ(Ingress("cloud info").exit_code, 2);
}

TEST(IngressCliTest, ConfigDumpPrintsYamlThatReadsBack) {
  const CommandRun run = Ingress("config dump");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("floor:\n"), std::string::npos);
  EXPECT_NE(run.out.find("  z_max: 0.5  #"), std::string::npos) << run.out;
  TempDir dir;
  const std::string file = dir.Write("dumped.yaml", run.out);
  const CommandRun again = Ingress("config dump --config " + file);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, run.out);
}

TEST(IngressCliTest, SetOverridesAKey) {
  const CommandRun run = Ingress("config dump --set floor.z_max=0.45 --set wheel.tilt_min_deg=25");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("  z_max: 0.45  #"), std::string::npos);
  EXPECT_NE(run.out.find("  tilt_min_deg: 25  #"), std::string::npos);
}

TEST(IngressCliTest, BadSetExitsTwoNamingTheKey) {
  CommandRun run = Ingress("config dump --set floor.z_max=abc");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("floor.z_max"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("'abc'"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
  run = Ingress("config dump --set floor.z_min=0.9");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("floor.z_min = 0.9 must be below floor.z_max"), std::string::npos)
      << run.err;
}

TEST(IngressCliTest, BadConfigFileExitsOneNamingFileAndLine) {
  TempDir dir;
  const std::string file = dir.Write("bad.yaml", "floor:\n  z_max: 0.3\n  bogus: 1\n");
  const CommandRun run = Ingress("config dump --config " + file);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(file + ":3: unknown key 'floor.bogus'"), std::string::npos) << run.err;
}

TEST(IngressCliTest, CloudInfoConvertAndHeightmap) {
  TempDir dir;
  auto cloud = testing::RandomCloud(5000, {-1, -0.5f, 0, 1, 0.5f, 1.2f}, 3);
  cloud.sensor_origin_ = Eigen::Vector4f(0.5f, 0.25f, 1.4f, 0.0f);
  const std::string pcd = dir.File("scene.pcd");
  ASSERT_TRUE(perception::WritePcd(pcd, cloud).ok());

  CommandRun run = Ingress("cloud info " + pcd);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("points: 5000\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("viewpoint: [0.5, 0.25, 1.4, 1, 0, 0, 0]"), std::string::npos) << run.out;

  const std::string ascii = dir.File("scene_ascii.pcd");
  run = Ingress("cloud convert " + pcd + " " + ascii + " --encoding ascii");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(Ingress("cloud info " + ascii).out.find("encoding: ascii"), std::string::npos);

  run = Ingress("heightmap " + pcd + " --data " + dir.File("h.png") + " --figure " +
                dir.File("f.png") + " --set heightmap.resolution=0.05");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("resolution_m: 0.05"), std::string::npos) << run.out;
  auto heightmap = perception::ReadHeightmapPng16(dir.File("h.png"));
  ASSERT_TRUE(heightmap.ok()) << heightmap.error().Message();
  EXPECT_EQ(heightmap.value().cols(), 40);
  EXPECT_EQ(heightmap.value().rows(), 20);
  EXPECT_TRUE(std::filesystem::exists(dir.File("f.png")));
}

TEST(IngressCliTest, BadCloudFilesExitOneNamingTheFile) {
  TempDir dir;
  CommandRun run = Ingress("cloud info " + dir.File("missing.pcd"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(dir.File("missing.pcd") + ": no such file"), std::string::npos) << run.err;
  const std::string junk = dir.Write("junk.pcd", "hello world\n");
  run = Ingress("heightmap " + junk + " --data " + dir.File("h.png"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(junk + ": not a PCD file"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("h.png")));
}

TEST(IngressCliTest, VehiclesListsTheCatalog) {
  const CommandRun run = Ingress("vehicles --bounds");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* name :
       {"golf_cart", "polaris_ranger_ev", "honda_big_red", "deere_r_gator", "kawasaki_mule_4000",
        "cushman_hauler_800", "deere_gator_hpx", "bobcat_4200"}) {
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
  }
  EXPECT_NE(run.out.find("golf_cart            2.324     1.200     1.664     0.280*"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("length:       [2.0917, 3.8170] m"), std::string::npos) << run.out;
}

TEST(IngressCliTest, ConfigDefaultsCarryTheCatalogBounds) {
  const CommandRun run = Ingress("config dump");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("  length_min: 2.09169  #"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  length_max: 3.817  #"), std::string::npos) << run.out;
}

TEST(IngressCliTest, ModelWritesTheVehicleFiles) {
  TempDir dir;
  CommandRun run = Ingress("model golf_cart --out " + dir.File("cart") + " --figure");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"vehicle.urdf", "world.xml", "truth.json", "figure.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.File("cart") + "/" + file)) << file;
  }
  auto truth = models::ReadTruthFile(dir.File("cart") + "/truth.json");
  ASSERT_TRUE(truth.ok()) << truth.error().Message();
  EXPECT_EQ(truth.value().vehicle, "golf_cart");
  EXPECT_EQ(truth.value().drive, models::DriveSide::kLeft);

  run = Ingress("model honda_big_red --out " + dir.File("red") + " --rhd --jitter 0.05 --seed 9");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  truth = models::ReadTruthFile(dir.File("red") + "/truth.json");
  ASSERT_TRUE(truth.ok());
  EXPECT_EQ(truth.value().drive, models::DriveSide::kRight);
  EXPECT_LT(truth.value().steering_wheel.centre.y(), 0);
  EXPECT_NE(truth.value().footprint.length, 2.913) << "jittered";
}

TEST(IngressCliTest, ModelErrors) {
  TempDir dir;
  CommandRun run = Ingress("model tractor --out " + dir.File("x"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("tractor: no such vehicle in the catalog (known: "), std::string::npos)
      << run.err;
  run = Ingress("model golf_cart --out " + dir.File("x") + " --jitter 0.5");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--jitter"), std::string::npos) << run.err;
  run = Ingress("model golf_cart");
  EXPECT_EQ(run.exit_code, 2);
  const std::string bad = dir.Write("bad.yaml", "name: x\n");
  run = Ingress("model " + bad + " --out " + dir.File("y"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(bad), std::string::npos) << run.err;
}

// The golf cart as meshes and imported back: the same truth, a URDF check_urdf passes, a figure;
// a label off the model is refused naming the field, with the documented exit code (the model
// then taken from the labels' `model:`).
TEST(IngressCliTest, ModelAsMeshThenImportGivesTheSameTruth) {
  TempDir dir;
  const std::string mesh = dir.File("mesh"), imported = dir.File("imported");
  CommandRun run = Ingress("model golf_cart --as-mesh --out " + mesh);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = Ingress("model import " + mesh + "/vehicle.urdf --labels " + mesh + "/labels.yaml --out " +
                imported);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("17 parts, 68604 triangles"), std::string::npos) << run.out;
  for (const char* file :
       {"vehicle.urdf", "world.xml", "truth.json", "figure.png", "meshes/steering_rim_0.stl"}) {
    EXPECT_TRUE(std::filesystem::exists(imported + "/" + file)) << file;
  }
  auto original = models::ReadTruthFile(mesh + "/truth.json");
  auto back = models::ReadTruthFile(imported + "/truth.json");
  ASSERT_TRUE(original.ok() && back.ok());
  EXPECT_NEAR(back.value().floor.height, original.value().floor.height, 1e-6);
  EXPECT_NEAR((back.value().steering_wheel.centre - original.value().steering_wheel.centre).norm(),
              0, 1e-5);
  EXPECT_EQ(std::system(("check_urdf " + imported + "/vehicle.urdf > /dev/null").c_str()), 0);

  std::string labels;
  {
    std::ifstream in(mesh + "/labels.yaml");
    labels.assign(std::istreambuf_iterator<char>(in), {});
  }
  labels.replace(labels.find("centre: ["), 9, "centre: [9, 0, 1] #");
  // Beside the model, so that its `model: vehicle.urdf` names it: no FILE needed.
  const std::string bad = mesh + "/bad_labels.yaml";
  {
    std::ofstream out(bad);
    out << labels;
  }
  run = Ingress("model import --labels " + bad + " --out " + dir.File("x"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(bad + ": steering_wheel.centre at (9.000, 0.000, 1.000) m lies outside"),
            std::string::npos)
      << run.err;
  run = Ingress("model import " + mesh + "/vehicle.urdf --out " + dir.File("x"));
  EXPECT_EQ(run.exit_code, 2);  // --labels is required
}

// A scene folder that PCL's own tools read: pcl_convert_pcd_ascii_binary from pcl-tools rewrites
// each cloud, and the rewritten file holds the same points.
TEST(IngressCliTest, CaptureWritesCloudsPclToolsRead) {
  TempDir dir;
  const std::string out = dir.File("scene");
  CommandRun run = Ingress("capture golf_cart --out " + out + " --view PM --view DS --figures");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* name :
       {"truth.json", "world.xml", "vehicle.urdf", "clouds/PassengerMid.json",
        "clouds/PassengerMid_xtion.pcd", "clouds/PassengerMid_xtion_labels.pcd",
        "clouds/DriverSteering_hokuyo.pcd", "figures/DriverSteering_xtion_depth.png",
        "figures/PassengerMid_hokuyo_sweep.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  for (const char* cloud : {"PassengerMid_xtion.pcd", "DriverSteering_hokuyo.pcd"}) {
    const std::string input = out + "/clouds/" + cloud;
    const std::string ascii = dir.File(std::string("ascii_") + cloud);
    const std::string command =
        "pcl_convert_pcd_ascii_binary " + input + " " + ascii + " 0 >" + dir.File("log") + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << testing::ReadFile(dir.File("log"));
    auto original = perception::ReadPcdXyz(input, {.drop_non_finite = false});
    auto rewritten = perception::ReadPcdXyz(ascii, {.drop_non_finite = false});
    ASSERT_TRUE(original.ok() && rewritten.ok());
    EXPECT_EQ(original.value().cloud.size(), rewritten.value().cloud.size());
    EXPECT_GT(original.value().cloud.size(), 1000u);
  }
  run = Ingress("capture golf_cart --out " + out + " --view Roof");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown view 'Roof'"), std::string::npos) << run.err;
}

// A short walkaround: the fused model PCL's tools read, its trajectory with the drift, the figure,
// and the progress reported on stderr.
TEST(IngressCliTest, CaptureWalkaroundWritesTheFusedModelAndTrajectory) {
  TempDir dir;
  const std::string out = dir.File("scene");
  CommandRun run =
      Ingress("capture golf_cart --out " + out + " --view none --walkaround --frames 6 --figures");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("6/6 frames"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/clouds/PassengerMid_xtion.pcd"));
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/walkaround_heightmap.png"));
  const std::string ascii = dir.File("ascii.pcd");
  const std::string command = "pcl_convert_pcd_ascii_binary " + out + "/clouds/walkaround.pcd " +
                              ascii + " 0 >" + dir.File("log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::ReadFile(dir.File("log"));
  auto model = perception::ReadPcdXyz(ascii);
  ASSERT_TRUE(model.ok()) << model.error().Message();
  EXPECT_GT(model.value().cloud.size(), 1000u);
  const auto trajectory = nlohmann::json::parse(testing::ReadFile(out + "/clouds/walkaround.json"));
  EXPECT_EQ(trajectory["frames"].size(), 6u);
  EXPECT_EQ(trajectory["points"].get<std::size_t>(), model.value().cloud.size());
  EXPECT_TRUE(trajectory["final_drift_m"].contains("tracked"));
  EXPECT_TRUE(trajectory["final_drift_m"].contains("fused"));
  EXPECT_TRUE(trajectory["frames"][0].contains("fused_pose"));
  // Six frames at the default reach of 3 make 6 + 6 + 3 pairs (the opposite frames once), each
  // aligned both ways; the graph uses the alignments that held.
  const int pairs = trajectory["pose_graph_pairs"].get<int>();
  EXPECT_GT(pairs, 0);
  EXPECT_LE(pairs, 30);
  // Where the time went, by stage: every stage ran, the frames' rendering took some.
  for (const char* stage : {"frames", "surface", "tracking", "fusion", "pose_graph", "output"}) {
    ASSERT_TRUE(trajectory["time_ms"].contains(stage)) << stage;
    EXPECT_GE(trajectory["time_ms"][stage].get<double>(), 0) << stage;
  }
  EXPECT_GT(trajectory["time_ms"]["frames"].get<double>(), 0);
}

// A simulated view registered to a simulated walkaround model from the command line, with the
// head pose from the capture's report or given by hand, and the errors a user can make.
TEST(IngressCliTest, PerceiveRegistersAViewToTheModel) {
  TempDir dir;
  const std::string out = dir.File("scene");
  CommandRun run = Ingress("capture golf_cart --out " + out +
                           " --view PM --sensor xtion --walkaround --frames 40");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string view = out + "/clouds/PassengerMid_xtion.pcd";
  const std::string model = out + "/clouds/walkaround.pcd";
  const std::string result = dir.File("view.json");
  run = Ingress("perceive " + view + " --model " + model + " --head-report " + out +
                "/clouds/PassengerMid.json --out " + result + " --figures " + dir.File("figs") +
                " --trimmed " + dir.File("trimmed.pcd"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(testing::ReadFile(result));
  EXPECT_EQ(json["format"], "ingress.perceive.view");
  EXPECT_TRUE(json["ok"].get<bool>());
  const auto& reg = json["registration"];
  EXPECT_NE(reg["status"].get<std::string>(), "not registered");
  EXPECT_GT(reg["peaks"]["best"]["matched_cells"].get<int>(), 0);
  EXPECT_GT(reg["icp"]["fitness"].get<double>(), 0.5);
  EXPECT_EQ(reg["vehicle_from_sensor"].size(), 4u);
  for (const char* name : {"figs/view_trimmed_heightmap.png", "figs/view_registration.png",
                           "figs/vehicle_heightmap.png", "trimmed.pcd"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.File(name))) << name;
  }

  const auto report = nlohmann::json::parse(testing::ReadFile(out + "/clouds/PassengerMid.json"));
  const double height = report["reported_head"]["height"].get<double>();
  const double tilt = report["reported_head"]["pitch"].get<double>() * 180 / M_PI;
  run = Ingress("perceive " + view + " --model " + model + " --head-height " +
                std::to_string(height) + " --head-tilt " + std::to_string(tilt));
  EXPECT_EQ(run.exit_code, 0) << run.err;

  run = Ingress("perceive " + view + " --model " + model);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--head-height"), std::string::npos) << run.err;
  run = Ingress("perceive " + view + " --head-height 1.3 --head-tilt 30");
  EXPECT_EQ(run.exit_code, 2);  // a head pose without a model
  const std::string bad = dir.File("bad.json");
  std::ofstream(bad) << "{\"reported_head\": {\"height\": \"high\"}}";
  run = Ingress("perceive " + view + " --model " + model + " --head-report " + bad);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("reported_head.height"), std::string::npos) << run.err;
}

// A synthetic scene: flat ground and a 2.4 x 1.2 m block (the vehicle) rotated 30 deg; perceive
// finds the block, writes the JSON and the figures, and refuses the same cloud in millimetres.
TEST(IngressCliTest, PerceiveFindsTheVehicleRectangleAndExplainsBadClouds) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> scene;
  const float c = std::cos(0.5236f), s = std::sin(0.5236f);
  for (int i = -200; i <= 200; ++i) {
    for (int j = -200; j <= 200; j += 2) {
      const float x = 0.01f * static_cast<float>(i), y = 0.01f * static_cast<float>(j);
      const float u = c * x + s * y, v = -s * x + c * y;
      const bool block = std::abs(u) <= 1.2f && std::abs(v) <= 0.6f;
      scene.push_back(pcl::PointXYZ(x, y, block ? 0.9f : 0.0f));
    }
  }
  const std::string cloud = dir.File("scene.pcd");
  ASSERT_TRUE(perception::WritePcd(cloud, scene).ok());
  const std::string result = dir.File("result.json");
  CommandRun run = Ingress("perceive " + cloud + " --out " + result + " --figures " +
                           dir.File("figs") + " --trimmed " + dir.File("trimmed.pcd"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(testing::ReadFile(result));
  EXPECT_TRUE(json["ok"].get<bool>());
  const auto& r = json["vehicle"]["rectangle"];
  EXPECT_NEAR(r["x"].get<double>(), 0, 0.03);
  EXPECT_NEAR(r["y"].get<double>(), 0, 0.03);
  EXPECT_NEAR(std::fmod(r["theta_deg"].get<double>(), 180.0), 30, 1.0);
  EXPECT_NEAR(r["length"].get<double>(), 2.4, 0.04);
  EXPECT_NEAR(r["width"].get<double>(), 1.2, 0.04);
  for (const char* name :
       {"figs/scene_heightmap.png", "figs/vehicle_heightmap.png", "trimmed.pcd"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.File(name))) << name;
  }

  for (auto& p : scene) p.getVector3fMap() *= 1000.0f;
  const std::string millimetres = dir.File("mm.pcd");
  ASSERT_TRUE(perception::WritePcd(millimetres, scene).ok());
  run = Ingress("perceive " + millimetres + " --out " + result);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("millimetres"), std::string::npos) << run.err;
  EXPECT_FALSE(nlohmann::json::parse(testing::ReadFile(result))["ok"].get<bool>());
  run = Ingress("perceive " + dir.File("missing.pcd"));
  EXPECT_EQ(run.exit_code, 1);
}

}  // namespace
}  // namespace ingress

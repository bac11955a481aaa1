// ingress cloud: look at and convert PCD files.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "perception/cloud_io.h"
#include "tools/commands.h"
#include "tools/config_options.h"
#include "tools/exit_codes.h"

namespace ingress::tools {
namespace {

const char* EncodingName(perception::PcdEncoding encoding) {
  switch (encoding) {
    case perception::PcdEncoding::kAscii:
      return "ascii";
    case perception::PcdEncoding::kBinary:
      return "binary";
    case perception::PcdEncoding::kBinaryCompressed:
      return "binary_compressed";
  }
  return "?";
}

int PrintInfo(const std::string& path) {
  auto loaded = perception::ReadPcdXyz(path, {.drop_non_finite = false});
  if (!loaded.ok()) {
    PrintError(loaded.error().Message());
    return kExitFailure;
  }
  const pcl::PointCloud<pcl::PointXYZ>& cloud = loaded.value().cloud;
  std::size_t finite = 0;
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const pcl::PointXYZ& p : cloud.points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    ++finite;
    const float xyz[3] = {p.x, p.y, p.z};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], xyz[i]), hi[i] = std::max(hi[i], xyz[i]);
  }
  const Eigen::Vector4f& origin = cloud.sensor_origin_;
  const Eigen::Quaternionf& q = cloud.sensor_orientation_;
  std::cout << "path: " << path << "\n"
            << "encoding: " << EncodingName(loaded.value().encoding) << "\n"
            << "points: " << cloud.size() << "\n"
            << "finite_points: " << finite << "\n"
            << "non_finite_points: " << cloud.size() - finite << "\n"
            << "width: " << cloud.width << "\n"
            << "height: " << cloud.height << "\n"
            << "organized: " << (cloud.height > 1 ? "true" : "false") << "\n"
            << "viewpoint: [" << origin.x() << ", " << origin.y() << ", " << origin.z() << ", "
            << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]\n";
  if (finite > 0) {
    std::cout << "bounds_min: [" << lo[0] << ", " << lo[1] << ", " << lo[2] << "]\n"
              << "bounds_max: [" << hi[0] << ", " << hi[1] << ", " << hi[2] << "]\n";
  }
  return kExitOk;
}

int Convert(const std::string& input, const std::string& output, perception::PcdEncoding encoding) {
  auto loaded = perception::ReadPcdXyz(input, {.drop_non_finite = false});
  if (!loaded.ok()) {
    PrintError(loaded.error().Message());
    return kExitFailure;
  }
  if (Status written = perception::WritePcd(output, loaded.value().cloud, encoding);
      !written.ok()) {
    PrintError(written.error().Message());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void AddCloudCommand(CLI::App& app, int& exit_code) {
  CLI::App* cloud = app.add_subcommand("cloud", "inspect and convert point clouds (PCD)");
  cloud->require_subcommand(1);

  auto info_path = std::make_shared<std::string>();
  CLI::App* info = cloud->add_subcommand(
      "info", "print a PCD file's size, layout, viewpoint and bounds (as YAML)");
  info->add_option("file", *info_path, "the PCD file")->required();
  info->callback([info_path, &exit_code] { exit_code = PrintInfo(*info_path); });

  struct ConvertArgs {
    std::string input, output;
    perception::PcdEncoding encoding = perception::PcdEncoding::kBinary;
  };
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* convert = cloud->add_subcommand(
      "convert", "rewrite a PCD file's x, y, z and viewpoint in another encoding");
  convert->add_option("input", args->input, "the PCD file to read")->required();
  convert->add_option("output", args->output, "the PCD file to write")->required();
  const std::map<std::string, perception::PcdEncoding> encodings = {
      {"ascii", perception::PcdEncoding::kAscii},
      {"binary", perception::PcdEncoding::kBinary},
      {"binary_compressed", perception::PcdEncoding::kBinaryCompressed}};
  convert->add_option("--encoding", args->encoding, "ascii, binary (default) or binary_compressed")
      ->transform(CLI::CheckedTransformer(encodings, CLI::ignore_case));
  convert->callback(
      [args, &exit_code] { exit_code = Convert(args->input, args->output, args->encoding); });
}

}  // namespace ingress::tools

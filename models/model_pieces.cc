#include "models/model_pieces.h"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "models/urdf.h"
#include "models/vehicle_geometry.h"

namespace ingress::models {
namespace {

namespace fs = std::filesystem;

// A URDF mesh reference as a path: relative to the URDF's folder, file://ABSOLUTE, or
// package://PACKAGE/REST found as REST or PACKAGE/REST under the URDF's folder or one above it.
Result<std::string> ResolveMesh(const std::string& reference, const fs::path& folder,
                                const std::string& where) {
  const std::string file_scheme = "file://", package_scheme = "package://";
  if (reference.rfind(file_scheme, 0) == 0) return reference.substr(file_scheme.size());
  if (reference.rfind(package_scheme, 0) == 0) {
    const std::string rest = reference.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string inside = slash == std::string::npos ? rest : rest.substr(slash + 1);
    std::error_code ec;
    for (fs::path base = folder; !base.empty(); base = base.parent_path()) {
      for (const fs::path& candidate : {base / inside, base / rest}) {
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
      }
      if (base == base.parent_path()) break;
    }
    return Error{where, "cannot find " + reference +
                            " in the URDF's folder or above it (ROS package paths are not "
                            "searched; give the mesh a relative path)"};
  }
  return (folder / reference).string();
}

Eigen::Vector3d HalfSize(Shape shape, const Eigen::Vector3d& size) {
  return shape == Shape::kBox ? Eigen::Vector3d(size / 2)
                              : Eigen::Vector3d(size.x(), size.y(), size.z() / 2);
}

// --- MJCF ---

struct MjcfContext {
  std::string path;
  fs::path mesh_folder;
  bool degrees = true;  // MJCF's default angle unit
  std::string euler_sequence = "xyz";
  struct MeshAsset {
    std::string file;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  };
  std::map<std::string, MeshAsset> meshes;
  std::map<std::string, TriangleMesh> loaded;  // by file
};

Result<std::vector<double>> Numbers(const tinyxml2::XMLElement& element, const char* attribute,
                                    std::size_t count, const MjcfContext& context) {
  const char* text = element.Attribute(attribute);
  std::vector<double> values;
  std::istringstream in(text == nullptr ? "" : text);
  for (double v = 0; in >> v;) values.push_back(v);
  const std::string where = context.path + ":" + std::to_string(element.GetLineNum());
  if (values.size() != count || !in.eof()) {
    return Error{where, std::string("<") + element.Name() + "> " + attribute + " must be " +
                            std::to_string(count) + " numbers, not \"" + (text ? text : "") + "\""};
  }
  for (double v : values) {
    if (!std::isfinite(v)) {
      return Error{where, std::string("<") + element.Name() + "> " + attribute + " is not finite"};
    }
  }
  return values;
}

// The frame an MJCF body or geom element sets up relative to its parent.
Result<Eigen::Isometry3d> ElementPose(const tinyxml2::XMLElement& element,
                                      const MjcfContext& context) {
  const std::string where = context.path + ":" + std::to_string(element.GetLineNum());
  for (const char* unsupported : {"xyaxes", "zaxis", "fromto", "class", "childclass"}) {
    if (element.Attribute(unsupported) != nullptr) {
      return Error{where, std::string("<") + element.Name() + "> uses " + unsupported +
                              ", which ingress's MJCF import does not read"};
    }
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (element.Attribute("pos") != nullptr) {
    auto pos = Numbers(element, "pos", 3, context);
    if (!pos.ok()) return pos.error();
    pose.translation() = Eigen::Vector3d(pos.value()[0], pos.value()[1], pos.value()[2]);
  }
  const double angle_unit = context.degrees ? std::numbers::pi / 180 : 1.0;
  if (element.Attribute("quat") != nullptr) {
    auto q = Numbers(element, "quat", 4, context);
    if (!q.ok()) return q.error();
    const Eigen::Quaterniond quat(q.value()[0], q.value()[1], q.value()[2], q.value()[3]);
    if (quat.norm() < 1e-9) return Error{where, "quat is zero"};
    pose.linear() = quat.normalized().toRotationMatrix();
  } else if (element.Attribute("axisangle") != nullptr) {
    auto a = Numbers(element, "axisangle", 4, context);
    if (!a.ok()) return a.error();
    const Eigen::Vector3d axis(a.value()[0], a.value()[1], a.value()[2]);
    if (axis.norm() < 1e-9) return Error{where, "axisangle's axis is zero"};
    pose.linear() = Eigen::AngleAxisd(a.value()[3] * angle_unit, axis.normalized()).matrix();
  } else if (element.Attribute("euler") != nullptr) {
    auto e = Numbers(element, "euler", 3, context);
    if (!e.ok()) return e.error();
    // MJCF eulerseq: lower case rotates about the moving axes, upper case about the fixed ones.
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i) {
      const char c = context.euler_sequence[i];
      const int axis = std::tolower(c) - 'x';
      const Eigen::Matrix3d turn =
          Eigen::AngleAxisd(e.value()[i] * angle_unit, Eigen::Vector3d::Unit(axis)).matrix();
      r = std::islower(c) ? Eigen::Matrix3d(r * turn) : Eigen::Matrix3d(turn * r);
    }
    pose.linear() = r;
  }
  return pose;
}

Result<const TriangleMesh*> LoadMesh(const std::string& file, MjcfContext& context) {
  auto found = context.loaded.find(file);
  if (found == context.loaded.end()) {
    auto mesh = ReadMeshFile(file);
    if (!mesh.ok()) return mesh.error();
    found = context.loaded.emplace(file, std::move(mesh).value()).first;
  }
  return &found->second;
}

Status ReadGeom(const tinyxml2::XMLElement& geom, const Eigen::Isometry3d& world_from_body,
                const std::string& body_name, MjcfContext& context,
                std::vector<ModelPiece>& pieces) {
  const std::string where = context.path + ":" + std::to_string(geom.GetLineNum());
  const std::string type = geom.Attribute("type") ? geom.Attribute("type") : "sphere";
  if (type == "plane") return OkStatus();  // a ground plane is not the vehicle
  auto pose = ElementPose(geom, context);
  if (!pose.ok()) return pose.error();
  const std::string name = geom.Attribute("name") ? geom.Attribute("name") : "";
  ModelPiece piece;
  piece.name = name.empty() ? body_name : name;
  if (!name.empty()) piece.keys.push_back(name);
  piece.keys.push_back(body_name);
  const Eigen::Isometry3d world_from_geom = world_from_body * pose.value();
  if (type == "mesh") {
    const char* asset = geom.Attribute("mesh");
    if (asset == nullptr) return Error{where, "<geom type=\"mesh\"> names no mesh"};
    const auto found = context.meshes.find(asset);
    if (found == context.meshes.end()) {
      return Error{where,
                   std::string("<geom> names mesh \"") + asset + "\", which no <mesh> defines"};
    }
    auto mesh = LoadMesh(found->second.file, context);
    if (!mesh.ok()) return mesh.error();
    piece.keys.push_back(asset);
    piece.keys.push_back(fs::path(found->second.file).stem().string());
    piece.mesh = Transformed(*mesh.value(), world_from_geom * Eigen::Scaling(found->second.scale));
  } else {
    static const std::map<std::string, std::pair<Shape, std::size_t>> shapes = {
        {"box", {Shape::kBox, 3}},
        {"cylinder", {Shape::kCylinder, 2}},
        {"capsule", {Shape::kCapsule, 2}},
        {"sphere", {Shape::kSphere, 1}}};
    const auto shape = shapes.find(type);
    if (shape == shapes.end()) {
      return Error{where, "<geom type=\"" + type + "\"> is not a type ingress imports"};
    }
    auto size = Numbers(geom, "size", shape->second.second, context);
    if (!size.ok()) return size.error();
    Primitive primitive;
    primitive.shape = shape->second.first;
    const std::vector<double>& s = size.value();
    primitive.half_size = s.size() == 3   ? Eigen::Vector3d(s[0], s[1], s[2])
                          : s.size() == 2 ? Eigen::Vector3d(s[0], s[0], s[1])
                                          : Eigen::Vector3d::Constant(s[0]);
    if ((primitive.half_size.array() <= 0).any()) {
      return Error{where, "<geom> size must be positive"};
    }
    primitive.pose = world_from_geom;
    piece.mesh = TriangulatePrimitive(primitive);
  }
  pieces.push_back(std::move(piece));
  return OkStatus();
}

Status ReadBody(const tinyxml2::XMLElement& body, const Eigen::Isometry3d& world_from_parent,
                MjcfContext& context, std::vector<ModelPiece>& pieces) {
  Eigen::Isometry3d world_from_body = world_from_parent;
  std::string name = "worldbody";
  if (std::string(body.Name()) == "body") {
    auto pose = ElementPose(body, context);
    if (!pose.ok()) return pose.error();
    world_from_body = world_from_parent * pose.value();
    name = body.Attribute("name") ? body.Attribute("name")
                                  : "body_line_" + std::to_string(body.GetLineNum());
  }
  for (const tinyxml2::XMLElement* child = body.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    if (tag == "geom") {
      INGRESS_RETURN_IF_ERROR(ReadGeom(*child, world_from_body, name, context, pieces));
    } else if (tag == "body") {
      INGRESS_RETURN_IF_ERROR(ReadBody(*child, world_from_body, context, pieces));
    } else if (tag == "include" || tag == "frame" || tag == "replicate") {
      return Error{context.path + ":" + std::to_string(child->GetLineNum()),
                   "<" + tag + "> is not read by ingress's MJCF import"};
    }
  }
  return OkStatus();
}

}  // namespace

Result<std::vector<ModelPiece>> ReadUrdfPieces(const std::string& path) {
  auto visuals = ReadUrdfVisuals(path);
  if (!visuals.ok()) return visuals.error();
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  std::vector<ModelPiece> pieces;
  for (const UrdfVisual& visual : visuals.value()) {
    ModelPiece piece;
    piece.name = visual.link;
    if (!visual.name.empty()) piece.keys.push_back(visual.name);
    piece.keys.push_back(visual.link);
    if (visual.shape == Shape::kMesh) {
      const std::string where = path + ": link " + visual.link;
      auto file = ResolveMesh(visual.mesh_filename, folder, where);
      if (!file.ok()) return file.error();
      auto mesh = ReadMeshFile(file.value());
      if (!mesh.ok()) return Error{where, mesh.error().Message()};
      piece.keys.push_back(fs::path(file.value()).stem().string());
      piece.mesh = Transformed(mesh.value(), visual.root_from_visual * Eigen::Scaling(visual.size));
    } else {
      Primitive primitive;
      primitive.shape = visual.shape;
      primitive.half_size = HalfSize(visual.shape, visual.size);
      primitive.pose = visual.root_from_visual;
      piece.mesh = TriangulatePrimitive(primitive);
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

Result<std::vector<ModelPiece>> ReadMjcfPieces(const std::string& path) {
  tinyxml2::XMLDocument document;
  if (document.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    return Error{path, std::string("not XML: ") + document.ErrorStr()};
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "mujoco") {
    return Error{path, "not MJCF: the root element is not <mujoco>"};
  }
  MjcfContext context;
  context.path = path;
  context.mesh_folder = fs::absolute(fs::path(path)).parent_path();
  if (const tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler")) {
    if (const char* meshdir = compiler->Attribute("meshdir")) context.mesh_folder /= meshdir;
    if (const char* angle = compiler->Attribute("angle")) {
      context.degrees = std::string(angle) != "radian";
    }
    if (const char* sequence = compiler->Attribute("eulerseq")) {
      context.euler_sequence = sequence;
      if (context.euler_sequence.size() != 3 ||
          context.euler_sequence.find_first_not_of("xyzXYZ") != std::string::npos) {
        return Error{path, "<compiler eulerseq> must be 3 of x y z X Y Z"};
      }
    }
  }
  for (const tinyxml2::XMLElement* asset = root->FirstChildElement("asset"); asset != nullptr;
       asset = asset->NextSiblingElement("asset")) {
    for (const tinyxml2::XMLElement* mesh = asset->FirstChildElement("mesh"); mesh != nullptr;
         mesh = mesh->NextSiblingElement("mesh")) {
      const std::string where = path + ":" + std::to_string(mesh->GetLineNum());
      const char* file = mesh->Attribute("file");
      if (file == nullptr)
        return Error{where, "<mesh> without a file (inline vertices are not read)"};
      MjcfContext::MeshAsset entry{(context.mesh_folder / file).string()};
      if (mesh->Attribute("scale") != nullptr) {
        auto scale = Numbers(*mesh, "scale", 3, context);
        if (!scale.ok()) return scale.error();
        entry.scale = Eigen::Vector3d(scale.value()[0], scale.value()[1], scale.value()[2]);
      }
      const std::string name =
          mesh->Attribute("name") ? mesh->Attribute("name") : fs::path(file).stem().string();
      context.meshes[name] = entry;
    }
  }
  const tinyxml2::XMLElement* world = root->FirstChildElement("worldbody");
  if (world == nullptr) return Error{path, "no <worldbody>"};
  std::vector<ModelPiece> pieces;
  INGRESS_RETURN_IF_ERROR(ReadBody(*world, Eigen::Isometry3d::Identity(), context, pieces));
  return pieces;
}

}  // namespace ingress::models

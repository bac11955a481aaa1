#include "sim/sim_world.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

namespace ingress::sim {
namespace {

// No multisampling: a sensing pixel must be one surface, not a blend (specs/sensors.md).
// The depth buffer's range: MuJoCo's near and far planes are these times the model extent, which
// the world pins to 1 m. 0.05 m keeps 24-bit depth precise to 0.02 mm at 4 m.
constexpr double kNearPlane = 0.05;
constexpr double kFarPlane = 60.0;

std::string ClutterXml(const ClutterObject& object, int index) {
  const char* type = "box";
  std::string size =
      models::MjcfNumbers({object.half_size.x(), object.half_size.y(), object.half_size.z()});
  double z = object.half_size.z();
  if (object.shape == models::Shape::kCylinder) {
    type = "cylinder";
    size = models::MjcfNumbers({object.half_size.x(), object.half_size.z()});
  } else if (object.shape == models::Shape::kSphere) {
    type = "sphere";
    size = models::MjcfNumbers({object.half_size.x()});
    z = object.half_size.x();
  }
  const models::Rgb c = models::PartLabelColour(models::PartLabel::kClutter);
  return "    <geom name=\"clutter/" + std::to_string(index) + "\" type=\"" + type + "\" size=\"" +
         size + "\" pos=\"" + models::MjcfNumbers({object.x, object.y, z}) + "\" quat=\"" +
         models::MjcfNumbers({std::cos(object.yaw / 2), 0, 0, std::sin(object.yaw / 2)}) +
         "\" user=\"" + std::to_string(static_cast<int>(models::PartLabel::kClutter)) +
         "\" rgba=\"" + models::MjcfNumbers({c.r / 255.0, c.g / 255.0, c.b / 255.0, 1}) + "\"/>\n";
}

// The geom group of mesh geoms (models/mjcf.h): left out of mj_ray, cast at through Embree.
constexpr int kMeshGroup = 2;

// The vehicle's meshes as in-memory binary STL files, under the names the MJCF gives them.
struct MeshFiles {
  MeshFiles() { mj_defaultVFS(&vfs); }
  ~MeshFiles() { mj_deleteVFS(&vfs); }
  MeshFiles(const MeshFiles&) = delete;
  MeshFiles& operator=(const MeshFiles&) = delete;
  mjVFS vfs;
};

Status AddMeshFiles(const models::VehicleModel& vehicle, mjVFS& vfs) {
  for (const models::Part& part : vehicle.parts) {
    for (std::size_t i = 0; i < part.primitives.size(); ++i) {
      if (part.primitives[i].shape != models::Shape::kMesh) continue;
      const std::string name = models::MeshFileName(part, static_cast<int>(i));
      const std::string bytes = models::BinaryStl(*part.primitives[i].mesh);
      if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(bytes.size())) != 0) {
        return Error{name, "MuJoCo's virtual file system is full or has the name twice"};
      }
      std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name.c_str())], bytes.data(), bytes.size());
    }
  }
  return OkStatus();
}

// The camera in the mount: its -z along the body's +x, its +y along the body's +z.
std::string CameraQuat() {
  Eigen::Matrix3d body_from_camera;
  body_from_camera.col(0) = -Eigen::Vector3d::UnitY();
  body_from_camera.col(1) = Eigen::Vector3d::UnitZ();
  body_from_camera.col(2) = -Eigen::Vector3d::UnitX();
  const Eigen::Quaterniond q(body_from_camera);
  return models::MjcfNumbers({q.w(), q.x(), q.y(), q.z()});
}

// The offscreen buffer holds the largest camera.
int OffscreenWidth(const SceneDescription& scene) {
  int width = 1;
  for (const CameraSpec& camera : scene.cameras) width = std::max(width, camera.width);
  return width;
}
int OffscreenHeight(const SceneDescription& scene) {
  int height = 1;
  for (const CameraSpec& camera : scene.cameras) height = std::max(height, camera.height);
  return height;
}

}  // namespace

std::string SceneToMjcf(const SceneDescription& scene) {
  std::ostringstream out;
  out << "<!-- ingress scene: " << scene.vehicle.spec.display_name
      << ". Geom user = part label (models/part_label.h). -->\n"
      << "<mujoco model=\"" << scene.vehicle.spec.name << "_scene\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <size nuser_geom=\"1\"/>\n"
      << "  <statistic extent=\"1\" center=\"0 0 0\"/>\n"
      << "  <visual><global offwidth=\"" << OffscreenWidth(scene) << "\" offheight=\""
      << OffscreenHeight(scene) << "\"/><map znear=\"" << kNearPlane << "\" zfar=\"" << kFarPlane
      << "\"/><quality shadowsize=\"0\" offsamples=\"0\"/></visual>\n"
      << models::VehicleMeshAssetsMjcf(scene.vehicle) << "  <worldbody>\n"
      << "    <light pos=\"0 0 8\" dir=\"0 0 -1\" directional=\"true\" castshadow=\"false\"/>\n"
      << models::GroundGeomMjcf(scene.placement.ground_half_size)
      << models::VehicleBodyMjcf(scene.vehicle, scene.placement);
  for (std::size_t i = 0; i < scene.clutter.size(); ++i) {
    out << ClutterXml(scene.clutter[i], static_cast<int>(i));
  }
  out << "    <body name=\"sensor\" mocap=\"true\" pos=\"0 0 1.3\">\n";
  for (const CameraSpec& camera : scene.cameras) {
    out << "      <camera name=\"" << camera.name << "\" fovy=\""
        << models::MjcfNumbers({camera.fovy * 180.0 / M_PI}) << "\" quat=\"" << CameraQuat()
        << "\"/>\n";
  }
  out << "    </body>\n"
      << "  </worldbody>\n"
      << "</mujoco>\n";
  return out.str();
}

Result<std::unique_ptr<SimWorld>> SimWorld::Create(const SceneDescription& scene) {
  // MuJoCo 2.2 compiles from a file; the text goes through a private temporary file.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("ingress_world_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".xml");
  {
    std::ofstream out(path);
    out << SceneToMjcf(scene);
    if (!out) return Error{path.string(), "cannot write the temporary world file"};
  }
  // mjVFS holds 2000 names of 1000 bytes: on the heap.
  const auto meshes = std::make_unique<MeshFiles>();
  INGRESS_RETURN_IF_ERROR(AddMeshFiles(scene.vehicle, meshes->vfs));
  char error[1024] = "";
  // MuJoCo 2.2 documents no thread safety for its XML parser and compiler, and a batch builds
  // worlds on several threads: one at a time.
  static std::mutex compile_mutex;
  mjModel* model = nullptr;
  {
    const std::lock_guard<std::mutex> lock(compile_mutex);
    model = mj_loadXML(path.c_str(), &meshes->vfs, error, sizeof error);
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (model == nullptr) return Error{"MuJoCo", std::string("cannot compile the world: ") + error};
  mjData* data = mj_makeData(model);
  std::unique_ptr<SimWorld> world(new SimWorld(scene, model, data));
  bool has_meshes = false;
  for (int g = 0; g < model->ngeom; ++g) has_meshes |= model->geom_type[g] == mjGEOM_MESH;
  if (has_meshes) {
    auto caster = MeshRayCaster::Create(model, data, kMeshGroup);
    if (!caster.ok()) return caster.error();
    world->meshes_ = std::move(caster).value();
  }
  return world;
}

SimWorld::SimWorld(SceneDescription scene, mjModel_* model, mjData_* data)
    : scene_(std::move(scene)), model_(model), data_(data) {
  for (const CameraSpec& camera : scene_.cameras) {
    camera_ids_.push_back(mj_name2id(model_, mjOBJ_CAMERA, camera.name.c_str()));
  }
  sensor_body_ = mj_name2id(model_, mjOBJ_BODY, "sensor");
  sensor_mocap_ = model_->body_mocapid[sensor_body_];
  geom_labels_.resize(model_->ngeom, models::PartLabel::kNone);
  for (int g = 0; g < model_->ngeom; ++g) {
    const auto label =
        models::PartLabelFromValue(static_cast<int>(model_->geom_user[g * model_->nuser_geom]));
    geom_labels_[g] = label.value_or(models::PartLabel::kNone);
  }
  mj_forward(model_, data_);
}

SimWorld::~SimWorld() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void SimWorld::SetSensorPose(const Eigen::Isometry3d& world_from_sensor) {
  const Eigen::Vector3d t = world_from_sensor.translation();
  const Eigen::Quaterniond q(world_from_sensor.rotation());
  mjtNum* pos = data_->mocap_pos + 3 * sensor_mocap_;
  mjtNum* quat = data_->mocap_quat + 4 * sensor_mocap_;
  pos[0] = t.x(), pos[1] = t.y(), pos[2] = t.z();
  quat[0] = q.w(), quat[1] = q.x(), quat[2] = q.y(), quat[3] = q.z();
  mj_kinematics(model_, data_);
  mj_camlight(model_, data_);
}

RayHit SimWorld::CastRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d unit = direction.normalized();
  const mjtNum point[3] = {origin.x(), origin.y(), origin.z()};
  const mjtNum vector[3] = {unit.x(), unit.y(), unit.z()};
  int geom = -1;
  RayHit hit;
  // Every group but the meshes' (MuJoCo's groups 0 to 5).
  const mjtByte primitive_groups[mjNGROUP] = {1, 1, 0, 1, 1, 1};
  static_assert(kMeshGroup == 2 && mjNGROUP == 6);
  hit.distance = mj_ray(model_, data_, point, vector, meshes_ ? primitive_groups : nullptr, 1,
                        sensor_body_, &geom);
  if (geom >= 0) {
    hit.geom = geom;
    hit.label = geom_labels_[geom];
    hit.normal = SurfaceNormal(geom, origin + hit.distance * unit);
  }
  if (meshes_) {
    const double limit = hit.distance >= 0 ? hit.distance : std::numeric_limits<double>::max();
    const MeshHit mesh = meshes_->Cast(origin, unit, limit);
    if (mesh.geom >= 0 && (hit.distance < 0 || mesh.distance < hit.distance)) {
      hit.distance = mesh.distance;
      hit.geom = mesh.geom;
      hit.label = geom_labels_[mesh.geom];
      // Outward: against the ray (the meshes' winding is not trusted to say which side is out).
      hit.normal = mesh.normal.dot(unit) > 0 ? -mesh.normal : mesh.normal;
    }
  }
  return hit;
}

models::PartLabel SimWorld::GeomLabel(int geom) const {
  return geom >= 0 && geom < static_cast<int>(geom_labels_.size()) ? geom_labels_[geom]
                                                                   : models::PartLabel::kNone;
}

Eigen::Vector3d SimWorld::SurfaceNormal(int geom, const Eigen::Vector3d& point) const {
  const Eigen::Map<const Eigen::Vector3d> position(data_->geom_xpos + 3 * geom);
  // MuJoCo stores rotation matrices row-major.
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rotation(data_->geom_xmat +
                                                                                9 * geom);
  const Eigen::Vector3d p = rotation.transpose() * (point - position);
  const mjtNum* size = model_->geom_size + 3 * geom;
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  switch (model_->geom_type[geom]) {
    case mjGEOM_SPHERE:
      n = p;
      break;
    case mjGEOM_CAPSULE:
      n = p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -size[1], size[1]));
      break;
    case mjGEOM_CYLINDER: {
      const double radial = std::hypot(p.x(), p.y());
      n = size[1] - std::abs(p.z()) < size[0] - radial ? Eigen::Vector3d(0, 0, p.z())
                                                       : Eigen::Vector3d(p.x(), p.y(), 0);
      break;
    }
    case mjGEOM_BOX: {
      int axis = 0;
      double best = -1;
      for (int i = 0; i < 3; ++i) {
        const double ratio = std::abs(p[i]) / size[i];
        if (ratio > best) best = ratio, axis = i;
      }
      n = Eigen::Vector3d::Zero();
      n[axis] = p[axis] >= 0 ? 1 : -1;
      break;
    }
    default:  // planes (the ground): local +z
      break;
  }
  return (rotation * n).normalized();
}

}  // namespace ingress::sim

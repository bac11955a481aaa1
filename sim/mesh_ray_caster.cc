#include "sim/mesh_ray_caster.h"

#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <limits>
#include <string>

namespace ingress::sim {

struct MeshRayCaster::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

std::string EmbreeError(RTCDevice device) {
  switch (rtcGetDeviceError(device)) {
    case RTC_ERROR_NONE:
      return "no error reported";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    default:
      return "error " + std::to_string(static_cast<int>(rtcGetDeviceError(device)));
  }
}

}  // namespace

MeshRayCaster::MeshRayCaster(std::unique_ptr<Embree> embree) : embree_(std::move(embree)) {}
MeshRayCaster::~MeshRayCaster() = default;

Result<std::unique_ptr<MeshRayCaster>> MeshRayCaster::Create(const mjModel* model,
                                                             const mjData* data, int group) {
  auto embree = std::make_unique<Embree>();
  embree->device = rtcNewDevice("verbose=0");
  if (embree->device == nullptr) return Error{"Embree", "cannot create a device"};
  embree->scene = rtcNewScene(embree->device);
  rtcSetSceneFlags(embree->scene, RTC_SCENE_FLAG_ROBUST);  // no rays lost between triangles
  rtcSetSceneBuildQuality(embree->scene, RTC_BUILD_QUALITY_HIGH);
  std::unique_ptr<MeshRayCaster> caster(new MeshRayCaster(std::move(embree)));

  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_type[g] != mjGEOM_MESH || model->geom_group[g] != group) continue;
    const int mesh = model->geom_dataid[g];
    const int vertices = model->mesh_vertnum[mesh], faces = model->mesh_facenum[mesh];
    const float* vertex = model->mesh_vert + 3 * model->mesh_vertadr[mesh];
    const int* face = model->mesh_face + 3 * model->mesh_faceadr[mesh];
    const Eigen::Map<const Eigen::Vector3d> position(data->geom_xpos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rotation(data->geom_xmat +
                                                                                  9 * g);
    RTCGeometry geometry = rtcNewGeometry(caster->embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* world = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices));
    auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faces));
    if (world == nullptr || index == nullptr) {
      rtcReleaseGeometry(geometry);
      return Error{"Embree", "cannot allocate mesh " + std::to_string(mesh) + ": " +
                                 EmbreeError(caster->embree_->device)};
    }
    for (int v = 0; v < vertices; ++v) {
      const Eigen::Vector3d local(vertex[3 * v], vertex[3 * v + 1], vertex[3 * v + 2]);
      const Eigen::Vector3f placed = (rotation * local + position).cast<float>();
      world[3 * v] = placed.x(), world[3 * v + 1] = placed.y(), world[3 * v + 2] = placed.z();
    }
    for (int f = 0; f < 3 * faces; ++f) index[f] = static_cast<unsigned>(face[f]);
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(caster->embree_->scene, geometry);
    rtcReleaseGeometry(geometry);
    if (caster->geom_of_embree_geometry_.size() <= id) {
      caster->geom_of_embree_geometry_.resize(id + 1, -1);
    }
    caster->geom_of_embree_geometry_[id] = g;
    caster->triangles_ += static_cast<std::size_t>(faces);
  }
  rtcCommitScene(caster->embree_->scene);
  if (rtcGetDeviceError(caster->embree_->device) != RTC_ERROR_NONE) {
    return Error{"Embree", "cannot build the scene: " + EmbreeError(caster->embree_->device)};
  }
  return caster;
}

MeshHit MeshRayCaster::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_direction,
                            double max_distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  query.ray.org_x = static_cast<float>(origin.x());
  query.ray.org_y = static_cast<float>(origin.y());
  query.ray.org_z = static_cast<float>(origin.z());
  query.ray.dir_x = static_cast<float>(unit_direction.x());
  query.ray.dir_y = static_cast<float>(unit_direction.y());
  query.ray.dir_z = static_cast<float>(unit_direction.z());
  query.ray.tnear = 0;
  query.ray.tfar = static_cast<float>(max_distance);
  query.ray.mask = std::numeric_limits<unsigned>::max();
  query.ray.flags = 0;
  query.ray.time = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &query);
  MeshHit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.distance = query.ray.tfar;
  hit.geom = geom_of_embree_geometry_[query.hit.geomID];
  hit.normal = Eigen::Vector3d(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z).normalized();
  return hit;
}

}  // namespace ingress::sim

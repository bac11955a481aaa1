// The MuJoCo world of one scene: ground, vehicle, clutter, and a sensor mount (a mocap body that
// carries the depth camera). Primitive geoms are cast at with mj_ray, which is exact and fast
// for them; mesh geoms (imported vehicles) through Embree (sim/mesh_ray_caster.h).
//
// The sensor body frame is REP-103 (+x forward, +y left, +z up). MuJoCo cameras look along their
// -z with +y up, so the camera sits in the mount rotated to look along the body's +x.
#ifndef INGRESS_SIM_SIM_WORLD_H_
#define INGRESS_SIM_SIM_WORLD_H_

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "models/mjcf.h"
#include "models/part_label.h"
#include "models/vehicle_geometry.h"
#include "sim/mesh_ray_caster.h"

struct mjModel_;
struct mjData_;

namespace ingress::sim {

// An obstacle that is not the vehicle; labelled kClutter.
struct ClutterObject {
  models::Shape shape = models::Shape::kBox;            // box, cylinder or sphere
  double x = 0, y = 0, yaw = 0;                         // on the ground
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();  // as models::Primitive; stands on z = 0
};

// A depth camera on the sensor mount, at its origin and looking along its +x: the Xtion's first
// ("depth"), then any other a scene needs (the RealSense's left imager). A capture moves the mount
// to the camera's own pose before it renders.
struct CameraSpec {
  std::string name = "depth";
  double fovy = 0.78539816339744828;  // rad (45 deg: the Xtion, specs/sensors.md)
  int width = 640;
  int height = 480;
};

struct SceneDescription {
  models::VehicleModel vehicle;
  models::WorldPlacement placement;
  std::vector<ClutterObject> clutter;
  std::vector<CameraSpec> cameras = {CameraSpec{}};
};

// The world as MJCF text (what SimWorld compiles; also written as world.xml for users).
std::string SceneToMjcf(const SceneDescription& scene);

struct RayHit {
  double distance = -1;  // metres along the unit direction; -1 when nothing is hit
  models::PartLabel label = models::PartLabel::kNone;
  int geom = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the surface's outward unit normal there
};

class SimWorld {
 public:
  static Result<std::unique_ptr<SimWorld>> Create(const SceneDescription& scene);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // Moves the sensor mount (and the camera on it) and updates the kinematics.
  void SetSensorPose(const Eigen::Isometry3d& world_from_sensor);
  // The first surface along origin + t direction (t >= 0), the sensor mount excluded, with its
  // normal. Safe to call from several threads at once between SetSensorPose calls.
  RayHit CastRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  models::PartLabel GeomLabel(int geom) const;
  // The outward unit normal of a primitive geom at a point on (or very near) its surface, exact
  // from the geom's shape (mj_ray reports no normal).
  Eigen::Vector3d SurfaceNormal(int geom, const Eigen::Vector3d& point) const;
  // The triangles the mesh ray caster holds (0 for a world of primitives).
  std::size_t mesh_triangles() const { return meshes_ ? meshes_->triangles() : 0; }

  const mjModel_* model() const { return model_; }
  mjData_* data() const { return data_; }
  // The MuJoCo id of scene().cameras[index].
  int camera_id(std::size_t index = 0) const { return camera_ids_.at(index); }
  const SceneDescription& scene() const { return scene_; }

 private:
  SimWorld(SceneDescription scene, mjModel_* model, mjData_* data);

  SceneDescription scene_;
  mjModel_* model_;
  mjData_* data_;
  std::vector<int> camera_ids_;
  int sensor_body_ = -1;
  int sensor_mocap_ = -1;
  std::vector<models::PartLabel> geom_labels_;
  std::unique_ptr<MeshRayCaster> meshes_;  // null when the world has no mesh geom
};

}  // namespace ingress::sim

#endif  // INGRESS_SIM_SIM_WORLD_H_

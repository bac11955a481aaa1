// Rays against a world's mesh geoms through Embree's BVH. MuJoCo 2.2.2's mj_ray tests every
// triangle of a mesh it reaches (after a bounding-box test), so a 100,000-triangle vehicle makes
// each laser beam cost a hundred thousand triangle tests; Embree (Intel's ray tracing kernels,
// packaged in Debian) answers the same query in a few hundred nanoseconds. MuJoCo stays the
// source of the scene: the triangles are the compiled model's (mesh_vert, mesh_face) placed at
// the geoms' poses from mjData, so what Embree hits is what MuJoCo renders.
#ifndef INGRESS_SIM_MESH_RAY_CASTER_H_
#define INGRESS_SIM_MESH_RAY_CASTER_H_

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/result.h"

struct mjModel_;
struct mjData_;

namespace ingress::sim {

struct MeshHit {
  double distance = -1;  // along the unit direction; -1 when no mesh is hit
  int geom = -1;         // the MuJoCo geom id
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, the hit triangle's, world frame
};

class MeshRayCaster {
 public:
  // The mesh geoms of `model` at their poses in `data` (after mj_kinematics), those of the
  // geom group `group` only. Fails when Embree cannot make its device or scene.
  static Result<std::unique_ptr<MeshRayCaster>> Create(const mjModel_* model, const mjData_* data,
                                                       int group);
  ~MeshRayCaster();
  MeshRayCaster(const MeshRayCaster&) = delete;
  MeshRayCaster& operator=(const MeshRayCaster&) = delete;

  // The nearest mesh surface along origin + t direction, t in [0, max_distance]. Safe to call
  // from several threads at once.
  MeshHit Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_direction,
               double max_distance) const;

  std::size_t triangles() const { return triangles_; }

 private:
  struct Embree;
  explicit MeshRayCaster(std::unique_ptr<Embree> embree);

  std::unique_ptr<Embree> embree_;
  std::vector<int> geom_of_embree_geometry_;
  std::size_t triangles_ = 0;
};

}  // namespace ingress::sim

#endif  // INGRESS_SIM_MESH_RAY_CASTER_H_

// A MuJoCo model loaded from MJCF text for tests, with a ray caster that reports the part label
// (the geom's user value) of what it hits.
#ifndef INGRESS_TESTS_SUPPORT_MUJOCO_WORLD_H_
#define INGRESS_TESTS_SUPPORT_MUJOCO_WORLD_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <string>

#include "tests/support/temp_dir.h"

namespace ingress::testing {

class MujocoWorld {
 public:
  // Compiles `mjcf`; on failure ok() is false and error() says why. `write_beside(folder)` may
  // write the files the MJCF names (meshes) into its folder first.
  explicit MujocoWorld(const std::string& mjcf,
                       const std::function<void(const std::string&)>& write_beside = {}) {
    TempDir dir;
    const std::string path = dir.Write("world.xml", mjcf);
    if (write_beside) write_beside(dir.path().string());
    char error[1000] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    error_ = error;
    if (model_ != nullptr) {
      data_ = mj_makeData(model_);
      mj_forward(model_, data_);
    }
  }
  ~MujocoWorld() {
    if (data_ != nullptr) mj_deleteData(data_);
    if (model_ != nullptr) mj_deleteModel(model_);
  }
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  bool ok() const { return model_ != nullptr; }
  const std::string& error() const { return error_; }
  const mjModel* model() const { return model_; }

  struct Hit {
    double distance = -1;  // -1: nothing hit
    int label = 0;         // geom user value
    std::string geom;
  };
  Hit Ray(const Eigen::Vector3d& from, const Eigen::Vector3d& direction) const {
    const mjtNum point[3] = {from.x(), from.y(), from.z()};
    const Eigen::Vector3d unit = direction.normalized();
    const mjtNum vector[3] = {unit.x(), unit.y(), unit.z()};
    int geom = -1;
    Hit hit;
    hit.distance = mj_ray(model_, data_, point, vector, nullptr, 1, -1, &geom);
    if (geom >= 0) {
      hit.label = static_cast<int>(model_->geom_user[geom * model_->nuser_geom]);
      const char* name = mj_id2name(model_, mjOBJ_GEOM, geom);
      hit.geom = name != nullptr ? name : "";
    }
    return hit;
  }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::string error_;
};

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_MUJOCO_WORLD_H_

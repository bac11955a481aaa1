// Rays at a mesh vehicle through Embree against two oracles: MuJoCo's own mj_ray on the same
// mesh geoms (the same triangles: equal to float precision), and the parametric golf cart the
// mesh was triangulated from (equal to the facets' chord error, same part labels).
#include "sim/mesh_ray_caster.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "models/mesh_export.h"
#include "sim/sim_world.h"
#include "tests/support/catalog.h"

namespace ingress::sim {
namespace {

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1))];
}

struct Ray {
  Eigen::Vector3d origin, direction;
};

// From around the vehicle (2.5 to 4 m away, 0.3 to 2 m up) toward a point of its bounding box.
std::vector<Ray> RaysAtTheVehicle(const Eigen::AlignedBox3d& box, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Ray> rays;
  for (int k = 0; k < count; ++k) {
    const double azimuth = 2 * M_PI * unit(rng), distance = 2.5 + 1.5 * unit(rng);
    const Eigen::Vector3d origin(distance * std::cos(azimuth), distance * std::sin(azimuth),
                                 0.3 + 1.7 * unit(rng));
    const Eigen::Vector3d target =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    rays.push_back({origin, (target - origin).normalized()});
  }
  return rays;
}

class MeshRayCasterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneDescription scene;
    scene.vehicle = models::BuildVehicle(testing::CatalogSpec("golf_cart"));
    auto parametric = SimWorld::Create(scene);
    ASSERT_TRUE(parametric.ok()) << parametric.error().Message();
    parametric_ = std::move(parametric).value();
    scene.vehicle = models::TriangulatedVehicle(scene.vehicle);
    auto mesh = SimWorld::Create(scene);
    ASSERT_TRUE(mesh.ok()) << mesh.error().Message();
    mesh_ = std::move(mesh).value();
    rays_ = RaysAtTheVehicle(models::BoundingBox(scene.vehicle), 20000, 7);
  }

  std::unique_ptr<SimWorld> parametric_, mesh_;
  std::vector<Ray> rays_;
};

TEST_F(MeshRayCasterTest, EmbreeHitsWhatMujocoHitsOnTheSameTriangles) {
  EXPECT_EQ(parametric_->mesh_triangles(), 0u);
  EXPECT_GT(mesh_->mesh_triangles(), 50000u);
  // MuJoCo's mj_ray on the mesh geoms alone (group 2) and on everything else (the ground).
  const mjtByte meshes_only[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  const mjtByte others[mjNGROUP] = {1, 1, 0, 1, 1, 1};
  std::vector<double> differences;
  int agreed = 0, compared = 0, same_geom = 0;
  for (std::size_t k = 0; k < rays_.size(); k += 10) {  // mj_ray on meshes is the slow part
    const Ray& ray = rays_[k];
    int geom = -1, other_geom = -1;
    double mujoco = mj_ray(mesh_->model(), mesh_->data(), ray.origin.data(), ray.direction.data(),
                           meshes_only, 1, -1, &geom);
    const double ground = mj_ray(mesh_->model(), mesh_->data(), ray.origin.data(),
                                 ray.direction.data(), others, 1, -1, &other_geom);
    if (ground >= 0 && (mujoco < 0 || ground < mujoco)) mujoco = ground, geom = other_geom;
    const RayHit hit = mesh_->CastRay(ray.origin, ray.direction);
    ++compared;
    if ((mujoco < 0) != (hit.distance < 0)) continue;  // a silhouette grazed: float vs double
    ++agreed;
    if (mujoco < 0) continue;
    differences.push_back(std::abs(hit.distance - mujoco));
    same_geom += hit.geom == geom;
  }
  ASSERT_GT(differences.size(), 1000u);
  EXPECT_GE(agreed, compared * 995 / 1000);
  // Parts that touch share faces (the floor on the body): either may be hit there.
  EXPECT_GE(same_geom, static_cast<int>(differences.size()) * 99 / 100);
  EXPECT_LT(Percentile(differences, 0.5), 1e-6);
  EXPECT_LT(Percentile(differences, 0.99), 1e-4);  // float triangles vs MuJoCo's double test
}

TEST_F(MeshRayCasterTest, MeshVehicleScansLikeTheParametricOne) {
  std::vector<double> differences, normal_angles;
  int both = 0, same_outcome = 0, same_label = 0;
  for (const Ray& ray : rays_) {
    const RayHit a = parametric_->CastRay(ray.origin, ray.direction);
    const RayHit b = mesh_->CastRay(ray.origin, ray.direction);
    same_outcome += (a.distance < 0) == (b.distance < 0);
    if (a.distance < 0 || b.distance < 0) continue;
    ++both;
    same_label += a.label == b.label;
    differences.push_back(std::abs(a.distance - b.distance));
    if (a.label == b.label && std::abs(a.distance - b.distance) < 1e-3) {
      normal_angles.push_back(std::acos(std::clamp(std::abs(a.normal.dot(b.normal)), 0.0, 1.0)));
    }
  }
  ASSERT_GT(both, 15000);
  EXPECT_GE(same_outcome, static_cast<int>(rays_.size()) * 995 / 1000);
  EXPECT_GE(same_label, both * 99 / 100);
  // 48 facets around: the chord lies at most r (1 - cos(pi / 48)), 0.5 mm on a road wheel.
  EXPECT_LT(Percentile(differences, 0.5), 2e-4);
  EXPECT_LT(Percentile(differences, 0.95), 1e-3);
  EXPECT_LT(Percentile(normal_angles, 0.5), 2 * M_PI / 180);
}

}  // namespace
}  // namespace ingress::sim

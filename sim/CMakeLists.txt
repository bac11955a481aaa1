# The simulator: the MuJoCo world of a scene, the one offscreen GL context (OSMesa, headless) and
# ray casting (DESIGN.md, Layers: models, MuJoCo, OSMesa).
find_package(mujoco 2.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Rays at mesh vehicles go through Embree's BVH (sim/mesh_ray_caster.h).
find_package(embree 3 REQUIRED)

ingress_add_layer(sim
  SOURCES
    clutter.cc
    depth_renderer.cc
    mesh_ray_caster.cc
    offscreen_context.cc
    sim_world.cc
  DEPENDS
    ingress::models
  PRIVATE_DEPENDS
    mujoco::mujoco PkgConfig::OSMESA embree)

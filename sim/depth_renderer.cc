#include "sim/depth_renderer.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>
#include <mutex>

namespace ingress::sim {

struct DepthRenderer::State {
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  std::vector<unsigned char> rgb;
  std::vector<float> depth_buffer;
};

double PinholeCamera::focal() const { return (height / 2.0) / std::tan(fovy / 2); }

Eigen::Vector3d BackProject(const PinholeCamera& camera, double column, double row, double z) {
  return {(column + 0.5 - camera.cx()) / camera.focal() * z,
          (row + 0.5 - camera.cy()) / camera.focal() * z, z};
}

Eigen::Matrix3d BodyFromOptical() {
  Eigen::Matrix3d rotation;
  rotation.col(0) = -Eigen::Vector3d::UnitY();  // optical x (right) = body -y
  rotation.col(1) = -Eigen::Vector3d::UnitZ();  // optical y (down) = body -z
  rotation.col(2) = Eigen::Vector3d::UnitX();   // optical z (forward) = body +x
  return rotation;
}

Result<std::unique_ptr<DepthRenderer>> DepthRenderer::Create(const SimWorld& world,
                                                             OffscreenContext& context,
                                                             std::size_t camera_index) {
  if (camera_index >= world.scene().cameras.size()) {
    return Error{"depth renderer", "the world has no camera " + std::to_string(camera_index)};
  }
  const CameraSpec& spec = world.scene().cameras[camera_index];
  if (context.width() != spec.width || context.height() != spec.height) {
    return Error{"depth renderer", "the offscreen context is not camera '" + spec.name +
                                       "''s size (" + std::to_string(spec.width) + " x " +
                                       std::to_string(spec.height) + ")"};
  }
  INGRESS_RETURN_IF_ERROR(context.MakeCurrent());
  auto state = std::make_unique<State>();
  // mjr_makeContext loads the GL function pointers into MuJoCo's globals: one thread at a time
  // (each thread then renders into its own context).
  static std::mutex make_context_mutex;
  const std::lock_guard<std::mutex> lock(make_context_mutex);
  mjv_defaultScene(&state->scene);
  mjv_defaultCamera(&state->camera);
  mjv_defaultOption(&state->option);
  mjr_defaultContext(&state->context);
  constexpr int kMaxSceneGeoms = 20000;
  mjv_makeScene(world.model(), &state->scene, kMaxSceneGeoms);
  mjr_makeContext(world.model(), &state->context, mjFONTSCALE_100);
  if (state->context.offWidth < spec.width || state->context.offHeight < spec.height) {
    mjr_freeContext(&state->context);
    mjv_freeScene(&state->scene);
    return Error{"MuJoCo", "the offscreen buffer is smaller than the camera"};
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &state->context);
  state->camera.type = mjCAMERA_FIXED;
  state->camera.fixedcamid = world.camera_id(camera_index);
  // Sensing wants geometry only: no reflections (they would write mirrored depth), no shadows,
  // no skybox or fog.
  state->scene.flags[mjRND_REFLECTION] = 0;
  state->scene.flags[mjRND_SHADOW] = 0;
  state->scene.flags[mjRND_SKYBOX] = 0;
  state->scene.flags[mjRND_FOG] = 0;
  state->scene.flags[mjRND_SEGMENT] = 1;
  state->scene.flags[mjRND_IDCOLOR] = 1;
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  state->rgb.resize(pixels * 3);
  state->depth_buffer.resize(pixels);
  return std::unique_ptr<DepthRenderer>(new DepthRenderer(world, context, std::move(state), spec));
}

DepthRenderer::DepthRenderer(const SimWorld& world, OffscreenContext& context,
                             std::unique_ptr<State> state, const CameraSpec& camera)
    : world_(world), context_(context), state_(std::move(state)) {
  camera_ = {camera.width, camera.height, camera.fovy};
}

DepthRenderer::~DepthRenderer() {
  if (context_.MakeCurrent().ok()) mjr_freeContext(&state_->context);
  mjv_freeScene(&state_->scene);
}

Result<DepthImage> DepthRenderer::Render() {
  INGRESS_RETURN_IF_ERROR(context_.MakeCurrent());
  const mjModel* model = world_.model();
  mjv_updateScene(model, world_.data(), &state_->option, nullptr, &state_->camera, mjCAT_ALL,
                  &state_->scene);
  const mjrRect viewport = {0, 0, camera_.width, camera_.height};
  mjr_render(viewport, &state_->scene, &state_->context);
  mjr_readPixels(state_->rgb.data(), state_->depth_buffer.data(), viewport, &state_->context);

  // Segmentation ids are indices into the scene's geoms; map them to model geoms and labels.
  std::vector<models::PartLabel> segment_labels(state_->scene.ngeom, models::PartLabel::kNone);
  for (int i = 0; i < state_->scene.ngeom; ++i) {
    const mjvGeom& geom = state_->scene.geoms[i];
    if (geom.objtype == mjOBJ_GEOM && geom.segid >= 0 && geom.segid < state_->scene.ngeom) {
      segment_labels[geom.segid] = world_.GeomLabel(geom.objid);
    }
  }
  const double n = model->vis.map.znear * model->stat.extent;
  const double f = model->vis.map.zfar * model->stat.extent;
  DepthImage image;
  image.camera = camera_;
  const std::size_t pixels = static_cast<std::size_t>(camera_.width) * camera_.height;
  image.depth.assign(pixels, std::numeric_limits<float>::quiet_NaN());
  image.labels.assign(pixels, models::PartLabel::kNone);
  for (int gl_row = 0; gl_row < camera_.height; ++gl_row) {
    const int row = camera_.height - 1 - gl_row;  // OpenGL reads bottom row first
    for (int column = 0; column < camera_.width; ++column) {
      const std::size_t source = static_cast<std::size_t>(gl_row) * camera_.width + column;
      const std::size_t target = static_cast<std::size_t>(row) * camera_.width + column;
      const double d = state_->depth_buffer[source];
      if (d >= 1.0) continue;  // the far plane: nothing there
      image.depth[target] = static_cast<float>(n * f / (f - d * (f - n)));
      const unsigned char* c = &state_->rgb[source * 3];
      const int segid = c[0] + 256 * c[1] + 65536 * c[2] - 1;
      if (segid >= 0 && segid < static_cast<int>(segment_labels.size())) {
        image.labels[target] = segment_labels[segid];
      }
    }
  }
  return image;
}

}  // namespace ingress::sim

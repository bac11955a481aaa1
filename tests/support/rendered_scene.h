// A scene ready to render: its MuJoCo world, the one offscreen context and the depth renderer,
// for tests that capture simulated sensor data. Failures are test failures, not crashes.
#ifndef INGRESS_TESTS_SUPPORT_RENDERED_SCENE_H_
#define INGRESS_TESTS_SUPPORT_RENDERED_SCENE_H_

#include <gtest/gtest.h>

#include <memory>

#include "sim/depth_renderer.h"
#include "sim/offscreen_context.h"
#include "sim/sim_world.h"

namespace ingress::testing {

struct RenderedScene {
  std::unique_ptr<sim::SimWorld> world;
  std::unique_ptr<sim::OffscreenContext> context;
  std::unique_ptr<sim::DepthRenderer> renderer;
  bool ok() const { return renderer != nullptr; }
};

// Use as: auto rendered = MakeRenderedScene(scene); ASSERT_TRUE(rendered.ok());
inline RenderedScene MakeRenderedScene(const sim::SceneDescription& scene) {
  RenderedScene out;
  auto world = sim::SimWorld::Create(scene);
  EXPECT_TRUE(world.ok()) << world.error().Message();
  if (!world.ok()) return out;
  out.world = std::move(world).value();
  auto context = sim::OffscreenContext::Create(scene.cameras[0].width, scene.cameras[0].height);
  EXPECT_TRUE(context.ok()) << context.error().Message();
  if (!context.ok()) return out;
  out.context = std::move(context).value();
  auto renderer = sim::DepthRenderer::Create(*out.world, *out.context);
  EXPECT_TRUE(renderer.ok()) << renderer.error().Message();
  if (renderer.ok()) out.renderer = std::move(renderer).value();
  return out;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_RENDERED_SCENE_H_

// The one offscreen OpenGL context of a process: OSMesa renders in software into a buffer in
// memory, so the simulator runs headless on a machine with no display and no GPU (DESIGN.md, sim).
// Created once and reused for every frame; never one per frame.
#ifndef INGRESS_SIM_OFFSCREEN_CONTEXT_H_
#define INGRESS_SIM_OFFSCREEN_CONTEXT_H_

#include <memory>
#include <vector>

#include "core/result.h"

namespace ingress::sim {

class OffscreenContext {
 public:
  // A context with a depth buffer of 24 bits and no multisampling (sensing wants exact pixels).
  static Result<std::unique_ptr<OffscreenContext>> Create(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Makes this context current on the calling thread (OpenGL contexts are per thread).
  Status MakeCurrent();

 private:
  OffscreenContext(void* context, int width, int height);

  void* context_;  // OSMesaContext; void* keeps GL/osmesa.h out of this header
  int width_;
  int height_;
  std::vector<unsigned char> colour_buffer_;  // RGBA, where OSMesa draws
};

}  // namespace ingress::sim

#endif  // INGRESS_SIM_OFFSCREEN_CONTEXT_H_

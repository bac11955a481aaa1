#include "sim/offscreen_context.h"

#include <GL/osmesa.h>

#include <string>

namespace ingress::sim {
namespace {

constexpr int kDepthBits = 24;
constexpr int kChannels = 4;  // OSMESA_RGBA

}  // namespace

Result<std::unique_ptr<OffscreenContext>> OffscreenContext::Create(int width, int height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    return Error{"offscreen context", "size " + std::to_string(width) + " x " +
                                          std::to_string(height) + " is not in 1..8192"};
  }
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, 0, 0, nullptr);
  if (context == nullptr) return Error{"OSMesa", "cannot create an offscreen context"};
  std::unique_ptr<OffscreenContext> result(new OffscreenContext(context, width, height));
  INGRESS_RETURN_IF_ERROR(result->MakeCurrent());
  return result;
}

OffscreenContext::OffscreenContext(void* context, int width, int height)
    : context_(context),
      width_(width),
      height_(height),
      colour_buffer_(static_cast<std::size_t>(width) * height * kChannels) {}

OffscreenContext::~OffscreenContext() {
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

Status OffscreenContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), colour_buffer_.data(),
                         GL_UNSIGNED_BYTE, width_, height_)) {
    return Error{"OSMesa", "cannot make the offscreen context current"};
  }
  return OkStatus();
}

}  // namespace ingress::sim

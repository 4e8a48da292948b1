#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include "render/render_error.h"

namespace rfpt::render {
namespace {

constexpr int kWindowSize = 16;  // pixels; only MuJoCo's offscreen buffer is drawn into

}  // namespace

OsmesaContext::OsmesaContext() : window_(4 * kWindowSize * kWindowSize) {
  // 24-bit depth and 8-bit stencil, as MuJoCo's renderer expects (stencil for reflections).
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw RenderError("cannot create OSMesa context");
  if (!OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE, kWindowSize,
                         kWindowSize)) {
    OSMesaDestroyContext(context_);
    throw RenderError("cannot create OSMesa context: OSMesaMakeCurrent failed");
  }
}

OsmesaContext::~OsmesaContext() { OSMesaDestroyContext(context_); }

}  // namespace rfpt::render

// The OSMesa GL context that lets MuJoCo render with no display and no GPU.
#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include "render/render_error.h"

namespace rfpt::render {
namespace {

// [pixels] MuJoCo draws into its own offscreen buffer only.
constexpr int kWindowSize = 16;

}  // namespace

OsmesaContext::OsmesaContext() : window_(4 * kWindowSize * kWindowSize) {
  // 24-bit depth and 8-bit stencil, as MuJoCo's renderer expects (stencil for
  // reflections).
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw RenderError("cannot create OSMesa context");
  if (!OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE,
                         kWindowSize, kWindowSize)) {
    OSMesaDestroyContext(context_);
    throw RenderError("cannot create OSMesa context: OSMesaMakeCurrent failed");
  }
}

OsmesaContext::~OsmesaContext() {
  // Unbind first, so the thread drops its reference to the context's buffers.
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

}  // namespace rfpt::render

// OSMesa (Mesa 22.3) never frees the framebuffer it makes for a context at
// OSMesaMakeCurrent, so every process that renders ends with ~0.5 kB that
// LeakSanitizer reports and that no caller can release. LeakSanitizer asks
// for this hook at start-up; it silences allocations made inside libOSMesa
// only. It lives here because every user of the renderer links this file.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

// The GL side of a video: the OSMesa context and MuJoCo's GL resources.
#include "render/render_context.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <mutex>
#include <string>

#include "plant/mujoco_errors.h"
#include "render/render_error.h"

namespace rfpt::render {
namespace {

// [texels] On a 640-pixel panel the model's 2048 looks no better and costs
// llvmpipe about 10 % more CPU time per high-quality frame.
constexpr int kMaxShadowSize = 1024;

// MuJoCo's bitmap fonts come in fixed scales; one that reads well here.
int FontScale(int height) {
  if (height >= 1000) return mjFONTSCALE_200;
  if (height >= 600) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

}  // namespace

RenderContext::RenderContext(const mjModel* model, int width, int height,
                             Quality quality)
    : width_(width), height_(height) {
  mjr_defaultContext(&con_);
  try {
    model_.reset(mj_copyModel(nullptr, model));
    if (!model_) throw RenderError("cannot copy the model for rendering");
    mjVisual& vis = model_->vis;
    vis.global.offwidth = std::max(vis.global.offwidth, width);
    vis.global.offheight = std::max(vis.global.offheight, height);
    vis.quality.offsamples = quality == Quality::kHigh ? 4 : 0;
    vis.quality.shadowsize = std::min(vis.quality.shadowsize, kMaxShadowSize);
    // mjr_makeContext fills MuJoCo's global GL entry points: one at a time.
    static std::mutex loading;
    const std::lock_guard lock(loading);
    mjr_makeContext(model_.get(), &con_, FontScale(height));
  } catch (const MujocoError& e) {
    mjr_freeContext(&con_);
    throw RenderError(std::string("cannot create the GL context: ") + e.what());
  }
  if (con_.offFBO == 0 || con_.offWidth < width || con_.offHeight < height) {
    mjr_freeContext(&con_);
    throw RenderError("cannot create a " + std::to_string(width) + "x" +
                      std::to_string(height) + " offscreen framebuffer");
  }
}

RenderContext::~RenderContext() { mjr_freeContext(&con_); }

void RenderContext::BindScene() { mjr_setBuffer(mjFB_OFFSCREEN, &con_); }

// GL is called directly here (libOSMesa exports it): mjr_readPixels would
// resolve the multisampled buffer again, over the 2D parts drawn since.
void RenderContext::BindOverlay(const std::vector<mjrRect>& scenes) {
  // Without multisampling the scene buffer takes the 2D parts directly.
  if (con_.offSamples == 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, con_.offFBO);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, con_.offFBO_r);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  for (const mjrRect& r : scenes) {
    const int x1 = r.left + r.width;
    const int y1 = r.bottom + r.height;
    glBlitFramebuffer(r.left, r.bottom, x1, y1, r.left, r.bottom, x1, y1,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, con_.offFBO_r);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
}

void RenderContext::ReadPixels(unsigned char* bgra) const {
  static_assert(kBytesPerPixel == 4, "GL_BGRA has four bytes a pixel");
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
}

}  // namespace rfpt::render

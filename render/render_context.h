// The GL side of a video: an OSMesa context and MuJoCo's GL resources for a
// private copy of the plant's model, sized and configured for one video.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "plant/plant.h"
#include "render/osmesa_context.h"
#include "render/video_options.h"

namespace rfpt::render {

class RenderContext {
 public:
  // The offscreen buffer size and its multisampling are model properties
  // (<visual><global offwidth offheight>, <quality offsamples>), so they are
  // set on a private copy of `model` before mjr_makeContext. Throws
  // RenderError.
  RenderContext(const mjModel* model, int width, int height, Quality quality);
  ~RenderContext();
  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  // The private model copy; scenes must be built and updated with this one.
  const mjModel* model() const { return model_.get(); }
  const mjrContext* con() const { return &con_; }

  // Binds the offscreen framebuffer for the 3D scenes (multisampled in high
  // quality).
  void BindScene();
  // Binds a single-sampled framebuffer holding the scenes drawn so far, for the
  // 2D text and plots: with multisampling, the rectangles in `scenes` are
  // resolved into MuJoCo's resolve buffer first, and the 2D parts are drawn
  // there. Text and plots gain nothing from four samples per pixel but would
  // cost four times the fill on llvmpipe.
  void BindOverlay(const std::vector<mjrRect>& scenes);
  // Reads the bound framebuffer's width x height pixels as BGRA
  // (kBytesPerPixel), rows bottom-up.
  void ReadPixels(unsigned char* bgra) const;

 private:
  // First member: made current before mjr_makeContext, destroyed last.
  OsmesaContext gl_;
  MjModelPtr model_;
  mjrContext con_;
  int width_;
  int height_;
};

}  // namespace rfpt::render

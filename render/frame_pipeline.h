// Renders a video's frames on a render thread and hands them over in order.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "plant/plant.h"
#include "render/panel_track.h"
#include "render/video_options.h"

namespace rfpt::render {

struct PipelineSettings {
  int width = 0;
  int height = 0;
  Quality quality = Quality::kHigh;
};

// Called on the calling thread with frame 0, 1, 2, ... in order; `bgra` holds
// width x height BGRA pixels (video_options.h), rows bottom-up, valid until
// the call returns.
using FrameSink =
    std::function<void(std::size_t frame, const unsigned char* bgra)>;

// Renders every frame of `tracks` (non-empty, of equal length) on one render
// thread with its own OSMesa context, and passes each to `sink` on the calling
// thread, so encoding overlaps rendering; a few frames are in flight at most.
// One context only: llvmpipe (Mesa 22.3) crashes now and then when two draw at
// once (in its texture sampler views), and one context's rasteriser threads
// and the encoder already keep two cores busy. An exception from the render
// thread or from `sink` stops both and is rethrown here.
void RenderFramesInOrder(const PlantModel& plant,
                         const std::vector<PanelTrack>& tracks,
                         const PipelineSettings& settings,
                         const FrameSink& sink);

}  // namespace rfpt::render

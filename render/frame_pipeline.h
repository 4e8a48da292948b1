// Renders a video's frames on several threads and hands them over in order.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "plant/mujoco_plant.h"
#include "render/panel_track.h"
#include "render/video_options.h"

namespace rfpt::render {

struct PipelineSettings {
  int width = 0;
  int height = 0;
  Quality quality = Quality::kHigh;
  // Render threads, each with its own OSMesa context and two frame buffers.
  int workers = 1;
};

// Called on the calling thread with frame 0, 1, 2, ... in order; `rgb` holds
// width x height RGB pixels, rows bottom-up, valid until the call returns.
using FrameSink =
    std::function<void(std::size_t frame, const unsigned char* rgb)>;

// Renders every frame of `tracks` (non-empty, of equal length) and passes each
// to `sink`. One llvmpipe context's work is largely serial (its rasteriser
// threads mostly wait for the thread issuing GL calls), so one context per
// worker thread is what uses several cores; meanwhile the calling thread
// encodes. Worker k renders frames k, k + n, k + 2n, ... into two buffers of
// its own, so at most 2n frames are in flight. An exception from a worker or
// from `sink` stops all threads and is rethrown here.
void RenderFramesInOrder(const PlantModel& plant,
                         const std::vector<PanelTrack>& tracks,
                         const PipelineSettings& settings,
                         const FrameSink& sink);

}  // namespace rfpt::render

// Headless videos of episodes: OSMesa off-screen rendering of the MuJoCo plant,
// one panel per controller side by side, encoded in-process to an H.264 MP4
// (issue 6).
#pragma once

#include <filesystem>
#include <vector>

#include "plant/plant.h"
#include "render/error_range.h"
#include "render/panel_track.h"
#include "render/render_error.h"
#include "render/video_options.h"

namespace rfpt::render {

struct VideoStats {
  long frames = 0;        // frames written
  double seconds = 0;     // wall-clock time of rendering and encoding [s]
  double encode_fps = 0;  // frames / seconds
};

// Checks the size and rate: width and height even and in 2..16384, fps in
// 1..240. Throws RenderError. RenderVideo checks them too; this lets a caller
// fail before simulating.
void ValidateOptions(const VideoOptions& options);

// Throws RenderError("cannot write OUT: reason") unless a file can be created
// in `out`'s folder; leaves nothing behind. RenderVideo checks this too, before
// rendering anything.
void CheckOutputWritable(const std::filesystem::path& out);

// Renders the tracks side by side (one panel per track, each about width /
// tracks.size() pixels wide) and writes an H.264 (libx264) yuv420p MP4 with
// +faststart to `out`, through a temporary file in the same folder that is
// renamed onto `out` only when complete and removed on any failure. Frame i
// shows sample i of every track, at 1/fps per frame. Needs
// rfpt::InstallMujocoErrorHandlers() to have run. Renders on a thread of
// its own (with its own OSMesa context) while the calling thread encodes;
// nothing GL is left current on the caller. Throws RenderError.
VideoStats RenderVideo(const PlantModel& plant,
                       const std::vector<PanelTrack>& tracks,
                       const VideoOptions& options,
                       const std::filesystem::path& out);

}  // namespace rfpt::render

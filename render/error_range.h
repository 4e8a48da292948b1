// A fixed y range for a panel's live error plot, chosen from the whole run.
#pragma once

#include <vector>

#include "render/panel_track.h"

namespace rfpt::render {

// The y half-range [m] for PanelTrack::error_range: the 99th percentile of
// max(|e1|, |e2|) over the frames after the first 10 % (so the start-up
// transient does not flatten the rest of the plot), with 20 % headroom, rounded
// up to 1, 2 or 5 times a power of ten, and at least `floor`. Non-finite errors
// are ignored.
double ChooseErrorRange(const std::vector<PanelSample>& frames,
                        double floor = 1e-6);

// Sets every track's error_top to the same power of ten: the smallest one at
// or above every track's ChooseErrorRange, so panels whose errors differ by
// orders of magnitude are read on one log scale.
void ShareErrorScale(std::vector<PanelTrack>& tracks);

}  // namespace rfpt::render

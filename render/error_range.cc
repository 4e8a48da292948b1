// The fixed y range of a panel's live error plot, chosen from the whole run.
#include "render/error_range.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace rfpt::render {
namespace {

constexpr double kSkippedFraction = 0.10;
constexpr double kPercentile = 0.99;
constexpr double kHeadroom = 1.2;

// The smallest 1, 2 or 5 x 10^k that is >= x > 0: round ticks read easily.
double RoundUpNice(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    // The tolerance keeps pow()'s rounding from turning 2e-3 into 5e-3.
    if (step * decade >= x * (1 - 1e-12)) return step * decade;
  }
  return 10 * decade;
}

}  // namespace

double ChooseErrorRange(const std::vector<PanelSample>& frames, double floor) {
  const auto skipped = static_cast<std::size_t>(
      std::ceil(kSkippedFraction * static_cast<double>(frames.size())));
  std::vector<double> peaks;
  for (std::size_t k = skipped; k < frames.size(); ++k) {
    double peak = -1;
    for (int i = 0; i < frames[k].e.size(); ++i) {
      if (std::isfinite(frames[k].e(i)))
        peak = std::max(peak, std::fabs(frames[k].e(i)));
    }
    if (peak >= 0) peaks.push_back(peak);
  }
  if (peaks.empty()) return floor;
  const auto rank = static_cast<std::size_t>(
      kPercentile * static_cast<double>(peaks.size() - 1));
  std::nth_element(peaks.begin(),
                   peaks.begin() + static_cast<std::ptrdiff_t>(rank),
                   peaks.end());
  const double wanted = kHeadroom * peaks[rank];
  return wanted > floor ? std::max(floor, RoundUpNice(wanted)) : floor;
}

void ShareErrorScale(std::vector<PanelTrack>& tracks) {
  double largest = 0;
  for (const PanelTrack& t : tracks)
    largest = std::max(largest, ChooseErrorRange(t.frames));
  // The tolerance keeps pow()'s rounding from lifting 1e-3 to 1e-2.
  const double top = largest > 0
                         ? std::pow(10.0, std::ceil(std::log10(largest) - 1e-9))
                         : 1e-2;
  for (PanelTrack& t : tracks) t.error_top = top;
}

}  // namespace rfpt::render

// Method §10's statistics of a sample of one metric.
#include "sweep/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/random.h"

namespace rfpt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

size_t Draw(RandomStream& rng, size_t n) {
  return std::min(n - 1,
                  static_cast<size_t>(rng.Uniform() * static_cast<double>(n)));
}

std::pair<double, double> Interval(std::vector<double>& statistics) {
  std::sort(statistics.begin(), statistics.end());
  return {SortedQuantile(statistics, 0.025), SortedQuantile(statistics, 0.975)};
}

}  // namespace

double SortedQuantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  if (fraction == 0) return sorted[below];
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return SortedQuantile(values, 0.5);
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double InterquartileMean(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t cut = values.size() / 4;
  return Mean(std::vector<double>(values.begin() + static_cast<long>(cut),
                                  values.end() - static_cast<long>(cut)));
}

double ConditionalValueAtRisk(std::vector<double> values, double alpha) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  // The tolerance keeps 0.1 · 10 from rounding up to 2.
  const auto worst = static_cast<size_t>(std::max(
      1.0, std::ceil((1 - alpha) * static_cast<double>(values.size()) - 1e-9)));
  return Mean(std::vector<double>(values.end() - static_cast<long>(worst),
                                  values.end()));
}

std::pair<double, double> BootstrapMeanInterval(
    const std::vector<double>& values, int resamples, uint64_t seed,
    std::string_view stream) {
  if (values.empty()) return {kNaN, kNaN};
  RandomStream rng(seed, 0, stream);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& m : means) {
    double sum = 0;
    for (size_t i = 0; i < values.size(); ++i)
      sum += values[Draw(rng, values.size())];
    m = sum / static_cast<double>(values.size());
  }
  return Interval(means);
}

double ProbabilityOfImprovement(const std::vector<double>& a,
                                const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return kNaN;
  double wins = 0;
  for (size_t i = 0; i < n; ++i) {
    if (a[i] < b[i]) {
      wins += 1;
    } else if (a[i] == b[i]) {
      wins += 0.5;
    }
  }
  return wins / static_cast<double>(n);
}

std::pair<double, double> BootstrapImprovementInterval(
    const std::vector<double>& a, const std::vector<double>& b, int resamples,
    uint64_t seed, std::string_view stream) {
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return {kNaN, kNaN};
  RandomStream rng(seed, 0, stream);
  std::vector<double> p(static_cast<size_t>(resamples));
  std::vector<double> ra(n), rb(n);
  for (double& v : p) {
    for (size_t i = 0; i < n; ++i) {
      const size_t k = Draw(rng, n);
      ra[i] = a[k];
      rb[i] = b[k];
    }
    v = ProbabilityOfImprovement(ra, rb);
  }
  return Interval(p);
}

}  // namespace rfpt

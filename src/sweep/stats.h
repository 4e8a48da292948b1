// Method §10's statistics of a sample of one metric (smaller is better).
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace rfpt {

// Type-7 (linear interpolation) quantile of `sorted` at q ∈ [0, 1]; NaN when
// empty.
double SortedQuantile(const std::vector<double>& sorted, double q);
double Median(std::vector<double> values);
// The interquartile mean: the mean after dropping ⌊n/4⌋ values at each end.
double InterquartileMean(std::vector<double> values);
double Mean(const std::vector<double>& values);
// CVaR at level α: the mean of the worst (largest) ⌈(1 − α) n⌉ values.
double ConditionalValueAtRisk(std::vector<double> values, double alpha = 0.9);

// The 95 % percentile-bootstrap interval of the mean: `resamples` resamples
// with replacement drawn from RandomStream(seed, 0, stream), the 2.5 % and
// 97.5 % type-7 quantiles of their means. {NaN, NaN} when empty.
std::pair<double, double> BootstrapMeanInterval(
    const std::vector<double>& values, int resamples, uint64_t seed,
    std::string_view stream);

// P(a < b) over paired samples (a[i], b[i]), ties counting ½; +inf is a
// diverged run (worse than any finite value, tied with another). NaN when
// empty.
double ProbabilityOfImprovement(const std::vector<double>& a,
                                const std::vector<double>& b);
// Its 95 % percentile-bootstrap interval over resampled pairs.
std::pair<double, double> BootstrapImprovementInterval(
    const std::vector<double>& a, const std::vector<double>& b, int resamples,
    uint64_t seed, std::string_view stream);

// The report's resampling: 2000 resamples, seed 0 (method §10).
inline constexpr int kBootstrapResamples = 2000;
inline constexpr uint64_t kBootstrapSeed = 0;

}  // namespace rfpt

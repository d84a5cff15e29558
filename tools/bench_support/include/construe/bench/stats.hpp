#pragma once
// Order statistics of repeated timings, so that every benchmark's "median [p10, p90]" means
// the same thing: the nearest-rank quantile, rounded to the closest rank.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace construe::bench {

// The q-quantile (q in 0..1) of the samples; 0 for no samples.
inline double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(samples.size() - 1);
  return samples[static_cast<std::size_t>(rank + 0.5)];
}

inline double median(const std::vector<double>& samples) {
  return quantile(samples, 0.5);
}

struct Spread {
  double median = 0, p10 = 0, p90 = 0;
};

inline Spread spread(const std::vector<double>& samples) {
  return {quantile(samples, 0.5), quantile(samples, 0.1), quantile(samples, 0.9)};
}

}  // namespace construe::bench

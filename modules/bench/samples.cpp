// Nearest-rank percentiles from samples and from bins.
#include "bench/samples.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pp::bench {

namespace {
// The 1-based rank of percentile p among n values (at least 1).
uint64_t rank_of(double p, uint64_t n) {
  // Multiply first and allow for rounding, so 99.9 % of 1000 is rank 999, not 1000.
  const auto r = static_cast<uint64_t>(std::ceil(p / 100.0 * static_cast<double>(n) - 1e-9));
  return std::clamp<uint64_t>(r, 1, n);
}
}  // namespace

double percentile_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  return sorted[rank_of(p, sorted.size()) - 1];
}

Summary summarize(std::vector<double> samples) {
  Summary s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.n = samples.size();
  s.min = samples.front();
  s.max = samples.back();
  s.p50 = percentile_sorted(samples, 50.0);
  s.p99 = percentile_sorted(samples, 99.0);
  s.p999 = percentile_sorted(samples, 99.9);
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(s.n);
  return s;
}

Summary summarize_bins(const std::vector<Bin>& bins, uint64_t overflow, double min_value, double max_value,
                       double mean) {
  Summary s;
  uint64_t total = overflow;
  for (const Bin& b : bins) total += b.count;
  if (total == 0) return s;
  s.n = total;
  s.min = min_value;
  s.max = max_value;
  s.mean = mean;
  auto at = [&](double p) {
    const uint64_t rank = rank_of(p, total);
    uint64_t seen = 0;
    for (const Bin& b : bins) {
      seen += b.count;
      if (seen >= rank) return std::clamp(b.upper, min_value, max_value);
    }
    return max_value;  // among the overflows
  };
  s.p50 = at(50.0);
  s.p99 = at(99.0);
  s.p999 = at(99.9);
  return s;
}

Series make_series(std::string key, std::string label, std::vector<double> samples, std::string unit,
                   std::string note) {
  Series s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.unit = std::move(unit);
  s.summary = summarize(samples);
  s.samples = std::move(samples);
  s.note = std::move(note);
  return s;
}

}  // namespace pp::bench

// Latency samples and their summary: exact nearest-rank percentiles from every sample, or from
// histogram bins when only a histogram exists (cyclictest's 1 us buckets, rt::Histogram's
// log-linear ones), so every benchmark reports the same figures the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pp::bench {

struct Summary {
  std::size_t n = 0;
  double min = 0.0, p50 = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0, mean = 0.0;
};

// One histogram bin: values in [lower, upper), in the series' unit.
struct Bin {
  double lower = 0.0;
  double upper = 0.0;
  uint64_t count = 0;
};

// Nearest rank on sorted values: the smallest value with at least p % of them at or below it.
double percentile_sorted(const std::vector<double>& sorted, double p);
Summary summarize(std::vector<double> samples);
// From bins in increasing order: a percentile is the upper bound of the bin holding its rank,
// clamped to [min_value, max_value] (the true extremes, which a histogram keeps separately).
// overflow: values above the last bin; a rank among them reports max_value.
Summary summarize_bins(const std::vector<Bin>& bins, uint64_t overflow, double min_value, double max_value,
                       double mean);

// One measured quantity: a row of the table, a key in the JSON, a panel in the plot.
struct Series {
  std::string key;    // JSON key, e.g. "iceoryx"
  std::string label;  // table row, e.g. "iceoryx, publish in place"
  std::string unit = "us";
  std::vector<double> samples;  // every sample, when kept
  std::vector<Bin> bins;        // the histogram, when the samples are not kept
  uint64_t overflow = 0;        // with bins: values above the last bin
  Summary summary;
  std::string note;  // e.g. "cpu time", "bucket upper bounds (within 3.1 %)"
};

// A series from every sample (the summary is computed here).
Series make_series(std::string key, std::string label, std::vector<double> samples, std::string unit = "us",
                   std::string note = "");

}  // namespace pp::bench

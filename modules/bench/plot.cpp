// Histogram plots (PNG) of a section's series: one panel each, log-scaled counts, the x axis up to
// a little past the p99.9 (the rest counted in a last "beyond" bar), p50/p99/p99.9 marked.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/report.hpp"

namespace pp::bench {

namespace {
constexpr int kWidth = 1000;
constexpr int kPanel = 170;
constexpr int kLeft = 70, kRight = 20, kTop = 34, kBottom = 28;
constexpr int kBars = 100;

struct Rebinned {
  std::vector<double> counts = std::vector<double>(kBars, 0.0);
  double beyond = 0.0;  // values above hi
  double hi = 1.0;
};

// The axis a series would get on its own: a little past its p99.9, or its max if that is nearer.
double axis_end(const Series& s) {
  const Summary& m = s.summary;
  const double hi = std::max({m.p999 * 1.3, m.p99 * 1.5, 1e-9});
  return m.max < hi ? std::max(m.max * 1.02, 1e-9) : hi;
}

Rebinned rebin(const Series& s, double hi) {
  Rebinned r;
  r.hi = hi;
  auto add = [&](double v, double n) {
    if (v > r.hi) {
      r.beyond += n;
      return;
    }
    const int i = std::clamp(static_cast<int>(v / r.hi * kBars), 0, kBars - 1);
    r.counts[static_cast<std::size_t>(i)] += n;
  };
  if (!s.samples.empty()) {
    for (double v : s.samples) add(v, 1.0);
  } else {
    for (const Bin& b : s.bins) add(0.5 * (b.lower + b.upper), static_cast<double>(b.count));
    r.beyond += static_cast<double>(s.overflow);
  }
  return r;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 1 ? "%.3f" : (v < 10 ? "%.2f" : (v < 1000 ? "%.1f" : "%.0f")), v);
  return buf;
}

void draw_panel(cv::Mat& img, int y0, const Series& s, double hi) {
  const Rebinned r = rebin(s, hi);
  const int x0 = kLeft, x1 = kWidth - kRight - 40;  // room for the "beyond" bar
  const int top = y0 + kTop, bottom = y0 + kPanel - kBottom;
  const cv::Scalar ink(40, 40, 40), grid(220, 220, 220), bar(180, 120, 40);
  double peak = r.beyond;
  for (double c : r.counts) peak = std::max(peak, c);
  const double scale = std::log10(1.0 + std::max(peak, 1.0));
  auto height = [&](double c) { return static_cast<int>((bottom - top) * std::log10(1.0 + c) / scale); };

  std::string title = s.label + "  (n=" + std::to_string(s.summary.n) + ", p50 " + fmt(s.summary.p50) + ", p99 " +
                      fmt(s.summary.p99) + ", p99.9 " + fmt(s.summary.p999) + ", max " + fmt(s.summary.max) + " " +
                      s.unit + ")";
  cv::putText(img, title, {x0, y0 + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  for (int k = 0; k <= 4; ++k) {
    const int x = x0 + (x1 - x0) * k / 4;
    cv::line(img, {x, top}, {x, bottom}, grid, 1);
    cv::putText(img, fmt(r.hi * k / 4.0), {k == 4 ? x - 30 : x - 14, bottom + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.38, ink,
                1, cv::LINE_AA);
  }
  cv::putText(img, s.unit, {8, bottom + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.38, ink, 1, cv::LINE_AA);
  cv::putText(img, "log n", {8, top + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.38, ink, 1, cv::LINE_AA);
  const double w = static_cast<double>(x1 - x0) / kBars;
  for (int i = 0; i < kBars; ++i) {
    const double c = r.counts[static_cast<std::size_t>(i)];
    if (c <= 0) continue;
    const int xa = x0 + static_cast<int>(i * w), xb = std::max(xa + 1, x0 + static_cast<int>((i + 1) * w) - 1);
    cv::rectangle(img, {xa, bottom - std::max(1, height(c))}, {xb, bottom}, bar, cv::FILLED);
  }
  if (r.beyond > 0) {
    cv::rectangle(img, {x1 + 12, bottom - std::max(1, height(r.beyond))}, {x1 + 30, bottom}, cv::Scalar(60, 60, 200),
                  cv::FILLED);
    cv::putText(img, ">", {x1 + 16, top + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  const std::pair<double, cv::Scalar> marks[] = {{s.summary.p50, cv::Scalar(60, 160, 60)},
                                                 {s.summary.p99, cv::Scalar(0, 140, 255)},
                                                 {s.summary.p999, cv::Scalar(40, 40, 220)}};
  for (const auto& [v, color] : marks) {
    if (v > r.hi) continue;
    const int x = x0 + static_cast<int>((x1 - x0) * v / r.hi);
    cv::line(img, {x, top}, {x, bottom}, color, 1, cv::LINE_AA);
  }
  cv::line(img, {x0, bottom}, {x1, bottom}, ink, 1);
}
}  // namespace

Result<std::string> write_plot(const Section& section, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir + ": " + ec.message()};
  std::vector<const Series*> shown;
  for (const Series& s : section.series) {
    if (s.summary.n > 0) shown.push_back(&s);
  }
  const int rows = std::max<int>(1, static_cast<int>(shown.size()));
  constexpr int kHeader = 46;
  cv::Mat img(kHeader + rows * kPanel, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, section.title, {10, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "counts on a log scale; green p50, orange p99, red p99.9; the last bar: beyond the axis", {10, 38},
              cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  double shared = 0.0;
  for (const Series* s : shown) shared = std::max(shared, axis_end(*s));
  for (std::size_t i = 0; i < shown.size(); ++i) {
    draw_panel(img, kHeader + static_cast<int>(i) * kPanel, *shown[i],
               section.same_axis ? shared : axis_end(*shown[i]));
  }
  const std::string path = dir + "/bench_" + section.name + ".png";
  bool ok = false;
  try {
    ok = cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
  } catch (const cv::Exception& e) {
    return Error{"cannot write " + path + ": " + e.what()};
  }
  if (!ok) return Error{"cannot write " + path};
  return path;
}

}  // namespace pp::bench

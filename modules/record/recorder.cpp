// The Recorder's bookkeeping: the static map is drawn once, trajectories are drawn incrementally
// onto a "trail" picture as frames arrive, and each video frame or final PNG is that trail plus
// the current doors, objects, scan and robot on top. OpenCV errors become values, never crashes.
#include "record/recorder.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "record/drawing.hpp"

namespace pp::record {

namespace {

constexpr const char* kWindow = "picopilot";

int even(int v) { return v + (v & 1); }

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string time_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %.1f s", t);
  return buf;
}

// A polyline drawn as it grows: a point closer than a pixel to the last drawn one is skipped.
struct Trail {
  bool has_last = false;
  cv::Point2d last;
  void add(cv::Mat& img, cv::Point2d p, const cv::Scalar& c, int thickness) {
    if (!has_last) {
      last = p;
      has_last = true;
      return;
    }
    if (std::hypot(p.x - last.x, p.y - last.y) < 1.0) return;
    detail::line(img, last, p, c, thickness);
    last = p;
  }
};

}  // namespace

struct Recorder::Impl {
  map::Map map;
  Options options;
  detail::View view;
  int map_width = 0, width = 0, height = 0;
  cv::Mat base;   // static map
  cv::Mat trail;  // base + trajectories so far
  Trail truth, estimate;
  std::optional<Frame> last;
  std::vector<Visit> visits;
  std::vector<ContactMark> contacts;
  std::vector<OpeningMark> openings;
  std::size_t frames = 0;
  cv::VideoWriter video;
  std::string video_error;
  bool viewing = false;

  cv::Mat compose(const std::string& second_title) const {
    cv::Mat img = trail.clone();
    if (last) {
      detail::draw_doors(img, map, last->doors_closed, view);
      detail::draw_objects(img, *last, view);
      detail::draw_scan(img, last->scan_world, view);
      if (last->estimate) detail::draw_robot(img, *last->estimate, detail::colour::kEstimate, true, view);
      detail::draw_robot(img, last->truth, detail::colour::kTruth, false, view);
    } else {
      detail::draw_doors(img, map, {}, view);
    }
    detail::draw_visits(img, visits, view);
    detail::draw_contacts(img, contacts, view);
    detail::draw_openings(img, openings, view);
    detail::draw_legend(img, map_width);
    detail::draw_title(img, options.title, second_title, last ? time_text(last->t) : std::string());
    return img;
  }
};

Recorder::Recorder(const map::Map& map, Options options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.map = map;
  m.options = std::move(options);
  if (m.options.pixels_per_metre <= 0.0) m.options.pixels_per_metre = 60.0;
  if (m.options.margin_m < 0.0) m.options.margin_m = 0.0;
  if (m.options.video_every_n < 1) m.options.video_every_n = 1;
  const map::Bounds& b = map.bounds;
  const double ppm = m.options.pixels_per_metre, margin = m.options.margin_m;
  m.view = {b.min_x, b.max_y, margin, ppm, kTitleHeight};
  m.map_width = static_cast<int>(std::ceil((b.max_x - b.min_x + 2 * margin) * ppm));
  const int map_height = static_cast<int>(std::ceil((b.max_y - b.min_y + 2 * margin) * ppm));
  m.width = even(m.map_width + kLegendWidth);
  m.height = even(kTitleHeight + std::max(map_height, kLegendHeight));
  m.base = cv::Mat(m.height, m.width, CV_8UC3, detail::colour::kBackground);
  detail::draw_static(m.base, m.map, m.view, m.options);
  m.trail = m.base.clone();

  if (!m.options.video_path.empty()) {
    const int fourcc = ends_with(m.options.video_path, ".mp4") ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                                               : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    try {
      m.video.open(m.options.video_path, fourcc, m.options.video_fps, cv::Size(m.width, m.height), true);
    } catch (const cv::Exception& e) {
      m.video_error = m.options.video_path + ": cannot open the video: " + e.what();
    }
    if (m.video_error.empty() && !m.video.isOpened()) {
      m.video_error = m.options.video_path + ": cannot open the video for writing (MJPG needs .avi)";
    }
  }
  if (m.options.view && display_available()) {
    try {
      cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);
      m.viewing = true;
    } catch (const cv::Exception&) {
      m.viewing = false;
    }
  }
}

Recorder::~Recorder() { finish(); }

void Recorder::add_frame(const Frame& frame) {
  Impl& m = *impl_;
  m.truth.add(m.trail, m.view.px(position(frame.truth)), detail::colour::kTruth, 2);
  if (frame.estimate) {
    m.estimate.add(m.trail, m.view.px(position(*frame.estimate)), detail::colour::kEstimate, 1);
  } else {
    m.estimate.has_last = false;  // a gap in the belief breaks the line
  }
  m.last = frame;
  ++m.frames;
  const bool frame_due = (m.frames - 1) % static_cast<std::size_t>(m.options.video_every_n) == 0;
  if (!frame_due || (!m.video.isOpened() && !m.viewing)) return;
  const cv::Mat img = m.compose("");
  if (m.video.isOpened()) m.video.write(img);
  if (m.viewing) {
    try {
      cv::imshow(kWindow, img);
      cv::waitKey(1);
    } catch (const cv::Exception&) {
      m.viewing = false;
    }
  }
}

void Recorder::add_visit(const Visit& visit) { impl_->visits.push_back(visit); }
void Recorder::add_contact(const ContactMark& contact) { impl_->contacts.push_back(contact); }
void Recorder::add_opening(const OpeningMark& opening) { impl_->openings.push_back(opening); }

Result<std::string> Recorder::write_png(const std::string& path, const std::string& result) const {
  try {
    const cv::Mat img = impl_->compose(result);
    if (!cv::imwrite(path, img)) return Error{path + ": cannot write the picture"};
  } catch (const cv::Exception& e) {
    return Error{path + ": cannot write the picture: " + e.what()};
  }
  return path;
}

void Recorder::finish() {
  if (!impl_) return;
  if (impl_->video.isOpened()) impl_->video.release();
  if (impl_->viewing) {
    try {
      cv::destroyWindow(kWindow);
    } catch (const cv::Exception&) {
    }
    impl_->viewing = false;
  }
}

int Recorder::width() const { return impl_->width; }
int Recorder::height() const { return impl_->height; }
std::size_t Recorder::frame_count() const { return impl_->frames; }
bool Recorder::video_open() const { return impl_->video.isOpened(); }
const std::string& Recorder::video_error() const { return impl_->video_error; }
bool Recorder::viewing() const { return impl_->viewing; }

Vec2 Recorder::to_pixel(Vec2 p) const {
  const cv::Point2d q = impl_->view.px(p);
  return {q.x, q.y};
}

}  // namespace pp::record

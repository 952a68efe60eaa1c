// Pictures of a run: a Recorder is fed the world state every step and draws a top view of the run
// (PNG at the end, optionally an MJPG video and a live window). Its inputs are plain structs of its
// own, so it depends on the map but not on the simulator. Not for real-time threads: it allocates
// and draws; feed it from the thread that steps the simulation or from a recording thread.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"
#include "map/map.hpp"

namespace pp::record {

struct BoxShape {  // a rectangle centred on pose: length along the pose's x, width along its y
  Pose2 pose;
  double length = 0.4;
  double width = 0.4;
};

struct DiscShape {  // a walking person
  Vec2 centre;
  double radius = 0.2;
};

// The world at one step. Everything in the map frame.
struct Frame {
  double t = 0.0;                  // simulated time, s
  Pose2 truth;                     // the robot's true pose
  std::optional<Pose2> estimate;   // the controller's belief, when it has one
  std::vector<Vec2> scan_world;    // laser hit points (see scan_to_world)
  std::vector<bool> doors_closed;  // per map door; missing entries count as open
  std::vector<BoxShape> boxes;     // unknown static obstacles
  std::vector<BoxShape> actors;    // moving rectangles (the original simulator's objects)
  std::vector<DiscShape> people;
};

// An announcement "I arrived at cabinet N" and the referee's verdict.
struct Visit {
  int cabinet = 0;
  double t = 0.0;
  Pose2 pose;       // true pose at the announcement
  bool ok = false;  // right cabinet, inside its square, facing it
};

// A contact onset: where the robot was, and whether it moved into the object (else: struck).
struct ContactMark {
  Pose2 pose;
  bool robot = true;
};

// An opening the escape mission remembered (its entrance, map frame) and what it made of it.
struct OpeningMark {
  enum class Kind { candidate, dead_end, exit };
  Segment entrance;
  int index = 0;  // the mission's number for it, as in its events
  Kind kind = Kind::candidate;
};

struct Options {
  double pixels_per_metre = 60.0;
  double margin_m = 0.4;               // around the map bounds
  std::string title;                   // first title line, e.g. "hospital  cabinets 1 3 6  seed 1"
  std::optional<Segment> finish_line;  // escape: drawn as a dashed line
  std::vector<int> cabinets;           // hospital: the requested order, marked on the cabinets
  std::string video_path;              // empty: no video; written as MJPG (use .avi)
  int video_every_n = 3;               // one video frame per this many add_frame calls
  double video_fps = 10.0;
  bool view = false;  // live window, only when $DISPLAY or $WAYLAND_DISPLAY is set
};

// Picture layout: a title bar on top, the map below it, the legend in a column on the right.
// width  = ceil((max_x - min_x + 2 margin) * ppm) + kLegendWidth, rounded up to even;
// height = kTitleHeight + max(ceil((max_y - min_y + 2 margin) * ppm), kLegendHeight), rounded up to even.
constexpr int kTitleHeight = 44;
constexpr int kLegendWidth = 180;
constexpr int kLegendHeight = 350;

class Recorder {
 public:
  Recorder(const map::Map& map, Options options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // One simulation step: extends the trajectories; every video_every_n-th call writes a video
  // frame and refreshes the live window.
  void add_frame(const Frame& frame);
  void add_visit(const Visit& visit);
  void add_contact(const ContactMark& contact);
  void add_opening(const OpeningMark& opening);

  // Draws the whole run (map, last frame's doors/objects/scan/robot, both trajectories, visits,
  // legend, title with `result` as its second line) and writes it as PNG. Returns the path.
  Result<std::string> write_png(const std::string& path, const std::string& result) const;
  // Closes the video file and the window. Called by the destructor too.
  void finish();

  int width() const;
  int height() const;
  std::size_t frame_count() const;
  bool video_open() const;
  const std::string& video_error() const;  // why the video could not be opened, else empty
  bool viewing() const;                    // the live window is in use

  // Where map point p lands in the picture (pixel column, row; fractional).
  Vec2 to_pixel(Vec2 p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Appends the hit points of a scan (robot-frame beams, laser at the base centre) in the map frame,
// given the pose the scan was taken from. Readings outside [range_min, range_max] or not finite
// are "no return" and skipped.
void scan_to_world(const float* ranges, std::size_t count, double angle_min, double angle_increment, double range_min,
                   double range_max, const Pose2& pose, std::vector<Vec2>& out);

}  // namespace pp::record

// The recorder writes a PNG of the expected size with the walls, the trajectory and the objects
// where they belong, a video with the expected number of frames, and never needs a display.
#include "record/recorder.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

using pp::Vec2;
using pp::record::Recorder;

namespace {

// A 4 x 3 room with an inner wall from (2, 0) to (2, 1.5) and a door polygon across (3..3.5, 2.9..3.0).
const char* kRoom = R"({
  "points": [
    {"x": 0.0, "y": 0.0}, {"x": 4.0, "y": 0.0}, {"x": 4.0, "y": 3.0}, {"x": 0.0, "y": 3.0},
    {"x": 2.0, "y": 0.0}, {"x": 2.0, "y": 1.5},
    {"x": 3.0, "y": 2.9}, {"x": 3.5, "y": 2.9}, {"x": 3.5, "y": 3.0}, {"x": 3.0, "y": 3.0}
  ],
  "walls": [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5]],
  "doors": [ [[6, 7], [7, 8], [8, 9], [9, 6]] ]
})";

pp::map::Map room() {
  auto m = pp::map::parse_map(kRoom, "room.json");
  REQUIRE(m.ok());
  return *m;
}

const std::string kOut = RECORD_OUT_DIR;

cv::Vec3b at(const cv::Mat& img, Vec2 px) {
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(px.y)), static_cast<int>(std::lround(px.x)));
}

bool white(cv::Vec3b c) { return c[0] == 255 && c[1] == 255 && c[2] == 255; }
bool dark(cv::Vec3b c) { return c[0] < 120 && c[1] < 120 && c[2] < 120; }
bool blueish(cv::Vec3b c) { return c[0] > 120 && c[2] < 100 && c[0] > c[1] + 40; }
bool grey(cv::Vec3b c) { return c[0] == c[1] && c[1] == c[2] && c[0] < 200 && c[0] > 100; }
bool reddish(cv::Vec3b c) { return c[2] > 150 && c[0] < 80 && c[1] < 80; }

}  // namespace

TEST_CASE("the picture has the documented size", "[record]") {
  pp::record::Options o;
  o.pixels_per_metre = 50.0;
  o.margin_m = 0.5;
  Recorder r(room(), o);
  // Map 4 x 3 m plus 0.5 m margins: 250 x 200 px; legend column and title bar added.
  CHECK(r.width() == 250 + pp::record::kLegendWidth);
  CHECK(r.height() == pp::record::kTitleHeight + std::max(200, pp::record::kLegendHeight));
  CHECK(r.to_pixel({0.0, 3.0}).x == Approx(25.0));
  CHECK(r.to_pixel({0.0, 3.0}).y == Approx(pp::record::kTitleHeight + 25.0));
  CHECK(r.to_pixel({4.0, 0.0}).x == Approx(225.0));
  CHECK(r.to_pixel({4.0, 0.0}).y == Approx(pp::record::kTitleHeight + 175.0));
}

TEST_CASE("a frame is drawn where the world is", "[record]") {
  pp::record::Options o;
  o.pixels_per_metre = 50.0;
  o.margin_m = 0.5;
  o.title = "test room";
  Recorder r(room(), o);
  // The robot drives along y = 0.75 from x = 0.5 to 1.5 (30 steps), the belief 0.5 m above.
  for (int i = 0; i <= 30; ++i) {
    pp::record::Frame f;
    f.t = i * 0.1;
    f.truth = {0.5 + i / 30.0, 0.75, 0.0};
    f.estimate = pp::Pose2{0.5 + i / 30.0, 1.25, 0.0};
    f.doors_closed = {true};
    f.boxes = {{{3.0, 0.75, 0.0}, 0.4, 0.4}};
    f.scan_world = {{1.0, 2.5}};
    r.add_frame(f);
  }
  r.add_visit({0, 3.0, {1.5, 0.75, 0.0}, true});
  const std::string path = kOut + "/frame_test.png";
  std::remove(path.c_str());
  const auto written = r.write_png(path, "result: test");
  REQUIRE(written.ok());
  CHECK(*written == path);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(img.cols == r.width());
  CHECK(img.rows == r.height());
  CHECK(r.frame_count() == 31);
  // Walls: the middle of the outer south wall, of the east wall and of the inner wall.
  CHECK(dark(at(img, r.to_pixel({1.2, 0.0}))));
  CHECK(dark(at(img, r.to_pixel({4.0, 1.2}))));
  CHECK(dark(at(img, r.to_pixel({2.0, 0.6}))));
  // Free floor stays background (off the 1 m grid lines and away from everything drawn).
  CHECK(white(at(img, r.to_pixel({2.7, 2.3}))));
  CHECK(white(at(img, r.to_pixel({0.3, 2.3}))));
  // The true trajectory is blue at its middle; the box is grey; the closed door red.
  CHECK(blueish(at(img, r.to_pixel({0.8, 0.75}))));
  CHECK(grey(at(img, r.to_pixel({3.0, 0.75}))));
  CHECK(reddish(at(img, r.to_pixel({3.25, 2.95}))));
  // The scan point is green.
  const cv::Vec3b s = at(img, r.to_pixel({1.0, 2.5}));
  CHECK(s[1] > 120);
  CHECK(s[0] < 100);
  CHECK(s[2] < 100);
}

TEST_CASE("an open door is not drawn solid", "[record]") {
  Recorder r(room(), {});
  pp::record::Frame f;
  f.truth = {1.0, 1.0, 0.0};
  f.doors_closed = {false};
  r.add_frame(f);
  const std::string path = kOut + "/open_door_test.png";
  REQUIRE(r.write_png(path, "").ok());
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(white(at(img, r.to_pixel({3.25, 2.95}))));
}

TEST_CASE("a video gets one frame every N steps", "[record]") {
  pp::record::Options o;
  o.video_path = kOut + "/video_test.avi";
  o.video_every_n = 4;
  std::remove(o.video_path.c_str());
  {
    Recorder r(room(), o);
    REQUIRE(r.video_error().empty());
    REQUIRE(r.video_open());
    for (int i = 0; i < 20; ++i) {
      pp::record::Frame f;
      f.t = i * 0.1;
      f.truth = {0.5 + 0.05 * i, 0.75, 0.1 * i};
      r.add_frame(f);
    }
    r.finish();
    CHECK_FALSE(r.video_open());
  }
  cv::VideoCapture in(o.video_path);
  REQUIRE(in.isOpened());
  int frames = 0;
  cv::Mat img;
  while (in.read(img)) ++frames;
  CHECK(frames == 5);  // steps 0, 4, 8, 12, 16
}

TEST_CASE("an unwritable video or picture is an error, not a crash", "[record]") {
  pp::record::Options o;
  o.video_path = "/nonexistent/dir/v.avi";
  Recorder r(room(), o);
  CHECK_FALSE(r.video_open());
  CHECK_FALSE(r.video_error().empty());
  pp::record::Frame f;
  r.add_frame(f);
  const auto w = r.write_png("/nonexistent/dir/p.png", "");
  REQUIRE_FALSE(w.ok());
  CHECK(w.error().rfind("/nonexistent/dir/p.png: cannot write the picture", 0) == 0);
}

TEST_CASE("the live view without a display is quietly off", "[record]") {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  pp::record::Options o;
  o.view = true;
  Recorder r(room(), o);
  CHECK_FALSE(r.viewing());
  r.add_frame({});
  if (saved) setenv("DISPLAY", keep.c_str(), 1);
}

TEST_CASE("scan points: beams to map points, no-return readings skipped", "[record]") {
  const float ranges[5] = {1.0f, 0.0f, 2.0f, 20.0f, NAN};
  std::vector<Vec2> out;
  // Beams at -pi/2, 0, +pi/2, pi, 3pi/2 from a robot at (1, 1) facing +y.
  pp::record::scan_to_world(ranges, 5, -pp::kPi / 2, pp::kPi / 2, 0.01, 10.0, {1.0, 1.0, pp::kPi / 2}, out);
  REQUIRE(out.size() == 2);
  CHECK(out[0].x == Approx(2.0));  // to the robot's right = +x
  CHECK(out[0].y == Approx(1.0));
  CHECK(out[1].x == Approx(-1.0));  // to its left, 2 m
  CHECK(out[1].y == Approx(1.0));
}

TEST_CASE("a contact is marked where the robot was: red when it drove in, orange when struck", "[record]") {
  Recorder r(room(), {});
  pp::record::Frame f;
  f.truth = {1.0, 1.0, 0.0};
  r.add_frame(f);
  r.add_contact({{3.0, 2.0, 0.0}, true});
  r.add_contact({{1.0, 2.2, 0.0}, false});
  const std::string path = kOut + "/contact_test.png";
  REQUIRE(r.write_png(path, "").ok());
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  const Vec2 robot = r.to_pixel({3.0, 2.0}) + Vec2{10.0, 0.0};  // on the ring (10 px)
  const Vec2 struck = r.to_pixel({1.0, 2.2}) + Vec2{10.0, 0.0};
  CHECK(reddish(at(img, robot)));
  const cv::Vec3b o = at(img, struck);  // orange: red high, green middling, blue low
  CHECK(o[2] > 200);
  CHECK(o[1] > 90);
  CHECK(o[1] < 190);
  CHECK(o[0] < 60);
  CHECK(white(at(img, r.to_pixel({3.0, 2.0}) + Vec2{25.0, -25.0})));
}

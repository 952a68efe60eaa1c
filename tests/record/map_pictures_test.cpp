// Draws every shipped map and a few generated escape rooms into the build folder (pictures/),
// checking that each picture is written and that its walls are drawn.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "map/escape_generator.hpp"
#include "record/recorder.hpp"

namespace {

const std::string kMaps = std::string(PICOPILOT_SOURCE_DIR) + "/maps/";
const std::string kPictures = std::string(RECORD_OUT_DIR) + "/pictures/";

// Every wall's midpoint is drawn dark.
void check_walls_drawn(const pp::record::Recorder& r, const pp::map::Map& m, const std::string& path) {
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(img.cols == r.width());
  CHECK(img.rows == r.height());
  for (const auto& w : m.walls) {
    const pp::Vec2 px = r.to_pixel(0.5 * (w.a + w.b));
    const cv::Vec3b& c = img.at<cv::Vec3b>(static_cast<int>(std::lround(px.y)), static_cast<int>(std::lround(px.x)));
    CHECK(static_cast<int>(c[0]) + c[1] + c[2] < 3 * 140);
  }
}

}  // namespace

TEST_CASE("pictures of the shipped maps", "[record][maps]") {
  std::filesystem::create_directories(kPictures);
  for (const char* name : {"hospital", "escape_room_1", "escape_room_2", "open_room"}) {
    INFO(name);
    const auto m = pp::map::load_map(kMaps + name + ".json");
    REQUIRE(m.ok());
    pp::record::Options o;
    o.pixels_per_metre = 70.0;
    o.title = std::string("maps/") + name + ".json";
    if (std::string(name) == "hospital") o.cabinets = {1, 3, 6};
    if (std::string(name) == "escape_room_1") o.finish_line = pp::Segment{{7.0, 2.0}, {7.0, 3.0}};
    if (std::string(name) == "escape_room_2") o.finish_line = pp::Segment{{0.3, -3.0}, {0.9, -3.0}};
    pp::record::Recorder r(*m, o);
    if (std::string(name) == "hospital") {
      pp::record::Frame f;
      f.truth = {3.25, -2.5, 1.2};
      f.doors_closed = std::vector<bool>(m->doors.size(), false);
      f.doors_closed[1] = true;
      r.add_frame(f);
    }
    const std::string path = kPictures + name + ".png";
    REQUIRE(r.write_png(path, std::to_string(m->walls.size()) + " walls, " + std::to_string(m->cabinets.size()) +
                                  " cabinets, " + std::to_string(m->doors.size()) + " doors")
                .ok());
    check_walls_drawn(r, *m, path);
  }
}

TEST_CASE("pictures of generated escape rooms", "[record][maps]") {
  std::filesystem::create_directories(kPictures);
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto room = pp::map::generate_escape_room(seed);
    pp::record::Options o;
    o.pixels_per_metre = 60.0;
    o.title = "generated escape room, seed " + std::to_string(seed);
    o.finish_line = room.finish_line;
    pp::record::Recorder r(room.map, o);
    pp::record::Frame f;
    f.truth = room.start;
    r.add_frame(f);
    const std::string path = kPictures + "escape_seed_" + std::to_string(seed) + ".png";
    char line[160];
    std::snprintf(line, sizeof line, "room %.2f x %.2f, corridor %.2f wide %.2f long", room.room_width,
                  room.room_height, room.corridor_width, room.corridor_length);
    REQUIRE(r.write_png(path, line).ok());
    check_walls_drawn(r, room.map, path);
  }
}

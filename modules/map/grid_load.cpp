// Loads a ROS map_server map (YAML + PGM/PNG) with map_server's interpretation of the pixels, and
// refuses what would mislead every module later: no image, a resolution <= 0, thresholds out of
// order, an image with no known cell, a map beyond the extent every raster is sized for.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/input_file.hpp"
#include "map/grid_map.hpp"
#include "map/yaml_fields.hpp"

namespace pp::map {
namespace {

namespace fs = std::filesystem;
using detail::fmt;
using detail::YamlFailure;

// More cells than this is not a building floor at any sensible resolution (8000 x 8000 cells is
// 200 m at 0.025 m), and would cost every raster built from it gigabytes.
constexpr double kMaxCells = 64e6;

class GridParser {
 public:
  explicit GridParser(std::string path) : path_(std::move(path)) {}

  OccupancyGrid run(const YAML::Node& root) {
    if (!root.IsMap())
      throw YamlFailure{path_ + ": a map_server map must be a YAML mapping (image, resolution, origin, ...)"};
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (k != "image" && k != "resolution" && k != "origin" && k != "occupied_thresh" && k != "free_thresh" &&
          k != "negate" && k != "mode")
        fail(k,
             "unknown key (a map_server map has image, resolution, origin, occupied_thresh, free_thresh, "
             "negate, mode)");
    }
    OccupancyGrid g;
    if (!root["image"]) fail("image", "missing (the image file beside the YAML, e.g. image: hospital.pgm)");
    const std::string image = scalar(root["image"], "image");
    if (image.empty()) fail("image", "is empty (the image file beside the YAML, e.g. image: hospital.pgm)");
    g.resolution = number(root, "resolution");
    if (!(g.resolution > 0.0)) fail("resolution", "must be > 0 (metres per cell), not " + fmt(g.resolution));
    if (!root["origin"]) fail("origin", "missing ([x, y, yaw] of the image's lower-left corner)");
    const YAML::Node o = root["origin"];
    if (!o.IsSequence() || o.size() != 3) fail("origin", "must be [x, y, yaw]");
    double v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = as_number(o[k], "origin[" + std::to_string(k) + "]");
      if (k < 2 && std::abs(v[k]) > kMaxMapCoordinate)
        fail("origin[" + std::to_string(k) + "]",
             fmt(v[k]) + " is outside the map extent (|x|, |y| <= " + fmt(kMaxMapCoordinate) + " m)");
    }
    g.origin = {v[0], v[1], v[2]};
    g.occupied_thresh = number(root, "occupied_thresh");
    g.free_thresh = number(root, "free_thresh");
    if (!(g.free_thresh >= 0.0 && g.free_thresh < g.occupied_thresh && g.occupied_thresh <= 1.0))
      fail("free_thresh", "thresholds out of order: need 0 <= free_thresh < occupied_thresh <= 1, have free_thresh " +
                              fmt(g.free_thresh) + ", occupied_thresh " + fmt(g.occupied_thresh));
    if (root["negate"]) {
      const std::string n = scalar(root["negate"], "negate");
      if (n == "0" || n == "false")
        g.negate = false;
      else if (n == "1" || n == "true")
        g.negate = true;
      else
        fail("negate", "must be 0 or 1, not '" + n + "'");
    }
    if (root["mode"]) {
      const std::string m = scalar(root["mode"], "mode");
      if (m == "trinary")
        g.mode = GridMode::trinary;
      else if (m == "scale")
        g.mode = GridMode::scale;
      else if (m == "raw")
        g.mode = GridMode::raw;
      else
        fail("mode", "must be trinary, scale or raw, not '" + m + "'");
    }
    fs::path img(image);
    if (img.is_relative()) img = fs::path(path_).parent_path() / img;
    g.image = img.lexically_normal().string();
    read_image(g);
    return g;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    detail::yaml_fail(path_, key, message);
  }
  std::string scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "must be a single value");
    return n.Scalar();
  }
  double as_number(const YAML::Node& n, const std::string& key) const { return detail::yaml_number(n, path_, key); }
  double number(const YAML::Node& root, const std::string& key) const {
    if (!root[key]) fail(key, "missing");
    return as_number(root[key], key);
  }

  // map_server: p = (255 - v) / 255 (v / 255 with negate); p > occupied_thresh is occupied,
  // p < free_thresh free, between unknown (scale: partly occupied, which no module here can use,
  // so unknown too). raw: the pixel is the occupancy 0..100 itself, anything else unknown.
  // A fully transparent pixel (alpha 0) is unknown.
  void read_image(OccupancyGrid& g) const {
    if (auto bad = check_input_file(g.image, "the map image")) fail("image", bad->message);
    std::error_code ec;
    if (!fs::is_regular_file(g.image, ec)) fail("image", "'" + g.image + "' does not exist");
    const cv::Mat im = cv::imread(g.image, cv::IMREAD_UNCHANGED);
    if (im.empty()) fail("image", "'" + g.image + "' is not an image OpenCV can read (PGM, PNG)");
    if (im.depth() != CV_8U) fail("image", "'" + g.image + "' must have 8 bits per channel");
    if (static_cast<double>(im.rows) * im.cols > kMaxCells)
      fail("image", "'" + g.image + "' has " + std::to_string(im.cols) + " x " + std::to_string(im.rows) +
                        " cells, more than " + fmt(kMaxCells));
    g.rows = im.rows;
    g.cols = im.cols;
    for (const Vec2 c : {g.corner(0, 0), g.corner(g.rows, 0), g.corner(0, g.cols), g.corner(g.rows, g.cols)})
      if (std::abs(c.x) > kMaxMapCoordinate || std::abs(c.y) > kMaxMapCoordinate)
        fail("resolution", "the image reaches (" + fmt(c.x) + ", " + fmt(c.y) +
                               "), outside the map extent (|x|, |y| <= " + fmt(kMaxMapCoordinate) + " m)");
    g.cells.assign(static_cast<std::size_t>(g.rows) * static_cast<std::size_t>(g.cols), CellState::unknown);
    const int ch = im.channels();
    std::size_t known = 0;
    for (int y = 0; y < im.rows; ++y) {
      const uint8_t* px = im.ptr<uint8_t>(y);
      const int row = g.rows - 1 - y;  // the image's first line is the map's top
      for (int x = 0; x < im.cols; ++x, px += ch) {
        const bool transparent = ch == 4 && px[3] == 0;
        const int colour = ch >= 3 ? (px[0] + px[1] + px[2]) / 3 : px[0];
        CellState s = CellState::unknown;
        if (g.mode == GridMode::raw) {
          if (colour <= 100) {
            const double p = colour / 100.0;
            s = p > g.occupied_thresh ? CellState::occupied
                                      : (p < g.free_thresh ? CellState::free : CellState::unknown);
          }
        } else if (!transparent) {
          const double p = g.negate ? colour / 255.0 : (255.0 - colour) / 255.0;
          s = p > g.occupied_thresh ? CellState::occupied : (p < g.free_thresh ? CellState::free : CellState::unknown);
        }
        if (s != CellState::unknown) ++known;
        g.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(x)] = s;
      }
    }
    if (known == 0)
      fail("image", "'" + g.image + "' is all unknown: no pixel is free or occupied with mode " + mode_name(g.mode) +
                        ", negate " + (g.negate ? "1" : "0") + ", free_thresh " + fmt(g.free_thresh) +
                        ", occupied_thresh " + fmt(g.occupied_thresh));
  }

  std::string path_;
};

}  // namespace

Result<Map> load_grid_map(const std::string& yaml_path, const std::string& side_path) {
  if (auto bad = check_input_file(yaml_path, "the map file")) return *bad;
  std::error_code ec;
  if (!fs::is_regular_file(yaml_path, ec)) return Error{yaml_path + ": cannot open the map file"};
  Map map;
  map.source = yaml_path;
  try {
    map.grid = GridParser(yaml_path).run(YAML::LoadFile(yaml_path));
  } catch (const YamlFailure& f) {
    return Error{f.message};
  } catch (const YAML::Exception& e) {
    return Error{yaml_path + ": not valid YAML: " + e.what()};
  }
  const OccupancyGrid& g = *map.grid;
  map.walls = grid_outline(g);
  Bounds& b = map.bounds;
  b = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Vec2 c : {g.corner(0, 0), g.corner(g.rows, 0), g.corner(0, g.cols), g.corner(g.rows, g.cols)}) {
    b.min_x = std::min(b.min_x, c.x), b.max_x = std::max(b.max_x, c.x);
    b.min_y = std::min(b.min_y, c.y), b.max_y = std::max(b.max_y, c.y);
  }
  if (!side_path.empty()) {
    Result<bool> ok = apply_side_file(map, side_path);
    if (!ok) return Error{ok.error()};
  }
  return map;
}

}  // namespace pp::map

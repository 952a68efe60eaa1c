// Writes a grid map as map_server files (YAML + trinary PGM, as map_saver writes them) and its side
// file, so that a converted course map loads in picopilot and in ROS tools alike.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "map/grid_map.hpp"

namespace pp::map {
namespace {

namespace fs = std::filesystem;

// map_saver's pixel values; with occupied_thresh 0.65 and free_thresh 0.196 they read back as
// occupied, free and unknown.
constexpr uint8_t kOccupiedPixel = 0, kFreePixel = 254, kUnknownPixel = 205;

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[32];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::stod(buf) == v) break;
  }
  return buf;
}

// For comments: four significant digits are enough to read a pose.
std::string brief(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string corners_text(const Polygon& p) {
  std::string out = "[";
  for (std::size_t k = 0; k < p.sides.size(); ++k)
    out += (k ? ", [" : "[") + num(p.sides[k].a.x) + ", " + num(p.sides[k].a.y) + "]";
  return out + "]";
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

std::string side_file_for(const std::string& yaml_path) {
  const fs::path yaml(yaml_path);
  return (yaml.parent_path() / (yaml.stem().string() + ".side.yaml")).string();
}

Result<std::vector<std::string>> write_grid_map(const OccupancyGrid& g, const Map& features,
                                                const std::string& yaml_path) {
  const fs::path yaml(yaml_path);
  const fs::path dir = yaml.parent_path();
  const std::string stem = yaml.stem().string();
  const fs::path pgm = dir / (stem + ".pgm"), side = side_file_for(yaml_path);

  cv::Mat im(g.rows, g.cols, CV_8U);
  for (int r = 0; r < g.rows; ++r) {
    uint8_t* line = im.ptr<uint8_t>(g.rows - 1 - r);  // the image's first line is the map's top
    for (int c = 0; c < g.cols; ++c) {
      const CellState s = g.at(r, c);
      line[c] = s == CellState::occupied ? kOccupiedPixel : (s == CellState::free ? kFreePixel : kUnknownPixel);
    }
  }
  bool written = false;
  try {
    written = cv::imwrite(pgm.string(), im, {cv::IMWRITE_PXM_BINARY, 1});
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) return Error{pgm.string() + ": cannot write the map image"};

  std::ostringstream y;
  y << "image: " << pgm.filename().string() << "\n"
    << "resolution: " << num(g.resolution) << "\n"
    << "origin: [" << num(g.origin.x) << ", " << num(g.origin.y) << ", " << num(g.origin.theta) << "]\n"
    << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  if (!write_text(yaml.string(), y.str())) return Error{yaml.string() + ": cannot write the map file"};

  std::ostringstream s;
  s << "# Side file of " << yaml.filename().string() << " (picopilot map convert from " << features.source
    << "): what the image cannot say.\n# Corners [x, y] in metres, map frame; a cabinet's front is its side from "
       "corner 0 to corner 1.\n";
  s << "cabinets:\n";
  for (const Cabinet& c : features.cabinets) {
    s << "  - {corners: " << corners_text(c.shape) << "}  # cabinet " << c.index << ", front pose ("
      << brief(c.target.x) << ", " << brief(c.target.y) << ", " << brief(c.target.theta) << ")\n";
  }
  if (features.cabinets.empty()) s << "  []\n";
  s << "doors:\n";
  for (std::size_t i = 0; i < features.doors.size(); ++i)
    s << "  - {corners: " << corners_text(features.doors[i]) << "}  # door " << i << "\n";
  if (features.doors.empty()) s << "  []\n";
  if (features.start_area) s << "start_area: " << corners_text(*features.start_area) << "\n";
  if (!write_text(side.string(), s.str())) return Error{side.string() + ": cannot write the side file"};
  return std::vector<std::string>{yaml.string(), pgm.string(), side.string()};
}

}  // namespace pp::map

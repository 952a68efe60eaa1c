// "picopilot map convert IN OUT" and "picopilot map show MAP OUT.png": a course JSON map turned into
// map_server files, and either kind of map drawn, so that a user can check a map before driving on it.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli.hpp"
#include "map/grid_map.hpp"
#include "map/map.hpp"
#include "record/recorder.hpp"

namespace pp::app {
namespace {

// map_server's usual resolution for a robot of PICO's size, and the issue's default.
constexpr double kDefaultResolution = 0.025;  // m

int convert(const Args& args) {
  const std::string in = args.positionals()[1], out = args.positionals()[2];
  auto res = args.number("--resolution", kDefaultResolution, 0.001, 1.0);
  if (!res) {
    std::fprintf(stderr, "picopilot map convert: %s\n", res.error().c_str());
    return kExitUsage;
  }
  auto m = map::load_map(in);
  if (!m) {
    std::fprintf(stderr, "picopilot map convert: %s\n", m.error().c_str());
    return kExitUsage;
  }
  if (m->grid) {
    std::fprintf(stderr, "picopilot map convert: %s is a grid map already (convert takes a course JSON map)\n",
                 in.c_str());
    return kExitUsage;
  }
  const map::OccupancyGrid grid = map::grid_of(*m, *res);
  auto written = map::write_grid_map(grid, *m, out);
  if (!written) {
    std::fprintf(stderr, "picopilot map convert: %s\n", written.error().c_str());
    return kExitFailure;
  }
  // Read back what was written: a file that does not load is a bug here, not the user's problem later.
  auto back = map::load_grid_map((*written)[0], (*written)[2]);
  if (!back) {
    std::fprintf(stderr, "picopilot map convert: the written map does not load: %s\n", back.error().c_str());
    return kExitFailure;
  }
  std::printf("%s: %d x %d cells of %g m, %zu outline segments, %zu cabinets, %zu doors%s\n", in.c_str(), grid.cols,
              grid.rows, grid.resolution, back->walls.size(), back->cabinets.size(), back->doors.size(),
              back->start_area ? ", a start area" : "");
  for (const std::string& p : *written) std::printf("%s\n", p.c_str());
  return kExitOk;
}

// A grid map's side file when --side names none: the one `map convert` writes beside it, if it
// is there; empty otherwise (and for a JSON map, which takes none).
std::string side_file_beside(const std::string& map_path) {
  if (std::filesystem::path(map_path).extension() != ".yaml") return {};
  const std::string side = map::side_file_for(map_path);
  return std::filesystem::exists(side) ? side : std::string{};
}

int show(const Args& args) {
  const std::string in = args.positionals()[1], out = args.positionals()[2];
  const std::string side = args.value("--side").value_or(side_file_beside(in));
  auto m = map::load_map(in, side);
  if (!m) {
    std::fprintf(stderr, "picopilot map show: %s\n", m.error().c_str());
    return kExitUsage;
  }
  record::Options options;
  options.title = in;
  const record::Recorder recorder(*m, options);
  const std::string what = m->grid ? "grid " + std::to_string(m->grid->cols) + " x " + std::to_string(m->grid->rows) +
                                         " cells, " + std::to_string(m->walls.size()) + " outline segments"
                                   : std::to_string(m->walls.size()) + " walls";
  auto png = recorder.write_png(out, what + ", " + std::to_string(m->cabinets.size()) + " cabinets, " +
                                         std::to_string(m->doors.size()) + " doors");
  if (!png) {
    std::fprintf(stderr, "picopilot map show: %s\n", png.error().c_str());
    return kExitFailure;
  }
  if (m->grid) std::printf("side file: %s\n", side.empty() ? "none (no cabinets, doors or start area)" : side.c_str());
  std::printf("%s\n", png->c_str());
  return kExitOk;
}

int run_map(const Args& args) {
  const auto& p = args.positionals();
  if (p.size() == 3 && p[0] == "convert") return convert(args);
  if (p.size() == 3 && p[0] == "show") return show(args);
  std::fprintf(stderr, "picopilot map: expected 'convert IN OUT' or 'show MAP OUT.png' (see picopilot map --help)\n");
  return kExitUsage;
}

const bool registered = register_command({
    "map",
    "convert a course JSON map to a map_server grid, or draw a map to a PNG",
    "picopilot map convert IN.json OUT.yaml [--resolution R] writes OUT.yaml and OUT.pgm (map_server,\n"
    "trinary: the space reachable from the start area free, the outside unknown, walls and cabinets\n"
    "occupied) and OUT.side.yaml (cabinets, doors, start area), then loads them back.\n"
    "picopilot map show MAP OUT.png [--side F] draws a JSON map, or a map_server YAML with its side\n"
    "file (default: MAP's stem + .side.yaml beside it, when there is one), as the run pictures do.",
    {
        {"--resolution", "R", "convert: metres per cell (default 0.025)", {}},
        {"--side",
         "F",
         "show: the side file of a grid map (cabinets, doors, start area; default: MAP's stem + .side.yaml if present)",
         {}},
    },
    "convert IN OUT | show MAP OUT.png",
    run_map,
});

}  // namespace
}  // namespace pp::app

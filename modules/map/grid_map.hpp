// Grid maps on disk: the ROS map_server YAML + image, the side file that names what an image cannot
// (cabinets, doors, start area), and the conversion of a course JSON map into both.
//
// Side file (YAML), every polygon a list of corners [x, y] in the map frame:
//   cabinets:   [ {corners: [[x, y], ...]}, ... ]   # the side from corner 0 to corner 1 is the front
//   doors:      [ {corners: [[x, y], ...]}, ... ]   # drawn free in the image: the simulator closes them
//   start_area: [[x, y], ...]
// A cabinet's front pose (target) and visit square follow from its corners as for the JSON.
#pragma once

#include <string>

#include "core/result.hpp"
#include "map/map.hpp"

namespace pp::map {

// Reads a map_server YAML and its image (path relative to the YAML's folder), and the side file
// when side_path is not empty. Errors name the file, the key and the value.
Result<Map> load_grid_map(const std::string& yaml_path, const std::string& side_path);

// Adds the side file's cabinets, doors and start area to a grid map, checked against its image:
// every corner on the map, a cabinet drawn occupied, a door and the start area free.
Result<bool> apply_side_file(Map& map, const std::string& side_path);

// The grid of a JSON map at `resolution_m`, aligned so that coordinates that are multiples of the
// resolution fall on cell edges (the hospital's faces stay where they are). Free: the space
// reachable from the start area (without one: from the image border); unknown: the space outside
// the walls; occupied: everything else (walls, cabinets, rooms without a way in). Doors are free.
OccupancyGrid grid_of(const Map& json_map, double resolution_m);

// Writes a grid map as map_server files: yaml_path, the PGM beside it (same stem, trinary: 0
// occupied, 254 free, 205 unknown) and the side file (<stem>.side.yaml) with the map's cabinets,
// doors and start area. Gives the three paths written.
Result<std::vector<std::string>> write_grid_map(const OccupancyGrid& grid, const Map& features,
                                                const std::string& yaml_path);

// The side file that belongs to a map_server YAML: <stem>.side.yaml beside it.
std::string side_file_for(const std::string& yaml_path);

}  // namespace pp::map

// A wall outline given as one closed loop of corners (inner faces out to an open end, then the
// outer faces back): cleaned of repeated and straight-through corners and turned into map walls.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"

namespace pp::map {

// Drops repeated corners and corners that lie on a straight line, so that an opening flush with a
// room corner gives one long wall instead of a zero-length one.
std::vector<Vec2> clean_loop(const std::vector<Vec2>& loop);

// The map of the cleaned loop: one wall per side (the last corner back to the first included),
// its points and bounds.
Map map_from_loop(const std::vector<Vec2>& loop, const std::string& source);

}  // namespace pp::map

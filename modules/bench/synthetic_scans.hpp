// Ray-cast 1000-beam PICO scans of wall segments from the origin, with +-1 cm noise and each scan
// different (so the safety monitor never sees a "frozen" laser): input for the safety benchmarks.
#pragma once

#include <vector>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"

namespace pp::bench {

std::vector<msgs::LaserScan> cast_scans(const std::vector<Segment>& walls, int n);
// The four walls of the axis-aligned rectangle.
std::vector<Segment> room(double x0, double y0, double x1, double y1);

}  // namespace pp::bench

// The synthetic maps' geometry. Cabinet corners start with the front side.
#include "sim/synthetic_maps.hpp"

#include "sim/map_builder.hpp"

namespace pp::sim {

map::Map square_room(double half) { return MapBuilder().room(-half, -half, half, half).build("square_room"); }

map::Map hospital_like() {
  MapBuilder b;
  constexpr double t = 0.1;  // wall thickness
  // Outer walls.
  b.thick_wall({0.0, -3.4}, {6.6, -3.4}, t).thick_wall({6.6, -3.4}, {6.6, 6.4}, t);
  b.thick_wall({6.6, 6.4}, {0.0, 6.4}, t).thick_wall({0.0, 6.4}, {0.0, -3.4}, t);
  // Hallway, west side (x = 2.8) with openings for rooms A..D.
  const double west[][2] = {{-3.4, -2.4}, {-1.6, -0.4}, {0.4, 2.8}, {3.6, 5.0}, {5.8, 6.4}};
  for (const auto& w : west) b.thick_wall({2.8, w[0]}, {2.8, w[1]}, t);
  // Hallway, east side (x = 4.3) with openings for rooms E and F.
  const double east[][2] = {{-3.4, -1.6}, {-0.8, 2.4}, {3.2, 6.4}};
  for (const auto& e : east) b.thick_wall({4.3, e[0]}, {4.3, e[1]}, t);
  // Room partitions.
  for (double y : {-1.4, 1.4, 4.0}) b.thick_wall({0.0, y}, {2.8, y}, t);
  b.thick_wall({4.3, 0.0}, {6.6, 0.0}, t);
  // Furniture (static, known).
  const double furniture[][2] = {{1.0, -3.0}, {2.3, -1.0}, {1.2, 2.9}, {1.8, 5.0}, {5.5, -2.0}, {5.8, 1.0}, {5.0, 5.5}};
  for (const auto& f : furniture) b.room(f[0] - 0.15, f[1] - 0.15, f[0] + 0.15, f[1] + 0.15);
  // Cabinets 0..6 (2020 positions), front first.
  b.cabinet({{6.1, -2.8}, {6.1, -3.2}, {6.5, -3.2}, {6.5, -2.8}});  // 0, faces west
  b.cabinet({{2.3, -2.4}, {1.9, -2.4}, {1.9, -2.8}, {2.3, -2.8}});  // 1, faces north
  b.cabinet({{0.6, -0.8}, {0.6, -0.4}, {0.2, -0.4}, {0.2, -0.8}});  // 2, faces east
  b.cabinet({{0.6, 0.2}, {0.6, 0.6}, {0.2, 0.6}, {0.2, 0.2}});      // 3, faces east
  b.cabinet({{1.9, 2.2}, {2.3, 2.2}, {2.3, 2.6}, {1.9, 2.6}});      // 4, faces south
  b.cabinet({{0.6, 5.8}, {0.6, 6.2}, {0.2, 6.2}, {0.2, 5.8}});      // 5, faces east
  b.cabinet({{6.1, 3.0}, {6.1, 2.6}, {6.5, 2.6}, {6.5, 3.0}});      // 6, faces west
  // Doors in two of the openings (thin slabs filling the gap).
  b.door({{2.78, 2.8}, {2.82, 2.8}, {2.82, 3.6}, {2.78, 3.6}});
  b.door({{4.28, -1.6}, {4.32, -1.6}, {4.32, -0.8}, {4.28, -0.8}});
  b.start_area({{3.05, -0.5}, {4.05, -0.5}, {4.05, 0.5}, {3.05, 0.5}});
  return b.build("hospital_like");
}

}  // namespace pp::sim

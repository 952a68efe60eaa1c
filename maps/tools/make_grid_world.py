#!/usr/bin/env python3
"""Writes maps/clinic_grid.{pgm,yaml,side.yaml}: a hand-drawn occupancy-grid world (issue 17) of the
kind no list of straight walls describes: an 8 x 6 m floor with a curved partition wall, a round
room in one corner behind a curved wall with a doorway in it, a round pillar, chairs, plant pots
and a table, and five cabinets against the walls. map_server format, trinary (0 occupied, 254 free,
205 unknown outside the building), 0.025 m per cell. Cells are classified by their centres, and
every rectangle is a multiple of the resolution, so the cabinets' cells are exactly their corners.

Plain Python, no packages. Run from the repository root: python3 maps/tools/make_grid_world.py
"""
import math
import os

RES = 0.025
W, H = 8.0, 6.0           # the building's outer extent, m
PAD = 0.25                # unknown margin around it
WALL = 0.2

# Solid shapes. Rectangles (x0, y0, x1, y1); rings (cx, cy, r_mid, thickness, from_deg, to_deg);
# discs (cx, cy, r).
RECTS = [
    (0.0, 0.0, W, WALL), (0.0, H - WALL, W, H), (0.0, 0.0, WALL, H), (W - WALL, 0.0, W, H),  # outer walls
    (3.4, 0.9, 3.75, 1.25),    # chair
    (6.4, 0.9, 6.75, 1.25),    # chair
    (5.3, 1.5, 6.1, 2.0),      # table
    # cabinets (drawn here, named in the side file)
    (4.0, 0.2, 4.4, 0.6),      # 0: south wall, facing north
    (0.2, 2.8, 0.6, 3.2),      # 1: west wall, in the west room, facing east
    (7.4, 4.6, 7.8, 5.0),      # 2: east wall, in the round room, facing west
    (3.6, 5.4, 4.0, 5.8),      # 3: north wall, facing south
    (7.4, 1.6, 7.8, 2.0),      # 4: east wall, facing west
]
RINGS = [
    (0.8, 3.0, 2.0, 0.15, -58.0, 58.0),      # the curved partition of the west room (open at both ends)
    (W, H, 2.2, 0.15, 180.0, 207.0),         # the round room's wall, west part
    (W, H, 2.2, 0.15, 235.0, 270.0),         # ... south part; the doorway between
]
DISCS = [
    (5.0, 3.0, 0.3),   # pillar
    (4.7, 5.1, 0.15),  # plant pot
    (3.0, 4.9, 0.15),  # plant pot
]

CABINETS = [  # corners, the front (corner 0 -> 1) first
    [(4.4, 0.6), (4.0, 0.6), (4.0, 0.2), (4.4, 0.2)],
    [(0.6, 2.8), (0.6, 3.2), (0.2, 3.2), (0.2, 2.8)],
    [(7.4, 5.0), (7.4, 4.6), (7.8, 4.6), (7.8, 5.0)],
    [(3.6, 5.4), (4.0, 5.4), (4.0, 5.8), (3.6, 5.8)],
    [(7.4, 2.0), (7.4, 1.6), (7.8, 1.6), (7.8, 2.0)],
]
START = [(5.9, 2.5), (6.9, 2.5), (6.9, 3.5), (5.9, 3.5)]


def solid(x, y):
    for x0, y0, x1, y1 in RECTS:
        if x0 <= x < x1 and y0 <= y < y1:
            return True
    for cx, cy, r, t, a0, a1 in RINGS:
        d = math.hypot(x - cx, y - cy)
        a = math.degrees(math.atan2(y - cy, x - cx)) % 360.0
        lo, hi = a0 % 360.0, a1 % 360.0
        in_arc = lo <= a <= hi if lo <= hi else (a >= lo or a <= hi)
        if abs(d - r) <= t / 2 and in_arc:
            return True
    for cx, cy, r in DISCS:
        if math.hypot(x - cx, y - cy) <= r:
            return True
    return False


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    cols = int(round((W + 2 * PAD) / RES))
    rows = int(round((H + 2 * PAD) / RES))
    ox, oy = -PAD, -PAD
    data = bytearray()
    for line in range(rows):
        r = rows - 1 - line  # the image's first line is the map's top
        y = oy + (r + 0.5) * RES
        for c in range(cols):
            x = ox + (c + 0.5) * RES
            inside = 0.0 <= x < W and 0.0 <= y < H
            data.append(205 if not inside else (0 if solid(x, y) else 254))
    with open(os.path.join(here, "clinic_grid.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (cols, rows))
        f.write(bytes(data))
    with open(os.path.join(here, "clinic_grid.yaml"), "w") as f:
        f.write("image: clinic_grid.pgm\nresolution: %g\norigin: [%g, %g, 0]\n" % (RES, ox, oy))
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
    fmt = lambda poly: "[" + ", ".join("[%g, %g]" % p for p in poly) + "]"
    with open(os.path.join(here, "clinic_grid.side.yaml"), "w") as f:
        f.write("# Side file of clinic_grid.yaml (maps/tools/make_grid_world.py): cabinets and start area.\n")
        f.write("# Corners [x, y] in metres; a cabinet's front is its side from corner 0 to corner 1.\n")
        f.write("cabinets:\n")
        for i, c in enumerate(CABINETS):
            f.write("  - {corners: %s}  # cabinet %d\n" % (fmt(c), i))
        f.write("start_area: %s\n" % fmt(START))


if __name__ == "__main__":
    main()

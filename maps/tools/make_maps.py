#!/usr/bin/env python3
"""Writes the hand-designed maps in maps/ (hospital, escape rooms, open room) in the course's JSON
format. Walls are 0.2 m thick and given by their outline: each map is drawn as axis-aligned wall
rectangles on a 0.1 m grid, doorways are cut out of them, and the boundary between solid and free
cells becomes the wall segments (merged into maximal straight runs). Coordinates are kept in
decimetres (integers) until written, so every point is exact.

Run from the repository root: python3 maps/tools/make_maps.py
"""
import json
import os


def outline(walls, gaps):
    """Boundary segments of (union of walls) minus (union of gaps), rectangles (x0, x1, y0, y1)."""
    xs0 = min(r[0] for r in walls) - 1
    xs1 = max(r[1] for r in walls) + 1
    ys0 = min(r[2] for r in walls) - 1
    ys1 = max(r[3] for r in walls) + 1

    def inside(r, i, j):
        return r[0] <= i < r[1] and r[2] <= j < r[3]

    solid = set()
    for i in range(xs0, xs1):
        for j in range(ys0, ys1):
            if any(inside(r, i, j) for r in walls) and not any(inside(g, i, j) for g in gaps):
                solid.add((i, j))
    segments = []
    # Vertical boundaries at x = i between cells (i-1, j) and (i, j); merged along j.
    for i in range(xs0, xs1 + 1):
        run = None
        for j in range(ys0, ys1 + 1):
            a, b = (i - 1, j) in solid, (i, j) in solid
            side = None if a == b else ('left' if a else 'right')
            if run and run[1] != side:
                segments.append(((i, run[0]), (i, j)))
                run = None
            if side and not run:
                run = (j, side)
    for j in range(ys0, ys1 + 1):
        run = None
        for i in range(xs0, xs1 + 1):
            a, b = (i, j - 1) in solid, (i, j) in solid
            side = None if a == b else ('below' if a else 'above')
            if run and run[1] != side:
                segments.append(((run[0], j), (i, j)))
                run = None
            if side and not run:
                run = (i, side)
    return segments


def rect_polygon(x0, x1, y0, y1, front):
    """Corners of a rectangle, counter-clockwise, starting with the side named by `front`."""
    corners = {
        'west': [(x0, y1), (x0, y0), (x1, y0), (x1, y1)],
        'south': [(x0, y0), (x1, y0), (x1, y1), (x0, y1)],
        'east': [(x1, y0), (x1, y1), (x0, y1), (x0, y0)],
        'north': [(x1, y1), (x0, y1), (x0, y0), (x1, y0)],
    }[front]
    return [(corners[k], corners[(k + 1) % 4]) for k in range(4)]


def write_map(path, walls, cabinets=(), doors=(), start_area=None, comment_points=None):
    points, index = [], {}

    def idx(p):
        if p not in index:
            index[p] = len(points)
            points.append(p)
        return index[p]

    wall_pairs = [(idx(a), idx(b)) for a, b in walls]
    cab_lists = [[(idx(a), idx(b)) for a, b in c] for c in cabinets]
    door_lists = [[(idx(a), idx(b)) for a, b in d] for d in doors]
    start = [(idx(a), idx(b)) for a, b in start_area] if start_area else None

    def num(v):
        return json.dumps(v / 10.0)

    def pairs(ps):
        return '[' + ', '.join('[%d, %d]' % p for p in ps) + ']'

    def block(items):
        if not items:
            return '[]'
        return '[\n' + ',\n'.join('    ' + s for s in items) + '\n  ]'

    point_text = []
    for k, (x, y) in enumerate(points):
        extra = ''
        if comment_points and (x, y) in comment_points:
            extra = ', "_comment": %s' % json.dumps(comment_points[(x, y)])
        point_text.append('{"x": %s, "y": %s%s}' % (num(x), num(y), extra))
    text = '{\n  "points": ' + block(point_text)
    text += ',\n  "walls": ' + block(['[%d, %d]' % p for p in wall_pairs])
    text += ',\n  "cabinets": ' + block([pairs(c) for c in cab_lists])
    if door_lists:
        text += ',\n  "doors": ' + block([pairs(d) for d in door_lists])
    if start:
        text += ',\n  "start_area": ' + pairs(start)
    text += '\n}\n'
    with open(path, 'w') as f:
        f.write(text)
    print('%s: %d points, %d walls, %d cabinets, %d doors' %
          (path, len(points), len(wall_pairs), len(cab_lists), len(door_lists)))


def hospital():
    """Hospital floor after the course's 2020 challenge: a 1.5 m hallway (x 2.5..4.0) between a
    column of four rooms on the west and three on the east; L1/L2 and R1/R2 are also joined to each
    other, so closing one hallway door leaves a way round. Interior x 0.2..6.5, y -3.5..6.5."""
    t = 2  # wall thickness, decimetres
    walls = [
        (0, 67, -37, -35), (0, 67, 65, 67), (0, 2, -37, 67), (65, 67, -37, 67),  # outer
        (23, 25, -35, 65), (40, 42, -35, 65),  # the hallway's two sides
        (2, 23, -13, -11), (2, 23, 12, 14), (2, 23, 39, 41),  # between the west rooms L1..L4
        (42, 65, -6, -4), (42, 65, 46, 48),  # between the east rooms R1..R3
    ]
    # Doorways (0.9 m), each closed by a door filling it; the list order is the door index.
    doors = [
        (23, 25, -22, -13),  # 0: L1 - hallway
        (23, 25, -3, 6),     # 1: L2 - hallway
        (9, 18, -13, -11),   # 2: L1 - L2
        (23, 25, 28, 37),    # 3: L3 - hallway
        (23, 25, 44, 53),    # 4: L4 - hallway
        (40, 42, -20, -11),  # 5: R1 - hallway
        (40, 42, 10, 19),    # 6: R2 - hallway, south doorway
        (50, 59, -6, -4),    # 7: R1 - R2
        (40, 42, 34, 43),    # 8: R2 - hallway, north doorway
        (40, 42, 52, 61),    # 9: R3 - hallway
    ]
    assert all(r[1] - r[0] == t or r[3] - r[2] == t for r in walls)
    # Cabinets 0.4 x 0.4 at the 2020 positions, backs against a wall, front (first side) to the room.
    cabinets = [
        rect_polygon(61, 65, -32, -28, 'west'),  # 0: R1, east wall
        rect_polygon(19, 23, -28, -24, 'west'),  # 1: L1, against the hallway wall
        rect_polygon(2, 6, -8, -4, 'east'),      # 2: L2, west wall
        rect_polygon(2, 6, 2, 6, 'east'),        # 3: L2, west wall
        rect_polygon(19, 23, 22, 26, 'west'),    # 4: L3, against the hallway wall
        rect_polygon(2, 6, 58, 62, 'east'),      # 5: L4, west wall
        rect_polygon(61, 65, 26, 30, 'west'),    # 6: R2, east wall
    ]
    door_polys = [rect_polygon(d[0], d[1], d[2], d[3], 'south') for d in doors]
    start = rect_polygon(27.5, 37.5, -30, -20, 'south')  # 1 x 1 m in the hallway's south end
    write_map('maps/hospital.json', outline(walls, doors), cabinets, door_polys, start)


def escape_room(path, room_w, room_h, wall, offset, width, length, start_margin=5):
    """A room [0, room_w] x [0, room_h] (decimetres) with one corridor `width` wide and `length`
    long (from the room's inner wall face) leaving `wall` at `offset` from the wall's lower end.
    The start area is the room shrunk by start_margin."""
    t = 2
    walls = [(-t, room_w + t, -t, 0), (-t, room_w + t, room_h, room_h + t),
             (-t, 0, -t, room_h + t), (room_w, room_w + t, -t, room_h + t)]
    if wall == 'east':
        walls += [(room_w, room_w + length, offset - t, offset),
                  (room_w, room_w + length, offset + width, offset + width + t)]
        gap = (room_w, room_w + t, offset, offset + width)
    elif wall == 'south':
        walls += [(offset - t, offset, -length, 0), (offset + width, offset + width + t, -length, 0)]
        gap = (offset, offset + width, -t, 0)
    elif wall == 'north':
        walls += [(offset - t, offset, room_h, room_h + length),
                  (offset + width, offset + width + t, room_h, room_h + length)]
        gap = (offset, offset + width, room_h, room_h + t)
    else:
        walls += [(-length, 0, offset - t, offset), (-length, 0, offset + width, offset + width + t)]
        gap = (-t, 0, offset, offset + width)
    m = start_margin
    start = rect_polygon(m, room_w - m, m, room_h - m, 'south')
    write_map(path, outline(walls, [gap]), start_area=start)


def open_room():
    """A 10 x 10 m empty room for `picopilot drive` tests."""
    s, t = 100, 2
    walls = [(-t, s + t, -t, 0), (-t, s + t, s, s + t), (-t, 0, -t, s + t), (s, s + t, -t, s + t)]
    write_map('maps/open_room.json', outline(walls, []), start_area=rect_polygon(10, 90, 10, 90, 'south'))


if __name__ == '__main__':
    if not os.path.isdir('maps'):
        raise SystemExit('run from the repository root')
    hospital()
    # Room 1: 4 x 5 m, 1.0 m corridor from the east wall, 4 m long (finish line at x = 7).
    escape_room('maps/escape_room_1.json', 40, 50, 'east', 20, 10, 40)
    # Room 2: 3.5 x 3.2 m, narrow 0.6 m corridor from the south wall near its west corner, 4 m long
    # (finish line at y = -3).
    escape_room('maps/escape_room_2.json', 35, 32, 'south', 3, 6, 40)
    open_room()

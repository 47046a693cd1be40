#!/usr/bin/env python3
"""Writes lab.pgm + lab.yaml: the rectangular lab room used by the Eight scenarios.

Room interior x in [-6.5, 6.5], y in [-3.5, 3.5] m (world (0, 0) = room centre), 0.15 m walls,
six 0.1 m table legs and a cabinet and a pillar placed asymmetrically (global localisation needs
a map without symmetries). The Eight (x in [-3.4, 3.4], y in [-1.8, 1.25] m) and the offset
follower's path for O = (1 m, 1 m) (reaching x = 4.6 and y = -3.0 in the outer curve of the right
lobe) stay >= 0.6 m from every obstacle. 0.05 m cells, 0.35 m of unknown space around the walls.
Run: python3 make_lab_map.py (writes into this script's folder).
"""
import os

RES = 0.05
X0, Y0 = -7.0, -4.0   # map origin: world position of cell (0, 0)'s lower-left corner
W, H = 280, 160       # cells: 14 m x 8 m
FREE, OCC, UNKNOWN = 254, 0, 205

# Rectangles (xmin, xmax, ymin, ymax) in metres.
WALL = 0.15
IN_X, IN_Y = 6.5, 3.5
walls = [
    (-IN_X - WALL, IN_X + WALL, IN_Y, IN_Y + WALL),
    (-IN_X - WALL, IN_X + WALL, -IN_Y - WALL, -IN_Y),
    (-IN_X - WALL, -IN_X, -IN_Y - WALL, IN_Y + WALL),
    (IN_X, IN_X + WALL, -IN_Y - WALL, IN_Y + WALL),
]
def square(cx, cy, s):
    return (cx - s / 2, cx + s / 2, cy - s / 2, cy + s / 2)
legs = [square(-1.5, 3.0, 0.1), square(-0.5, 3.0, 0.1),      # table by the top wall
        square(-4.5, -3.0, 0.1), square(-3.5, -3.0, 0.1),    # bench by the bottom wall
        square(6.0, 1.0, 0.1), square(6.0, -0.2, 0.1)]       # stand by the right wall
cabinet = (-6.5, -6.0, 1.2, 2.8)       # against the left wall, upper half only
pillar = square(-2.0, -3.05, 0.3)      # near the bottom wall, left of centre
obstacles = walls + legs + [cabinet, pillar]

def cell_center(i, j):
    return X0 + (i + 0.5) * RES, Y0 + (j + 0.5) * RES

rows = []
for row in range(H):
    j = H - 1 - row  # PGM rows are top first; grid row 0 is the bottom
    line = bytearray()
    for i in range(W):
        x, y = cell_center(i, j)
        v = UNKNOWN
        if -IN_X <= x <= IN_X and -IN_Y <= y <= IN_Y:
            v = FREE
        for (a, b, c, d) in obstacles:
            if a <= x <= b and c <= y <= d:
                v = OCC
        line.append(v)
    rows.append(bytes(line))

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "lab.pgm"), "wb") as f:
    f.write(b"P5\n# formsim lab room, written by make_lab_map.py\n%d %d\n255\n" % (W, H))
    for r in rows:
        f.write(r)
with open(os.path.join(here, "lab.yaml"), "w") as f:
    f.write("# The lab room of the Eight scenarios; regenerate with make_lab_map.py.\n")
    f.write("image: lab.pgm\nmode: trinary\nresolution: %.2f\norigin: [%.1f, %.1f, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % (RES, X0, Y0))

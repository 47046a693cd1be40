#!/usr/bin/python3
"""Writes a generated office floor as a ROS map (NAME.pgm + NAME.yaml) and a route through it
for a scenario (NAME_route.yaml), deterministically from --seed.

usage: make_office_map.py --size S --seed N --name NAME [--resolution R]
                          [--route-min M --route-max M] [--unmapped F] [--out DIR]

Made for global localization (issue 26): a laser of 20 m and 270 degrees must find no two places
of the floor that look alike, so nothing in the layout repeats. The rules:

- The floor is the square [0, S] x [0, S] m (world (0, 0) is its lower-left corner), closed by a
  0.2 m outer wall, with 0.35 m of unknown space around it. Every cell inside is free unless a
  wall or a piece of furniture covers its centre; 0.05 m cells by default.
- Corridors: round(S / 25) horizontal and as many vertical ones (at least one of each), running
  from wall to wall, each 2.0-2.8 m wide; the bands between them and the outer wall are at least
  4 m deep and otherwise of random depths, so the corridors cross at no regular spacing.
- Blocks (the rectangles between corridors and the outer wall) are cut into rooms. A block
  whose depth across its main corridor side (the side facing a corridor along the block's longer
  dimension) is 9 m or more and that faces a corridor on the opposite side too is first split at
  40-60 % of its depth into two halves, each served by its own corridor. Each half is cut into
  strips across its corridor side, 2.5-6.5 m wide and each at least 1 m wider or narrower than
  the one before (a remainder under 2.5 m joins its neighbour), and, where 30 draws find one,
  of a size (either way round) not within 0.4 m in both sides of a room cut before,
  and the two halves are cut independently. A strip deeper than 10 m (a half backed by the outer
  wall) is split at 40-65 % of its depth into a front room on the corridor and a back room
  entered through it. One block of at most 250 m^2 in four (at random) stays one open-plan
  room. Rooms are outlined by 0.15 m walls centred on their edges.
- Doors: every room has one door onto its corridor side, 1.0-1.8 m wide (open-plan rooms
  2.0-3.0 m; a back room's, into its front room, 1.0-1.6 m), at a random place at least 0.4 m
  from the room's corners and from where another room's wall meets this one; with probability
  1/2 a second one onto another corridor side it has, and with probability 1/4 a door into the
  next room of its strip row.
- Furniture, placed by rejection sampling, never within 1.5 m of either side of a door, and at
  least 0.4 m from each other: in each room about one piece per 6 m^2 (open-plan rooms one per
  4 m^2; times a random 0.6-1.4 per room): tables of 1.2-2.0 x 0.7-1.0 m (drawn as their four
  0.06-0.1 m legs, or, one in three, as a solid desk), cabinets of 0.4-0.6 m depth and 0.8-2.0
  m length against a random wall, and pillars of 0.3-0.5 m; in each corridor about one cabinet
  or pillar against a wall per 8 m of its length, away from the crossings.
- --unmapped F (default 0): each room, with probability F, is left as a SLAM run of the floor
  leaves a room it never entered: its doors closed (its outline walls drawn again over the door
  gaps) and its inside unknown, and so is every room reached only through such rooms, so a
  uniform start cloud covers only the mapped part. Drawn after the layout, so the same seed
  gives the same walls, doors and furniture.
- The route: from a start in a room, out of its door and along the corridors into another room,
  of a length in [--route-min, --route-max] (default 12-15 m at S = 20, 25-35 m at S = 50,
  linear in S), starting at a random free cell of a random room with 0.8 m of clearance. It is
  planned on the raster: a Dijkstra search over the cells 0.1 m apart whose clearance (the
  distance from the cell's centre to the nearest occupied cell's centre, less half a cell's
  diagonal: a lower bound of the distance to that cell's square) is at least 0.7 m, with a cost
  that prefers the middle of corridors, then simplified into straight segments and its corners
  rounded with arcs of up to 1 m radius sampled every 0.15 m. Every segment of the written route
  (rounded to 1 mm; the exact distance of the segment to each occupied cell's centre, less half a
  diagonal) is at least 0.6 m clear of every occupied cell's square, and so is the start, so a
  0.58 x 0.52 m robot can turn on the spot there. The start heading is the first segment's.

NAME_route.yaml holds `start: [x, y, yaw]`, `points: [[x, y], ...]`, the route's length and its
smallest clearance, and the command that wrote it; scenarios/NAME_global.yaml copies start and
points (tests/analysis/test_office_maps.py checks that they agree and that the command
reproduces the checked-in files byte for byte). Random draws come only from random.Random(seed)
through random() (stable across Python versions), so the files depend on nothing else.
Run: /usr/bin/python3 make_office_map.py --size 50 --seed 1 --name office50 (writes into this
script's folder, or --out DIR).
"""

import argparse
import heapq
import math
import os
import random
import sys

import numpy as np

FREE, OCC, UNKNOWN = 254, 0, 205
OUTER_WALL = 0.2
MARGIN = 0.35          # unknown band outside the outer wall
WALL = 0.15            # interior walls
DOOR_KEEP_OUT = 1.5    # no furniture within this of a door, on either side
ROBOT_CLEARANCE = 0.6  # every route point and segment, and the start
PLAN_CLEARANCE = 0.7   # the cells the search may use
PLAN_STEP = 2          # raster cells between search nodes (0.1 m at 0.05 m)
MAX_CLEARANCE = 2.0    # the distance transform is exact up to this, m


class Draw:
    """The layout's random draws, from random() only (its sequence is fixed for a seed across
    Python versions; uniform, randrange and shuffle are not guaranteed to be)."""

    def __init__(self, seed):
        self.r = random.Random(seed)

    def u(self, a, b):
        return a + (b - a) * self.r.random()

    def chance(self, p):
        return self.r.random() < p

    def index(self, n):
        return min(int(self.r.random() * n), n - 1)


def overlaps(a, b, gap=0.0):
    """Rectangles (x0, x1, y0, y1) closer than GAP."""
    return a[0] < b[1] + gap and b[0] < a[1] + gap and a[2] < b[3] + gap and b[2] < a[3] + gap


class Room:
    def __init__(self, rect, corridor_sides, open_plan=False):
        self.rect = rect                      # (x0, x1, y0, y1), the wall centre lines
        self.corridor_sides = corridor_sides  # sides facing a corridor: 'W', 'E', 'S', 'N'
        self.open_plan = open_plan
        self.doors = []                       # (side, a, b): the gap along that side


def edge(rect, side):
    """The line of one side: (horizontal?, fixed coordinate, from, to)."""
    x0, x1, y0, y1 = rect
    return {"S": (True, y0, x0, x1), "N": (True, y1, x0, x1),
            "W": (False, x0, y0, y1), "E": (False, x1, y0, y1)}[side]


class Office:
    def __init__(self, size, seed, unmapped=0.0):
        self.S = size
        self.d = Draw(seed)
        self.walls, self.cuts, self.furniture, self.keep_out = [], [], [], []
        self.rooms, self.corridors = [], []
        self.links = []                       # (room, room or None for a corridor): the doors
        self.sizes = []                       # (width, depth) of the strips cut so far
        self.layout()
        # Drawn after the layout, and only when asked, so that --unmapped 0 draws nothing more.
        self.unmapped = [r for r in self.rooms if unmapped > 0 and self.d.chance(unmapped)]
        # A room reached only through unmapped ones was never entered either.
        reached = set()
        grew = True
        while grew:
            grew = False
            for a, b in self.links:
                for x, y in ((a, b), (b, a)):
                    if x is None or x in self.unmapped or id(x) in reached:
                        continue
                    if y is None or (y not in self.unmapped and id(y) in reached):
                        reached.add(id(x))
                        grew = True
        lost = [r for r in self.rooms if r not in self.unmapped and id(r) not in reached]
        if lost and unmapped == 0:
            sys.exit(f"make_office_map.py: error: seed {seed}: {len(lost)} room(s) without a way "
                     "in; try another --seed")
        self.unmapped += lost

    # Corridors and bands -----------------------------------------------------------------
    def bands(self, count):
        """COUNT corridors across [0, S]: their (start, width), with bands >= 4 m between."""
        widths = [self.d.u(2.0, 2.8) for _ in range(count)]
        spare = self.S - sum(widths) - 4.0 * (count + 1)
        if spare < 0:
            sys.exit(f"make_office_map.py: error: --size {self.S} is too small for {count} "
                     "corridors")
        shares = [self.d.u(0.5, 1.5) for _ in range(count + 1)]
        depths = [4.0 + spare * s / sum(shares) for s in shares]
        out, pos = [], 0.0
        for k in range(count):
            pos += depths[k]
            out.append((pos, widths[k]))
            pos += widths[k]
        return out

    def layout(self):
        S, n = self.S, max(1, round(self.S / 25))
        T = OUTER_WALL
        self.walls += [(-T, S + T, -T, 0), (-T, S + T, S, S + T), (-T, 0, -T, S + T),
                       (S, S + T, -T, S + T)]
        horizontal, vertical = self.bands(n), self.bands(n)
        for (y, w) in horizontal:
            self.corridors.append(((0.0, S, y, y + w), True))
        for (x, w) in vertical:
            self.corridors.append(((x, x + w, 0.0, S), False))
        self.crossings = [(x, x + wx, y, y + wy) for (x, wx) in vertical for (y, wy) in horizontal]

        def intervals(cuts):
            edges, pos = [], 0.0
            for (a, w) in cuts:
                edges.append((pos, a))
                pos = a + w
            edges.append((pos, S))
            return edges

        xs, ys = intervals(vertical), intervals(horizontal)
        for i, (x0, x1) in enumerate(xs):
            for j, (y0, y1) in enumerate(ys):
                sides = set()
                if i > 0:
                    sides.add("W")
                if i < len(xs) - 1:
                    sides.add("E")
                if j > 0:
                    sides.add("S")
                if j < len(ys) - 1:
                    sides.add("N")
                self.block((x0, x1, y0, y1), sides)
        for room in self.rooms:
            self.outline(room)
        for room in self.rooms:
            self.add_doors(room)
        self.interior_doors()
        for room in self.rooms:
            self.furnish(room)
        for rect, horiz in self.corridors:
            self.furnish_corridor(rect, horiz)

    # Rooms --------------------------------------------------------------------------------
    def block(self, rect, sides):
        x0, x1, y0, y1 = rect
        if (x1 - x0) * (y1 - y0) <= 250.0 and self.d.chance(0.25):
            self.rooms.append(Room(rect, sides, open_plan=True))
            self.sizes.append((x1 - x0, y1 - y0))
            return
        # The main side: a corridor side along the block's longer dimension if there is one.
        long_sides = ("S", "N") if x1 - x0 >= y1 - y0 else ("W", "E")
        short_sides = ("W", "E") if long_sides == ("S", "N") else ("S", "N")
        candidates = [s for s in long_sides if s in sides] or [s for s in short_sides
                                                                if s in sides]
        main = candidates[self.d.index(len(candidates))]
        opposite = {"S": "N", "N": "S", "W": "E", "E": "W"}[main]
        horiz = main in ("S", "N")   # strips are cut along x for a main side S or N
        depth = (y1 - y0) if horiz else (x1 - x0)
        halves = [(rect, main)]
        if depth >= 9.0 and opposite in sides:
            f = self.d.u(0.4, 0.6)
            if horiz:
                cut = y0 + f * depth
                near, far = (x0, x1, y0, cut), (x0, x1, cut, y1)
                if main == "N":
                    near, far = far, near
            else:
                cut = x0 + f * depth
                near, far = (x0, cut, y0, y1), (cut, x1, y0, y1)
                if main == "E":
                    near, far = far, near
            halves = [(near, main), (far, opposite)]
        for half, side in halves:
            self.strips(half, side, sides, horiz)

    def alike(self, w, d):
        """Whether a room of W x D m would have nearly the size of one cut before (either way
        round): from inside, two rooms of one size differ only by their furniture."""
        return any(abs(w - a) < 0.4 and abs(d - b) < 0.4 or abs(w - b) < 0.4 and abs(d - a) < 0.4
                   for a, b in self.sizes)

    def strips(self, rect, main, block_sides, horiz):
        x0, x1, y0, y1 = rect
        a, b = (x0, x1) if horiz else (y0, y1)
        depth = (y1 - y0) if horiz else (x1 - x0)
        # Neighbours at least 1 m apart in width: two rooms alike side by side are one scan
        # translated by a room's width (office20's start room and its neighbour were).
        for _attempt in range(30):
            cuts, pos = [a], a
            while b - pos > 6.5:
                pos += self.d.u(2.5, 6.5)
                cuts.append(pos)
            if b - cuts[-1] < 2.5 and len(cuts) > 1:
                cuts.pop()
            cuts.append(b)
            widths = [cuts[k + 1] - cuts[k] for k in range(len(cuts) - 1)]
            if all(abs(widths[k + 1] - widths[k]) >= 1.0 for k in range(len(widths) - 1)) and \
                    (depth > 10.0 or not any(self.alike(w, depth) for w in widths)):
                break
        row = []
        for k in range(len(cuts) - 1):
            r = (cuts[k], cuts[k + 1], y0, y1) if horiz else (x0, x1, cuts[k], cuts[k + 1])
            # A strip deeper than 10 m: a front room on the corridor and a back room behind it,
            # entered through the front room.
            back = None
            if depth <= 10.0:
                self.sizes.append((widths[k], depth))
            else:
                for _attempt in range(20):
                    f = self.d.u(0.4, 0.65)
                    if not (self.alike(widths[k], f * depth)
                            or self.alike(widths[k], (1 - f) * depth)):
                        break
                self.sizes += [(widths[k], f * depth), (widths[k], (1 - f) * depth)]
                rx0, rx1, ry0, ry1 = r
                # The front room, the back room, and the back room's side towards the front.
                if main == "S":
                    cut = ry0 + f * depth
                    r, back, inner = (rx0, rx1, ry0, cut), (rx0, rx1, cut, ry1), "S"
                elif main == "N":
                    cut = ry1 - f * depth
                    r, back, inner = (rx0, rx1, cut, ry1), (rx0, rx1, ry0, cut), "N"
                elif main == "W":
                    cut = rx0 + f * depth
                    r, back, inner = (rx0, cut, ry0, ry1), (cut, rx1, ry0, ry1), "W"
                else:
                    cut = rx1 - f * depth
                    r, back, inner = (cut, rx1, ry0, ry1), (rx0, cut, ry0, ry1), "E"
            room = Room(r, self.corridor_sides_of(r, rect, block_sides) | {main})
            room.main = main
            row.append(room)
            self.rooms.append(room)
            if back is not None:
                behind = Room(back, self.corridor_sides_of(back, rect, block_sides))
                behind.through, behind.front = inner, room
                self.rooms.append(behind)
        for k in range(len(row) - 1):
            row[k].next_in_row = (row[k + 1], "E" if horiz else "N")

    def corridor_sides_of(self, r, half, block_sides):
        """The sides of room R that lie on its half-block's corridor sides."""
        return {s for s in block_sides if self.on_block_side(r, s, half, block_sides)}

    def on_block_side(self, r, s, half, block_sides):
        """Whether side S of room R lies on the outer boundary of its half-block on a side
        that faces a corridor (the half's own sides are its block's, except the split)."""
        if s not in block_sides:
            return False
        return abs(edge(r, s)[1] - edge(half, s)[1]) < 1e-9 and self.faces_corridor(r, s)

    def faces_corridor(self, r, s):
        horiz, fixed, a, b = edge(r, s)
        for rect, _ in self.corridors:
            cx0, cx1, cy0, cy1 = rect
            if horiz and (abs(fixed - cy0) < 1e-9 or abs(fixed - cy1) < 1e-9) and a < cx1 \
                    and cx0 < b:
                return True
            if not horiz and (abs(fixed - cx0) < 1e-9 or abs(fixed - cx1) < 1e-9) and a < cy1 \
                    and cy0 < b:
                return True
        return False

    def outline(self, room):
        x0, x1, y0, y1 = room.rect
        h = WALL / 2
        self.walls += [(x0 - h, x1 + h, y0 - h, y0 + h), (x0 - h, x1 + h, y1 - h, y1 + h),
                       (x0 - h, x0 + h, y0 - h, y1 + h), (x1 - h, x1 + h, y0 - h, y1 + h)]

    def door(self, room, side, width):
        horiz, fixed, a, b = edge(room.rect, side)
        # A narrow room gets a narrower door, but never one under 1.0 m.
        width = min(width, b - a - 0.8)
        if width < 1.0:
            return False
        # Not where another room's wall meets this one (the door would open onto a junction).
        ends = [(c[0] if horiz else c[1]) for other in self.rooms
                for c in ((other.rect[0], other.rect[2]), (other.rect[0], other.rect[3]),
                          (other.rect[1], other.rect[2]), (other.rect[1], other.rect[3]))
                if abs((c[1] if horiz else c[0]) - fixed) < 1e-9]
        for _attempt in range(10):
            start = self.d.u(a + 0.4, b - 0.4 - width)
            if not any(start - 0.4 < e < start + width + 0.4 for e in ends):
                break
        else:
            return False
        room.doors.append((side, start, start + width))
        if horiz:
            self.cuts.append((start, start + width, fixed - WALL, fixed + WALL))
            self.keep_out.append((start - 0.3, start + width + 0.3, fixed - DOOR_KEEP_OUT,
                                  fixed + DOOR_KEEP_OUT))
        else:
            self.cuts.append((fixed - WALL, fixed + WALL, start, start + width))
            self.keep_out.append((fixed - DOOR_KEEP_OUT, fixed + DOOR_KEEP_OUT, start - 0.3,
                                  start + width + 0.3))
        return True

    def add_doors(self, room):
        sides = sorted(room.corridor_sides)
        if getattr(room, "through", None):
            if self.door(room, room.through, self.d.u(1.0, 1.6)):
                self.links.append((room, room.front))
            if sides and self.d.chance(0.5):
                if self.door(room, sides[self.d.index(len(sides))], self.d.u(1.0, 1.8)):
                    self.links.append((room, None))
            return
        main = getattr(room, "main", None) or sides[self.d.index(len(sides))]
        wide = (2.0, 3.0) if room.open_plan else (1.0, 1.8)
        if self.door(room, main, self.d.u(*wide)):
            self.links.append((room, None))
        others = [s for s in sides if s != main]
        if others and (room.open_plan or self.d.chance(0.5)):
            if self.door(room, others[self.d.index(len(others))], self.d.u(*wide)):
                self.links.append((room, None))

    def interior_doors(self):
        for room in self.rooms:
            nxt = getattr(room, "next_in_row", None)
            if nxt and self.d.chance(0.25):
                if self.door(room, nxt[1], self.d.u(1.0, 1.6)):
                    self.links.append((room, nxt[0]))

    # Furniture ----------------------------------------------------------------------------
    def place(self, rect, gap=0.4):
        if any(overlaps(rect, k) for k in self.keep_out):
            return False
        if any(overlaps(rect, f, gap) for f in self.furniture):
            return False
        self.furniture.append(rect)
        return True

    def furnish(self, room):
        x0, x1, y0, y1 = room.rect
        ix0, ix1, iy0, iy1 = x0 + WALL / 2, x1 - WALL / 2, y0 + WALL / 2, y1 - WALL / 2
        area = (x1 - x0) * (y1 - y0)
        count = int(area / (4.0 if room.open_plan else 6.0) * self.d.u(0.6, 1.4))
        for _ in range(count):
            for _attempt in range(30):
                kind = self.d.u(0, 1)
                if kind < 0.5 or room.open_plan and kind < 0.75:
                    w, h = self.d.u(1.2, 2.0), self.d.u(0.7, 1.0)
                    if self.d.chance(0.5):
                        w, h = h, w
                    if ix1 - ix0 < w + 0.4 or iy1 - iy0 < h + 0.4:
                        continue
                    cx, cy = self.d.u(ix0 + 0.2, ix1 - 0.2 - w), self.d.u(iy0 + 0.2, iy1 - 0.2 - h)
                    table = (cx, cx + w, cy, cy + h)
                    if self.d.chance(1 / 3):
                        if self.place(table):
                            break
                        continue
                    if any(overlaps(table, k) for k in self.keep_out) or \
                            any(overlaps(table, f, 0.4) for f in self.furniture):
                        continue
                    leg = self.d.u(0.06, 0.1)
                    for (lx, ly) in ((cx, cy), (cx + w - leg, cy), (cx, cy + h - leg),
                                     (cx + w - leg, cy + h - leg)):
                        self.furniture.append((lx, lx + leg, ly, ly + leg))
                    break
                elif kind < 0.8:
                    depth, length = self.d.u(0.4, 0.6), self.d.u(0.8, 2.0)
                    side = "SNWE"[self.d.index(4)]
                    if side in "SN":
                        if ix1 - ix0 < length + 0.2:
                            continue
                        a = self.d.u(ix0, ix1 - length)
                        rect = ((a, a + length, iy0, iy0 + depth) if side == "S"
                                else (a, a + length, iy1 - depth, iy1))
                    else:
                        if iy1 - iy0 < length + 0.2:
                            continue
                        a = self.d.u(iy0, iy1 - length)
                        rect = ((ix0, ix0 + depth, a, a + length) if side == "W"
                                else (ix1 - depth, ix1, a, a + length))
                    if self.place(rect):
                        break
                else:
                    s = self.d.u(0.3, 0.5)
                    if ix1 - ix0 < s + 1.0 or iy1 - iy0 < s + 1.0:
                        continue
                    cx, cy = self.d.u(ix0 + 0.5, ix1 - 0.5 - s), self.d.u(iy0 + 0.5, iy1 - 0.5 - s)
                    if self.place((cx, cx + s, cy, cy + s)):
                        break

    def furnish_corridor(self, rect, horiz):
        x0, x1, y0, y1 = rect
        length = (x1 - x0) if horiz else (y1 - y0)
        for _ in range(int(length / 8.0 * self.d.u(0.6, 1.4))):
            for _attempt in range(30):
                pillar = self.d.chance(0.4)
                depth = self.d.u(0.3, 0.45) if pillar else self.d.u(0.35, 0.45)
                run = depth if pillar else self.d.u(0.8, 1.6)
                a = self.d.u(0.3, length - 0.3 - run)
                low = self.d.chance(0.5)
                if horiz:
                    wy0, wy1 = y0 + WALL / 2, y1 - WALL / 2
                    r = (x0 + a, x0 + a + run) + ((wy0, wy0 + depth) if low else
                                                  (wy1 - depth, wy1))
                else:
                    wx0, wx1 = x0 + WALL / 2, x1 - WALL / 2
                    r = ((wx0, wx0 + depth) if low else (wx1 - depth, wx1)) + (y0 + a, y0 + a + run)
                if any(overlaps(r, c, 1.0) for c in self.crossings):
                    continue
                if self.place(r, gap=1.0):
                    break

    # Raster -------------------------------------------------------------------------------
    def raster(self, res):
        x0 = y0 = -(OUTER_WALL + MARGIN)
        n = int(round((self.S + 2 * (OUTER_WALL + MARGIN)) / res))
        grid = np.full((n, n), UNKNOWN, dtype=np.uint8)   # row 0 is the bottom row
        centres = x0 + (np.arange(n) + 0.5) * res

        def fill(rect, value):
            a, b, c, d = rect
            i = np.nonzero((centres >= a - 1e-9) & (centres <= b + 1e-9))[0]
            j = np.nonzero((centres >= c - 1e-9) & (centres <= d + 1e-9))[0]
            if len(i) and len(j):
                grid[j[0]:j[-1] + 1, i[0]:i[-1] + 1] = value

        fill((0.0, self.S, 0.0, self.S), FREE)
        for w in self.walls:
            fill(w, OCC)
        for c in self.cuts:
            fill(c, FREE)
        for f in self.furniture:
            fill(f, OCC)
        # Rooms a SLAM run never entered: their doors closed, their inside unknown.
        for room in self.unmapped:
            rx0, rx1, ry0, ry1 = room.rect
            h = WALL / 2
            for w in ((rx0 - h, rx1 + h, ry0 - h, ry0 + h), (rx0 - h, rx1 + h, ry1 - h, ry1 + h),
                      (rx0 - h, rx0 + h, ry0 - h, ry1 + h), (rx1 - h, rx1 + h, ry0 - h, ry1 + h)):
                fill(w, OCC)
            fill((rx0 + h + 1e-6, rx1 - h - 1e-6, ry0 + h + 1e-6, ry1 - h - 1e-6), UNKNOWN)
        return grid, (x0, y0)


# Clearance and the route -------------------------------------------------------------------
def clearance(occ, res):
    """Distance, m, from each cell's centre to the nearest occupied cell's square (the centre
    distance less half a cell diagonal, a lower bound of the distance to the square), exact up
    to MAX_CLEARANCE and capped there: rows, then columns, each a windowed minimum."""
    cap = int(math.ceil(MAX_CLEARANCE / res)) + 1
    big = float(cap * cap * 4)
    h, w = occ.shape
    padded = np.pad(occ, cap, constant_values=False)
    row = np.full((h, w), big)
    for dx in range(-cap, cap + 1):
        hit = padded[cap:cap + h, cap + dx:cap + dx + w]
        row = np.where(hit, np.minimum(row, abs(dx)), row)
    rowsq = np.where(row < big, row * row, big)
    padded = np.pad(rowsq, ((cap, cap), (0, 0)), constant_values=big)
    d2 = np.full((h, w), big)
    for dy in range(-cap, cap + 1):
        d2 = np.minimum(d2, padded[cap + dy:cap + dy + h, :] + dy * dy)
    dist = np.sqrt(d2) * res - res / math.sqrt(2)
    return np.minimum(dist, MAX_CLEARANCE)


def segment_clearance(p, q, occ_xy, res):
    """The smallest distance from segment PQ to an occupied cell's square (lower bound: centre
    distance less half a cell diagonal), over the cells within reach."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    lo = np.minimum(p, q) - MAX_CLEARANCE
    hi = np.maximum(p, q) + MAX_CLEARANCE
    near = occ_xy[(occ_xy[:, 0] >= lo[0]) & (occ_xy[:, 0] <= hi[0]) & (occ_xy[:, 1] >= lo[1])
                  & (occ_xy[:, 1] <= hi[1])]
    if len(near) == 0:
        return MAX_CLEARANCE
    d = q - p
    L2 = float(d @ d)
    t = np.zeros(len(near)) if L2 == 0 else np.clip(((near - p) @ d) / L2, 0.0, 1.0)
    closest = p + t[:, None] * d
    return float(np.min(np.hypot(*(near - closest).T))) - res / math.sqrt(2)


def polyline_clearance(points, occ_xy, res):
    return min(segment_clearance(points[k], points[k + 1], occ_xy, res)
               for k in range(len(points) - 1))


def plan(free_clear, start, res):
    """Dijkstra over the search nodes from START (node index): (cost, length, parent)."""
    h, w = free_clear.shape
    ok = free_clear >= PLAN_CLEARANCE
    cost = np.full(h * w, np.inf)
    length = np.full(h * w, np.inf)
    parent = np.full(h * w, -1, dtype=np.int64)
    step = PLAN_STEP * res
    moves = [(dx, dy, step * math.hypot(dx, dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
             if dx or dy]
    clear = free_clear.ravel()
    okf = ok.ravel()
    cost[start], length[start] = 0.0, 0.0
    heap = [(0.0, start)]
    while heap:
        c, k = heapq.heappop(heap)
        if c > cost[k]:
            continue
        j, i = divmod(k, w)
        for dx, dy, dl in moves:
            ii, jj = i + dx, j + dy
            if not (0 <= ii < w and 0 <= jj < h):
                continue
            kk = jj * w + ii
            if not okf[kk]:
                continue
            # Prefer the middle of a corridor: a step costs more the nearer it is to a wall.
            nc = c + dl * (1.0 + 2.0 * max(0.0, 1.5 - clear[kk]))
            if nc < cost[kk]:
                cost[kk], length[kk], parent[kk] = nc, length[k] + dl, k
                heapq.heappush(heap, (nc, kk))
    return cost, length, parent


def simplify(path, occ_xy, res, need):
    """Greedy: from each kept point, the farthest later point reachable by a segment that keeps
    NEED of clearance."""
    out, k = [path[0]], 0
    while k < len(path) - 1:
        best = k + 1
        for m in range(len(path) - 1, k + 1, -1):
            if segment_clearance(path[k], path[m], occ_xy, res) >= need:
                best = m
                break
        out.append(path[best])
        k = best
    return out


def fillet(points, occ_xy, res):
    """Rounds each corner with the largest of 1.0, 0.7, 0.4 m radii (limited by 0.45 of the
    adjacent segments) whose arc keeps ROBOT_CLEARANCE; a corner none keeps stays sharp."""
    out = [points[0]]
    for k in range(1, len(points) - 1):
        a, b, c = (np.asarray(points[k + d], float) for d in (-1, 0, 1))
        u, v = b - a, c - b
        lu, lv = np.hypot(*u), np.hypot(*v)
        u, v = u / lu, v / lv
        turn = math.atan2(u[0] * v[1] - u[1] * v[0], float(u @ v))
        if abs(turn) < math.radians(5):
            out.append(tuple(b))
            continue
        done = False
        for r in (1.0, 0.7, 0.4):
            t = r * math.tan(abs(turn) / 2)          # tangent length
            if t > 0.45 * min(lu, lv):
                r = 0.45 * min(lu, lv) / math.tan(abs(turn) / 2)
                t = r * math.tan(abs(turn) / 2)
            p0 = b - u * t
            normal = np.array([-u[1], u[0]]) * (1 if turn > 0 else -1)
            centre = p0 + normal * r
            n = max(2, int(math.ceil(abs(turn) * r / 0.15)))
            start_angle = math.atan2(*(p0 - centre)[::-1])
            arc = [tuple(centre + r * np.array([math.cos(start_angle + turn * s / n),
                                                math.sin(start_angle + turn * s / n)]))
                   for s in range(n + 1)]
            if polyline_clearance([out[-1]] + arc, occ_xy, res) >= ROBOT_CLEARANCE:
                out += arc
                done = True
                break
        if not done:
            out.append(tuple(b))
    out.append(points[-1])
    return out


def length_of(points):
    return sum(math.dist(points[k], points[k + 1]) for k in range(len(points) - 1))


def route(office, grid, origin, res, lo, hi):
    occ = grid == OCC
    clear = clearance(occ, res)
    clear[grid != FREE] = -1.0
    jj, ii = np.nonzero(occ)
    occ_xy = np.column_stack([origin[0] + (ii + 0.5) * res, origin[1] + (jj + 0.5) * res])
    coarse = clear[PLAN_STEP // 2::PLAN_STEP, PLAN_STEP // 2::PLAN_STEP]
    ch, cw = coarse.shape

    def xy(k):
        j, i = divmod(int(k), cw)
        return (origin[0] + (PLAN_STEP * i + PLAN_STEP // 2 + 0.5) * res,
                origin[1] + (PLAN_STEP * j + PLAN_STEP // 2 + 0.5) * res)

    def room_of(p):
        for n, room in enumerate(office.rooms):
            x0, x1, y0, y1 = room.rect
            if x0 < p[0] < x1 and y0 < p[1] < y1:
                return n
        return None

    cells = np.nonzero(coarse.ravel() >= 0.8)[0]
    by_room = {}
    for k in cells:
        n = room_of(xy(k))
        if n is not None:
            by_room.setdefault(n, []).append(k)
    for _attempt in range(40):
        start_room = office.d.index(len(office.rooms))
        if start_room not in by_room:
            continue
        candidates = by_room[start_room]
        start = candidates[office.d.index(len(candidates))]
        _, length, parent = plan(coarse, int(start), res)
        ends = [k for n, ks in sorted(by_room.items()) if n != start_room for k in ks
                if lo + 1.0 <= length[k] <= hi + 1.5]
        if not ends:
            continue
        for _try in range(10):
            end = ends[office.d.index(len(ends))]
            chain = [end]
            while chain[-1] != start:
                chain.append(int(parent[chain[-1]]))
            cells_path = [xy(k) for k in reversed(chain)]
            pts = simplify(cells_path, occ_xy, res, PLAN_CLEARANCE)
            pts = fillet(pts, occ_xy, res)
            pts = [(round(x, 3), round(y, 3)) for x, y in pts]
            total = length_of(pts)
            c = polyline_clearance(pts, occ_xy, res)
            if lo <= total <= hi and c >= ROBOT_CLEARANCE:
                sx, sy = pts[0]
                j = int((sy - origin[1]) / res)
                i = int((sx - origin[0]) / res)
                if clear[j, i] < ROBOT_CLEARANCE:
                    continue
                yaw = math.atan2(pts[1][1] - pts[0][1], pts[1][0] - pts[0][0])
                return {"start": (sx, sy, round(yaw, 4)), "points": pts, "length": total,
                        "clearance": c, "start_clearance": float(clear[j, i]),
                        "rooms": (start_room, room_of(pts[-1]))}
    sys.exit("make_office_map.py: error: no route of the asked length; try another --seed")


def write(out_dir, name, grid, origin, res, rt, command):
    with open(os.path.join(out_dir, name + ".pgm"), "wb") as f:
        f.write(b"P5\n# formsim generated office, written by make_office_map.py\n%d %d\n255\n"
                % (grid.shape[1], grid.shape[0]))
        f.write(grid[::-1].tobytes())
    with open(os.path.join(out_dir, name + ".yaml"), "w") as f:
        f.write(f"# A generated office floor; regenerate with: {command}\n")
        f.write(f"image: {name}.pgm\nmode: trinary\nresolution: {res:g}\n"
                f"origin: [{origin[0]:g}, {origin[1]:g}, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with open(os.path.join(out_dir, name + "_route.yaml"), "w") as f:
        f.write(f"# The route through {name}.yaml; regenerate with: {command}\n")
        f.write("# Every point and segment is >= %.1f m from every occupied cell; the start has "
                ">= %.1f m all round.\n" % (ROBOT_CLEARANCE, ROBOT_CLEARANCE))
        f.write(f"length: {rt['length']:.3f}\nclearance: {rt['clearance']:.3f}\n"
                f"start_clearance: {rt['start_clearance']:.3f}\n")
        f.write("start: [%g, %g, %g]\n" % rt["start"])
        f.write("points: [" + ", ".join(f"[{x:g}, {y:g}]" for x, y in rt["points"]) + "]\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=float, required=True, help="floor side, m (>= 14)")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--name", required=True, help="writes NAME.pgm, NAME.yaml, NAME_route.yaml")
    ap.add_argument("--resolution", type=float, default=0.05, help="m per cell")
    ap.add_argument("--route-min", type=float, help="m (default 12 at size 20, 25 at 50)")
    ap.add_argument("--route-max", type=float, help="m (default 15 at size 20, 35 at 50)")
    ap.add_argument("--unmapped", type=float, default=0.0,
                    help="fraction of rooms left unknown with their doors closed, as in a SLAM "
                         "map of a floor whose closed rooms were never entered (default 0)")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    a = ap.parse_args(argv)
    if a.size < 14:
        ap.error("--size must be at least 14 m")
    if not 0.0 <= a.unmapped < 1.0:
        ap.error("--unmapped must be in [0, 1)")
    lo = a.route_min if a.route_min is not None else 12.0 + (a.size - 20.0) * 13.0 / 30.0
    hi = a.route_max if a.route_max is not None else 15.0 + (a.size - 20.0) * 20.0 / 30.0
    command = (f"make_office_map.py --size {a.size:g} --seed {a.seed} --name {a.name}"
               + (f" --resolution {a.resolution:g}" if a.resolution != 0.05 else "")
               + (f" --unmapped {a.unmapped:g}" if a.unmapped else "")
               + (f" --route-min {a.route_min:g}" if a.route_min is not None else "")
               + (f" --route-max {a.route_max:g}" if a.route_max is not None else ""))
    office = Office(a.size, a.seed, a.unmapped)
    grid, origin = office.raster(a.resolution)
    rt = route(office, grid, origin, a.resolution, lo, hi)
    write(a.out, a.name, grid, origin, a.resolution, rt, command)
    print(f"{a.name}: {grid.shape[1]}x{grid.shape[0]} cells, {len(office.rooms)} rooms, "
          f"{len(office.furniture)} furniture rectangles; route {rt['length']:.2f} m, "
          f"{len(rt['points'])} points, clearance {rt['clearance']:.3f} m, start clearance "
          f"{rt['start_clearance']:.3f} m, rooms {rt['rooms']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

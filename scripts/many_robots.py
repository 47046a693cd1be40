#!/usr/bin/env python3
"""Writes a scenario with N robots to stdout, for timing `formsim validate` on large inputs.

Robot 0 leads along a line; robot i follows robot i-1 (a chain, the deepest leader graph), the
robots standing on a square grid 1.5 m apart inside a closed wall. Usage:

    scripts/many_robots.py 8000 > /tmp/many.yaml
    /usr/bin/time -v build/release/src/cli/formsim validate /tmp/many.yaml
"""
import math
import sys


def main() -> None:
    if len(sys.argv) != 2 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit("usage: many_robots.py N")
    n = int(sys.argv[1])
    side = math.ceil(math.sqrt(n))
    half = 1.5 * side / 2 + 1.0
    out = [f"name: many_{n}", "duration: 10", "world:", "  walls:",
           f"    - points: [[{-half}, {-half}], [{half}, {-half}], [{half}, {half}], "
           f"[{-half}, {half}]]", "      closed: true", "robots:"]
    for i in range(n):
        x = -1.5 * (side - 1) / 2 + 1.5 * (i % side)
        y = -1.5 * (side - 1) / 2 + 1.5 * (i // side)
        out.append(f"  r{i}:")
        out.append(f"    start: [{x:.3f}, {y:.3f}, 0.0]")
        out.append("    localization: truth")
        if i == 0:
            out.append("    path: {type: line, from: [0, 0], to: [1, 0]}")
            out.append("    controller: {type: leader, speed: 0.3}")
        else:
            out.append(f"    leader: r{i - 1}")
            out.append("    controller: {type: distance_follower, speed: 0.3, d_target: 1.5}")
    print("\n".join(out))


if __name__ == "__main__":
    main()

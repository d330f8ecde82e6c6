#!/usr/bin/python3
"""Writes terrain.obj for the suite's low_sun scene: a gently bumpy height field (a few
sinusoids, slopes of a few degrees) on a regular grid, so that a sun a couple of degrees
above the horizon is at grazing elevation over much of it (its cap crosses the local
horizon on many faces). Deterministic: no random numbers.

  /usr/bin/python3 scenes/suite/make_terrain.py scenes/suite/terrain.obj
"""
import math
import sys

N = 56          # quads per side
HALF = 7.0      # the grid spans [-HALF, HALF] in x and z


def height(x, z):
    return (0.09 * math.sin(0.9 * x + 0.4) * math.cos(0.7 * z - 0.3)
            + 0.045 * math.sin(2.1 * x - 1.3 * z + 1.1)
            + 0.025 * math.cos(3.3 * z + 0.8 * x))


def main(path):
    lines = ["# Nusselt suite: low_sun terrain (make_terrain.py), %dx%d quads" % (N, N)]
    for j in range(N + 1):
        for i in range(N + 1):
            x = -HALF + 2 * HALF * i / N
            z = -HALF + 2 * HALF * j / N
            lines.append("v %.5f %.5f %.5f" % (x, height(x, z), z))
    for j in range(N):
        for i in range(N):
            a = j * (N + 1) + i + 1
            b, c, d = a + 1, a + N + 1, a + N + 2
            # counter-clockwise seen from above (+y): normals up
            lines.append("f %d %d %d" % (a, c, b))
            lines.append("f %d %d %d" % (b, c, d))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "terrain.obj")

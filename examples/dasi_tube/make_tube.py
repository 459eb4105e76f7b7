#!/usr/bin/env python3
"""Writes the straight-tube lumen of the Dasi et al. 2007 valve test as an ASCII STL (mm).

A cylinder along +z from z = 0 (inlet) to z = LENGTH, open at both ends (case.json reads it
with inputs.surface_kind open_ends; its two boundary loops are the declared openings).
Triangles face out of the lumen. Plain Python, no packages.

    python3 make_tube.py [--diameter 25] [--length 120] [--segments 96] [--out tube.stl]
"""
import argparse
import math
import os
import sys


def tube_triangles(diameter, length, segments):
    r = 0.5 * diameter
    rings = max(2, int(math.ceil(length / (math.pi * diameter / segments))) + 1)
    pts = [[(r * math.cos(2 * math.pi * k / segments), r * math.sin(2 * math.pi * k / segments),
             length * j / (rings - 1)) for k in range(segments)] for j in range(rings)]
    for j in range(rings - 1):
        for k in range(segments):
            a, b = pts[j][k], pts[j][(k + 1) % segments]
            c, d = pts[j + 1][(k + 1) % segments], pts[j + 1][k]
            yield a, b, c  # counter-clockwise seen from outside: outward normal
            yield a, c, d


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    s = math.sqrt(sum(x * x for x in n))
    return [x / s for x in n]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--diameter", type=float, default=25.0, help="lumen diameter, mm")
    p.add_argument("--length", type=float, default=120.0, help="tube length, mm")
    p.add_argument("--segments", type=int, default=96, help="facets around the tube")
    p.add_argument("--out", default=os.path.join(os.path.dirname(__file__) or ".", "tube.stl"))
    a = p.parse_args()
    for key, value, low in (("--diameter", a.diameter, 1.0), ("--length", a.length, 1.0),
                            ("--segments", a.segments, 12)):
        if not value >= low:
            sys.exit("make_tube.py: %s %s: must be at least %s" % (key, value, low))
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write("solid tube\n")
        for t in tube_triangles(a.diameter, a.length, a.segments):
            f.write(" facet normal %.9g %.9g %.9g\n  outer loop\n" % tuple(normal(*t)))
            for v in t:
                f.write("   vertex %.9g %.9g %.9g\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid tube\n")
    os.replace(tmp, a.out)  # complete or absent: no partial file
    print("%s: tube %.4g mm across, %.4g mm long" % (a.out, a.diameter, a.length))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes the FDA benchmark nozzle (sudden-expansion orientation) as a user would bring it:
an open wall surface (wall.stl) and flat inlet / outlet caps (inlet.stl, outlet.stl) sharing
the wall's end rings, binary STL in millimetres, flow along +z, z = 0 at the sudden expansion.

Geometry (Hariharan et al. 2011, J Biomech Eng 133:041002; FDA OSEL benchmark definition):
12 mm tube, conical contraction of 10 deg half angle to a 4 mm throat 40 mm long, sudden
expansion at z = 0 back to 12 mm. The tube lengths before the cone and after the expansion
are this script's choice (--upstream, --downstream, mm); the benchmark's own are longer.

    python3 make_nozzle.py --out DIR [--upstream 35] [--downstream 90] [--segments 96]
                           [--window T0 T1]

Also writes DIR/lines.json: the metrics.lines block for this geometry (case.json holds the one
for the default lengths): `centreline` (the axis, cap to cap), `wall` (a polyline 0.75 mm
inside the wall in the x-z plane, through the contraction, along the throat to z = 0 and
across to the large tube by z = 0.75 mm, for the wall pressure) and radial lines `radial_<z mm>` across the lumen at the PIV stations
inside the domain, averaged over --window (s).
"""
import json
import argparse
import math
import os
import struct
import sys

R_TUBE, R_THROAT, THROAT_LEN, HALF_ANGLE_DEG = 6.0, 2.0, 40.0, 10.0
CONE_LEN = (R_TUBE - R_THROAT) / math.tan(math.radians(HALF_ANGLE_DEG))  # 22.685 mm


def profile(upstream, downstream, step):
    """(z, r) points of the wall's meridian from the inlet end to the outlet end."""
    z_cone = -THROAT_LEN - CONE_LEN
    pts = []

    def line(z0, r0, z1, r1, first):
        n = max(1, int(math.ceil(math.hypot(z1 - z0, r1 - r0) / step)))
        for k in range(0 if first else 1, n + 1):
            t = k / n
            pts.append((z0 + t * (z1 - z0), r0 + t * (r1 - r0)))

    line(z_cone - upstream, R_TUBE, z_cone, R_TUBE, True)
    line(z_cone, R_TUBE, -THROAT_LEN, R_THROAT, False)
    line(-THROAT_LEN, R_THROAT, 0.0, R_THROAT, False)
    line(0.0, R_THROAT, 0.0, R_TUBE, False)  # the sudden expansion's flat annulus
    line(0.0, R_TUBE, downstream, R_TUBE, False)
    return pts


def radius(z):
    """The lumen's radius at z (mm); the throat's at z = 0."""
    z_cone = -THROAT_LEN - CONE_LEN
    if z < z_cone:
        return R_TUBE
    if z < -THROAT_LEN:
        return R_TUBE - (z - z_cone) * (R_TUBE - R_THROAT) / CONE_LEN
    return R_THROAT if z <= 0 else R_TUBE


def lines(z0, z1, window, inset=0.75):
    """metrics.lines for a nozzle from z0 to z1 (mm)."""
    z_cone = -THROAT_LEN - CONE_LEN
    wall = [(R_TUBE - inset, z0), (R_TUBE - inset, z_cone), (R_THROAT - inset, -THROAT_LEN),
            (R_THROAT - inset, 0.0), (R_TUBE - inset, inset), (R_TUBE - inset, z1)]
    out = [{"name": "centreline", "points": [0.0, 0.0, z0, 0.0, 0.0, z1],
            "samples": int(round(2 * (z1 - z0))) + 1, "window": window},
           {"name": "wall", "points": [v for r, z in wall for v in (r, 0.0, z)],
            "samples": int(round(2 * (z1 - z0))) + 1, "window": window}]
    for z in (-88.0, -64.0, -48.0, -42.0, -20.0, -8.0, 0.0, 8.0, 16.0, 24.0, 32.0, 40.0, 48.0,
              60.0, 80.0):
        if z0 + 5 < z < z1 - 5:
            r = radius(z) - 0.1
            out.append({"name": f"radial_{z:g}", "points": [-r, 0.0, z, r, 0.0, z], "samples": 49,
                        "window": window})
    return out


def ring(z, r, segments):
    return [(r * math.cos(2 * math.pi * k / segments), r * math.sin(2 * math.pi * k / segments), z)
            for k in range(segments)]


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    L = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / L for x in n]


def write_stl(path, triangles, name):
    """Binary STL, written to a temporary name and renamed when complete."""
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(name.encode("ascii").ljust(80, b" ")[:80])
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            f.write(struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0))
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="folder for wall.stl, inlet.stl, outlet.stl")
    ap.add_argument("--upstream", type=float, default=35.0,
                    help="12 mm tube before the cone, mm (the z = -88 mm station needs > 25.3)")
    ap.add_argument("--downstream", type=float, default=90.0,
                    help="12 mm tube after the expansion, mm (the z = 80 mm station needs > 80)")
    ap.add_argument("--segments", type=int, default=96, help="facets around the circumference")
    ap.add_argument("--step", type=float, default=1.0, help="largest facet length along z, mm")
    ap.add_argument("--window", type=float, nargs=2, default=[0.2, 0.3], metavar=("T0", "T1"),
                    help="lines.json: time window the lines are averaged over, s")
    a = ap.parse_args()
    for key in ("upstream", "downstream", "step"):
        if not getattr(a, key) > 0:
            sys.exit(f"make_nozzle.py: --{key} {getattr(a, key)} must be positive")
    if a.segments < 12:
        sys.exit(f"make_nozzle.py: --segments {a.segments} is below 12")
    os.makedirs(a.out, exist_ok=True)
    rings = [ring(z, r, a.segments) for z, r in profile(a.upstream, a.downstream, a.step)]
    n = a.segments
    wall = []
    # Normals out of the lumen (radially out on the tubes, -z on the expansion's annulus).
    for p, q in zip(rings, rings[1:]):
        for k in range(n):
            k1 = (k + 1) % n
            wall.append((p[k], q[k1], q[k]))
            wall.append((p[k], p[k1], q[k1]))
    first, last = rings[0], rings[-1]
    c_in, c_out = (0.0, 0.0, first[0][2]), (0.0, 0.0, last[0][2])
    inlet = [(c_in, first[(k + 1) % n], first[k]) for k in range(n)]  # normal -z, out
    outlet = [(c_out, last[k], last[(k + 1) % n]) for k in range(n)]  # normal +z, out
    write_stl(os.path.join(a.out, "wall.stl"), wall, "fda nozzle wall (mm)")
    write_stl(os.path.join(a.out, "inlet.stl"), inlet, "fda nozzle inlet cap (mm)")
    write_stl(os.path.join(a.out, "outlet.stl"), outlet, "fda nozzle outlet cap (mm)")
    text = json.dumps(lines(first[0][2], last[0][2], a.window), indent=1) + "\n"
    with open(os.path.join(a.out, "lines.json.tmp"), "w") as f:
        f.write(text)
    os.replace(os.path.join(a.out, "lines.json.tmp"), os.path.join(a.out, "lines.json"))
    print(f"wall.stl {len(wall)} triangles, z {first[0][2]:.3f} to {last[0][2]:.3f} mm; "
          f"inlet.stl, outlet.stl {n} triangles each (in {a.out})")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Puts the FDA nozzle's measurements (measured.csv) beside a run's metrics: the centreline
axial velocity at the PIV stations, the wall pressure relative to z = 0.032 m and the throat
pressure drop p(inlet tube) - p(z = 0), from the metrics stage's lines.csv (lines `centreline`
and `wall` of case.json), and draws them as comparison.svg.

    python3 compare_fda.py --metrics OUT/fda_nozzle/metrics --out DIR [--tube-station -0.09032]

Writes DIR/comparison.csv (quantity, z_m, measured mean/min/max, computed, error against the
mean, inside the labs' spread, inside 10 % of the mean), DIR/comparison.md and DIR/comparison.svg
(each file written under a temporary name and renamed when complete). A station outside the
computed line (a shortened domain) is listed with an empty computed value. Exits 1 naming the
file on a missing or malformed input.
"""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
P_REF_Z = 0.032  # m: the wall pressures are relative to the value here (the data set's choice)


def fail(msg):
    sys.exit(f"compare_fda.py: {msg}")


def read_measured(path):
    rows = {}
    try:
        with open(path, newline="") as f:
            lines = [l for l in f if not l.startswith("#")]
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    for r in csv.DictReader(lines):
        try:
            labs = [float(v) for k, v in r.items() if k.startswith("lab_") and v not in ("", None)]
            rows.setdefault(r["quantity"], []).append((float(r["z_m"]), labs))
        except (KeyError, ValueError):
            fail(f"{path}: bad row {r}")
    for q in ("centreline_velocity", "wall_pressure"):
        if q not in rows:
            fail(f"{path}: no {q} rows")
    return rows


def read_line(path, name):
    """(z_m, u_z, pressure) of line `name` in lines.csv, points with fluid only."""
    pts = []
    try:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r["line"] != name or r["u_z [m/s]"] == "":
                    continue
                pts.append((1e-3 * float(r["z_mm"]), float(r["u_z [m/s]"]),
                            float(r["pressure [Pa]"]) if r["pressure [Pa]"] else math.nan))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    except (KeyError, ValueError) as e:
        fail(f"{path}: not a metrics lines.csv ({e})")
    if len(pts) < 2:
        fail(f"{path}: no line '{name}' with fluid (declare it in metrics.lines)")
    pts.sort()
    return pts


def at(pts, z, col):
    """Linear interpolation in z; None outside the sampled span."""
    if z < pts[0][0] - 1e-9 or z > pts[-1][0] + 1e-9:
        return None
    for a, b in zip(pts, pts[1:]):
        if a[0] - 1e-9 <= z <= b[0] + 1e-9:
            t = 0.0 if b[0] == a[0] else (z - a[0]) / (b[0] - a[0])
            return a[col] + t * (b[col] - a[col])
    return pts[-1][col]


def row(quantity, z, labs, computed):
    mean, lo, hi = sum(labs) / len(labs), min(labs), max(labs)
    r = {"quantity": quantity, "z_m": z, "measured_mean": mean, "measured_min": lo,
         "measured_max": hi, "computed": computed, "error": None, "in_spread": None,
         "within_10pct": None}
    if computed is not None:
        r["error"] = computed - mean
        r["in_spread"] = lo <= computed <= hi
        r["within_10pct"] = abs(computed - mean) <= 0.1 * abs(mean)
    return r


def compare(measured, centre, wall, tube_z):
    out = []
    for z, labs in measured["centreline_velocity"]:
        out.append(row("centreline_velocity_m_s", z, labs, at(centre, z, 1)))
    p_ref = at(wall, P_REF_Z, 2)
    for z, labs in measured["wall_pressure"]:
        p = at(wall, z, 2)
        out.append(row("wall_pressure_Pa", z, labs,
                       None if p is None or p_ref is None else p - p_ref))
    # Throat pressure drop: inlet tube (tube_z) to the expansion (z = 0), per lab.
    by_z = {z: labs for z, labs in measured["wall_pressure"]}
    if tube_z not in by_z or 0.0 not in by_z:
        fail(f"measured.csv: no wall pressure at z = {tube_z} and 0")
    drops = [a - b for a, b in zip(by_z[tube_z], by_z[0.0])]
    p_t, p_0 = at(wall, tube_z, 2), at(wall, 0.0, 2)
    out.append(row("throat_pressure_drop_Pa", tube_z, drops,
                   None if p_t is None or p_0 is None else p_t - p_0))
    return out


def fmt(v, nd=4):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, str):
        return v
    return f"{v:.{nd}g}"


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def table_csv(rows):
    keys = list(rows[0].keys())
    lines = [",".join(keys)] + [",".join(fmt(r[k], 6) for k in keys) for r in rows]
    return "\n".join(lines) + "\n"


def table_md(rows):
    out = ["| quantity | z (m) | measured mean | labs min-max | computed | computed - mean | "
           "in spread | within 10 % |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['quantity']} | {r['z_m']:.5g} | {fmt(r['measured_mean'])} | "
                   f"{fmt(r['measured_min'])} to {fmt(r['measured_max'])} | "
                   f"{fmt(r['computed'])} | {fmt(r['error'], 3)} | {fmt(r['in_spread'])} | "
                   f"{fmt(r['within_10pct'])} |")
    return "\n".join(out) + "\n"


def svg_panel(x0, y0, w, h, title, ylabel, measured, curve):
    """One plot: measured mean with the labs' min-max bars, the computed line."""
    xs = [m[0] for m in measured] + [c[0] for c in curve]
    ys = [v for m in measured for v in m[1:]] + [c[1] for c in curve]
    xl, xh = min(xs), max(xs)
    yl, yh = min(ys + [0.0]), max(ys)
    pad = 0.05 * (yh - yl or 1.0)
    yl, yh = yl - pad, yh + pad
    X = lambda x: x0 + 64 + (x - xl) / ((xh - xl) or 1) * (w - 84)
    Y = lambda y: y0 + h - 35 - (y - yl) / ((yh - yl) or 1) * (h - 60)
    s = [f'<text x="{x0 + w / 2}" y="{y0 + 15}" text-anchor="middle" font-size="13">{title}</text>',
         f'<rect x="{X(xl)}" y="{Y(yh)}" width="{X(xh) - X(xl)}" height="{Y(yl) - Y(yh)}" '
         'fill="none" stroke="#888"/>',
         f'<text x="{x0 + w / 2}" y="{y0 + h - 5}" text-anchor="middle" font-size="11">z (m)</text>',
         f'<text x="{x0 + 12}" y="{y0 + h / 2}" font-size="11" transform="rotate(-90 {x0 + 12} '
         f'{y0 + h / 2})" text-anchor="middle">{ylabel}</text>']
    for k in range(5):
        xv, yv = xl + k * (xh - xl) / 4, yl + k * (yh - yl) / 4
        s.append(f'<text x="{X(xv)}" y="{Y(yl) + 14}" font-size="10" text-anchor="middle">'
                 f'{xv:.3g}</text>')
        s.append(f'<text x="{X(xl) - 4}" y="{Y(yv) + 3}" font-size="10" text-anchor="end">'
                 f'{yv:.3g}</text>')
    if curve:
        pts = " ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y in curve)
        s.append(f'<polyline points="{pts}" fill="none" stroke="#c03" stroke-width="1.5"/>')
    for z, mean, lo, hi in measured:
        s.append(f'<line x1="{X(z)}" x2="{X(z)}" y1="{Y(lo)}" y2="{Y(hi)}" stroke="#036"/>')
        s.append(f'<circle cx="{X(z)}" cy="{Y(mean)}" r="3" fill="#036"/>')
    return s


def svg(rows, centre, wall):
    p_ref = at(wall, P_REF_Z, 2)
    mv = [(r["z_m"], r["measured_mean"], r["measured_min"], r["measured_max"])
          for r in rows if r["quantity"] == "centreline_velocity_m_s"]
    mp = [(r["z_m"], r["measured_mean"], r["measured_min"], r["measured_max"])
          for r in rows if r["quantity"] == "wall_pressure_Pa"]
    cp = [] if p_ref is None else [(z, p - p_ref) for z, _, p in wall if not math.isnan(p)]
    W, H = 640, 300
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{2 * H + 20}" '
         'font-family="sans-serif">', '<rect width="100%" height="100%" fill="white"/>']
    s += svg_panel(0, 0, W, H, "Centreline axial velocity: PIV (5 labs, mean and range, blue), "
                   "SPH (red)", "u_z (m/s)", mv, [(z, u) for z, u, _ in centre])
    s += svg_panel(0, H + 20, W, H, "Wall pressure relative to z = 0.032 m: measured (2 labs), "
                   "SPH", "p (Pa)", mp, cp)
    s.append("</svg>")
    return "\n".join(s) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--metrics", required=True, help="the metrics stage folder (lines.csv)")
    ap.add_argument("--out", required=True, help="folder for comparison.csv/.md/.svg")
    ap.add_argument("--measured", default=os.path.join(HERE, "measured.csv"))
    ap.add_argument("--tube-station", type=float, default=-0.09032,
                    help="wall-pressure station in the inlet tube for the throat pressure drop "
                         "(a measured z; -0.06299 for a shortened inlet tube)")
    a = ap.parse_args()
    measured = read_measured(a.measured)
    lines = os.path.join(a.metrics, "lines.csv")
    centre, wall = read_line(lines, "centreline"), read_line(lines, "wall")
    rows = compare(measured, centre, wall, a.tube_station)
    os.makedirs(a.out, exist_ok=True)
    write_atomic(os.path.join(a.out, "comparison.csv"), table_csv(rows))
    write_atomic(os.path.join(a.out, "comparison.md"), table_md(rows))
    write_atomic(os.path.join(a.out, "comparison.svg"), svg(rows, centre, wall))
    print(table_md(rows), end="")


if __name__ == "__main__":
    main()

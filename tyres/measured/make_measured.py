#!/usr/bin/env python3
"""Writes the RECONSTRUCTED measurement tables of the 600/55-26.5 forestry
tyre at 100, 200 and 300 kPa (tyres/measured/README.md explains why they
are reconstructed and from what).

    python3 tyres/measured/make_measured.py          # write the nine tables
    python3 tyres/measured/make_measured.py --check  # compare, write nothing

Each table is a measured table of docs/formats/tables.md: flat-ground and
cleat force-deflection, and contact area (planimeter-style) against
deflection. Plain Python 3, no packages.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# Sourced geometry (docs/formats/tyre.md): free radius from the size
# designation, section width 600 mm.
R0 = 0.66655
# Reconstructed geometry of the tread: 1 cm shoulder drop at 0.24 m off
# centre (the SHOULDER_DROP of the shipped .tir files), tread 560 mm wide
# (the section width less the sidewall bulge of a flotation tyre).
SHOULDER_DROP, SHOULDER_Y = 0.010, 0.24
TREAD_HALF = 0.28
# The cleat: triangular, 90-degree apex, 50 mm high, centred under the hub.
CLEAT_H = 0.050
P_CARCASS = 60e3  # Pa: the carcass's share of the stiffness (make_tyres.py)
PRESSURES = (100e3, 200e3, 300e3)
MAX_LOAD = 60e3   # N: the tables stop where a wheel of this class stops


def flat_force(d, p):
    """The flat-ground curve the shipped .tir files were fitted to
    (tyres/make_tyres.py): 30 kN at 5 cm and 100 kPa, growing with
    p + 60 kPa and as deflection^1.85."""
    return 30e3 * (p + P_CARCASS) / (100e3 + P_CARCASS) * (max(d, 0.0) / 0.05) ** 1.85


def crown_radius(y):
    c = SHOULDER_DROP / SHOULDER_Y ** 2
    return R0 - c * y * y


def footprint(d):
    """Area and width of the geometric footprint: where the undeformed,
    rounded tread lies below the ground plane at deflection d, within the
    tread width (Simpson's rule across the width)."""
    c = SHOULDER_DROP / SHOULDER_Y ** 2
    half = min(TREAD_HALF, math.sqrt(d / c))
    h = R0 - d
    n = 2000
    total = 0.0
    for k in range(n + 1):
        y = -half + 2 * half * k / n
        r = crown_radius(y)
        a = math.sqrt(max(r * r - h * h, 0.0))
        w = 1 if k in (0, n) else (4 if k % 2 else 2)
        total += w * 2 * a
    return total * (2 * half / n) / 3, 2 * half


def flat_pressure(d, p):
    """Mean contact pressure on flat ground at deflection d: the flat curve
    over the geometric footprint."""
    if d <= 0:
        return 0.0
    return flat_force(d, p) / footprint(d)[0]


def cleat_force(d, p):
    """Pressed onto the cleat. The tread's contact pressure is taken to be
    the flat-ground mean pressure at the same deflection (the radial-spring
    hypothesis: pressure follows deflection), and the heavy tread band of a
    16-20 ply forestry tyre to bridge the wedge, so that this pressure acts
    over the wedge's whole projected intrusion, 2 min(d, h) long and as wide
    as the footprint at d. Once the tread reaches the ground beside the
    cleat (d > h), that contact adds the flat curve of d - h."""
    area, width = footprint(d)
    return flat_pressure(d, p) * 2 * min(d, CLEAT_H) * width + flat_force(d - CLEAT_H, p)


def deflection_at(load, p):
    return 0.05 * (load / (30e3 * (p + P_CARCASS) / (100e3 + P_CARCASS))) ** (1 / 1.85)


def header(kind, p, what):
    kpa = round(p / 1000)
    return [
        "# RECONSTRUCTED, NOT MEASURED: 600/55-26.5-class forestry tyre at %d kPa, %s." % (kpa, what),
        "# No measured table of this tyre could be sourced (the report's Fig. 47-51 carry",
        "# no numbers in the copy the project has). tyres/measured/README.md gives the",
        "# reconstruction; written by tyres/measured/make_measured.py: edit that, not this.",
        "#: source = reconstructed (tyres/measured/make_measured.py), not measured",
        "#: test = %s" % kind,
        "#: pressure = %d kPa" % kpa,
    ]


def tables():
    out = {}
    for p in PRESSURES:
        kpa = round(p / 1000)
        base = "forestry_600_55_26.5_%dkPa" % kpa
        dmax = deflection_at(MAX_LOAD, p)
        # flat: every 5 mm up to the largest load
        lines = header("flat", p, "force-deflection on flat, hard ground")
        lines += ["#: note = rounded to a load cell's 10 N", "deflection,fz", "mm,kN"]
        d = 5
        while d / 1000 <= dmax + 1e-9:
            lines.append("%d,%.2f" % (d, flat_force(d / 1000, p) / 1000))
            d += 5
        out[base + "_flat.csv"] = lines
        # cleat: every 5 mm to 30 mm past the cleat's height
        lines = header("cleat", p, "force-deflection pressed onto a triangular cleat")
        lines += ["#: height = 50 mm", "#: offset = 0 mm",
                  "#: note = 90-degree cleat across the whole width, centred under the hub; "
                  "deflection from first contact",
                  "deflection,fz", "mm,kN"]
        for d in range(5, round(CLEAT_H * 1000) + 35, 5):
            lines.append("%d,%.2f" % (d, cleat_force(d / 1000, p) / 1000))
        out[base + "_cleat.csv"] = lines
        # contact area: every 5 mm from 10 mm to the largest load
        lines = header("area", p, "contact area on flat, hard ground (planimeter)")
        lines += ["#: note = area to 1 cm2, width to 5 mm, load from the flat curve",
                  "deflection,load,area,width", "mm,kN,cm2,mm"]
        d = 10
        while d / 1000 <= dmax + 1e-9:
            a, w = footprint(d / 1000)
            lines.append("%d,%.2f,%d,%d" % (d, flat_force(d / 1000, p) / 1000, round(a * 1e4),
                                            5 * round(w * 1000 / 5)))
            d += 5
        out[base + "_area.csv"] = lines
    return out


def main():
    check = "--check" in sys.argv[1:]
    bad = 0
    for name, lines in sorted(tables().items()):
        text = "\n".join(lines) + "\n"
        path = os.path.join(HERE, name)
        if check:
            try:
                with open(path) as f:
                    same = f.read() == text
            except OSError:
                same = False
            print("%-45s %s" % (name, "ok" if same else "DIFFERS"))
            bad += not same
        else:
            tmp = path + ".tmp"
            with open(tmp, "w") as f:
                f.write(text)
            os.replace(tmp, path)
            print("wrote", path)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Writes the 600/55-26.5-class forestry tyre property files of this folder.

    python3 tyres/make_tyres.py           # rewrites tyres/forestry_600_55_26.5_*kPa.tir
    python3 tyres/make_tyres.py --check   # recomputes and compares, writes nothing

Plain Python 3, no packages. Every number it writes carries a comment in
the file saying whether it is sourced or reconstructed; the how is here.

The stiffness: K1 and K2 (per element, at 5 discs x 72 elements) are fitted
so that the flat-ground load-deflection of the five-disc model (model.md
§2-4: elements at 5 degrees, element 0 straight down, d_i = r_j -
(r0 - delta)/sin(theta_i), F_i = k1 d + k2 d^2 + the interradial terms,
clamped at >= 0, summed vertically as F_i sin(theta_i)) matches a
reconstructed curve for this tyre class, by least squares in relative error
over 2-8 cm of deflection.

The reconstructed curve (no measured numbers survive in the report's copy;
its Fig. 47 is unlabelled):

    F_t(delta, p) = F_ANCHOR * (p + P_CARCASS) / (100 kPa + P_CARCASS)
                    * (delta / 5 cm) ** M_TOE

  F_ANCHOR = 30 kN at 5 cm and 100 kPa: the wheel load of a Valmet 840
    class forwarder (about 13-14 t empty, about 12 t payload, eight wheels:
    17-32 kN a wheel) at the deflection a 600/55-26.5 runs at 100 kPa
    (15 % of its 330 mm section height), reconstructed.
  P_CARCASS = 60 kPa: the share of the load a stiff 16-20 ply-rating forestry
    carcass carries at zero pressure, as an equivalent pressure: vertical
    stiffness grows as p + P_CARCASS (the usual linear pressure rule for
    large off-road tyres), reconstructed.
  M_TOE = 1.85: on hard ground the lugs of a forestry tread and the rounded
    shoulders take the first centimetres, so the curve stiffens with
    deflection (between F ~ delta, a road tyre, and delta^2); reconstructed.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# --- sourced: the size designation 600/55-26.5 --------------------------------
SECTION_WIDTH = 0.600            # "600": section width in mm
ASPECT = 0.55                    # "55": section height / section width
RIM_DIAMETER = 26.5 * 0.0254     # "26.5": rim diameter in inches
SECTION_HEIGHT = ASPECT * SECTION_WIDTH
UNLOADED_RADIUS = round(RIM_DIAMETER / 2 + SECTION_HEIGHT, 5)  # 0.66655 m

# --- reconstructed --------------------------------------------------------------
DISCS, ELEMENTS = 5, 72
SHOULDER_DROP = 0.010            # crown drop of the outer discs (0.24 m off centre)
F_ANCHOR, D_ANCHOR, P_REF = 30e3, 0.05, 100e3
P_CARCASS = 60e3
M_TOE = 1.85
RHO_INTERRADIAL = 0.75           # K_INTERRADIAL / K1
ZETA = 0.05                      # vertical damping ratio of the tyre ("light")
G = 9.81
PRESSURES = (100e3, 200e3, 300e3)
# The first build's fitted values (the literal (3)-(4)), for the files' notes.
FIRST_BUILD = {100: ("18800", "109000", "14100", "131"), 200: ("30600", "178000", "23000", "201"),
               300: ("42400", "246000", "31800", "207")}
FIT_DELTAS = [0.02 + 0.0025 * i for i in range(25)]  # 2 .. 8 cm


def disc_radii(drop):
    """r_j = r0 - drop (y_j / y_max)^2 (model.md §2)."""
    ymax = (DISCS - 1) / 2 * SECTION_WIDTH / DISCS
    out = []
    for j in range(1, DISCS + 1):
        y = (j - (DISCS + 1) / 2) * SECTION_WIDTH / DISCS
        out.append(UNLOADED_RADIUS - (drop * (y / ymax) ** 2 if DISCS > 1 else 0.0))
    return out


def ring_flat(r, h):
    """(d_i, theta_i) of one disc of radius r, centre at height h over flat ground."""
    out = []
    for i in range(ELEMENTS):
        th = math.radians(90 + i * 360 / ELEMENTS)
        s = math.sin(th)
        out.append((max(0.0, r - h / s) if s > 0 else 0.0, th))
    return out


def ring_literal(ring, k1, k2, k):
    """Vertical force of one disc by the first build's literal (2)-(4)
    (INTERRADIAL_MODEL = 0), clamped at >= 0, times sin(theta)."""
    d = [x for x, _ in ring]
    n = len(ring)
    total = 0.0
    for i, (di, th) in enumerate(ring):
        if di <= 0:
            continue
        dp, dn = d[(i - 1) % n], d[(i + 1) % n]
        f = k1 * di + k2 * di * di
        if dp > 0 and dn > 0:
            f += k * (2 * di - dp - dn)
        elif dp > 0:
            f += k * (di - dp)
        elif dn > 0:
            f += k * (di - dn)
        total += max(f, 0.0) * math.sin(th)
    return total


def ring_solve(g, k1, k2, k):
    """The ring of model.md §4 (INTERRADIAL_MODEL = 1): the deflections that
    minimise sum k1 d^2/2 + k2 |d|^3/3 + k/2 (d_i+1 - d_i)^2 subject to
    d_i >= g_i (None: no ground), by projected Gauss-Seidel (each element's
    equation is a quadratic with a closed-form root), and the ground's force
    p_i on each element. The library solves the same problem by an active
    set (lib/src/tyre_ring.c); this is the slow, simple form."""
    n = len(g)
    d = [max(x, 0.0) if x is not None else 0.0 for x in g]
    for _ in range(10000):
        change = 0.0
        for i in range(n):
            s = k * (d[(i - 1) % n] + d[(i + 1) % n])
            # k1 x + k2 x^2 + 2 k x = s, x >= 0 (s >= 0 here)
            a, b = k2, k1 + 2 * k
            x = s / b if a == 0 else (-b + math.sqrt(b * b + 4 * a * s)) / (2 * a)
            if g[i] is not None and x < g[i]:
                x = g[i]
            change = max(change, abs(x - d[i]))
            d[i] = x
        if change <= 1e-15:
            break
    p = []
    for i in range(n):
        f = k1 * d[i] + k2 * d[i] * abs(d[i]) + k * (2 * d[i] - d[(i - 1) % n] - d[(i + 1) % n])
        p.append(max(f, 0.0) if g[i] is not None and d[i] <= g[i] + 1e-15 else 0.0)
    return d, p


def ring_force(ring, k1, k2, k):
    """Vertical force of one disc, the ring (the library's default)."""
    g = [x if x > 0 else None for x, _ in ring]
    _, p = ring_solve(g, k1, k2, k)
    return sum(pi * math.sin(th) for pi, (_, th) in zip(p, ring))


def flat_force(delta, k1, k2, k):
    h = UNLOADED_RADIUS - delta
    return sum(ring_force(ring_flat(r, h), k1, k2, k) for r in disc_radii(SHOULDER_DROP))


def log_force(pen, rc, k1, k2, k):
    """A log of radius rc across the track, the tyre pressed pen into it, no
    other ground: where the interradial springs matter."""
    zc = UNLOADED_RADIUS + rc - pen
    total = 0.0
    for r in disc_radii(SHOULDER_DROP):
        ring = []
        for i in range(ELEMENTS):
            th = math.radians(90 + i * 360 / ELEMENTS)
            s, c = math.sin(th), math.cos(th)
            ts = [zc / s] if s > 0 else []
            b = -zc * s
            disc = b * b - (zc * zc - rc * rc)
            if disc >= 0 and -b - math.sqrt(disc) > 0:
                ts.append(-b - math.sqrt(disc))
            t = min(ts) if ts else 1e9
            ring.append((max(0.0, r - t), th))
        total += ring_force(ring, k1, k2, k)
    return total


def target(delta, p):
    return F_ANCHOR * (p + P_CARCASS) / (P_REF + P_CARCASS) * (delta / D_ANCHOR) ** M_TOE


def sig3(x):
    if x == 0:
        return 0.0
    return round(x, 2 - int(math.floor(math.log10(abs(x)))))


def fit(p):
    """K1, K2 >= 0 by least squares in relative error, with K_INTERRADIAL =
    RHO_INTERRADIAL K1. The ring's force is homogeneous of degree one in
    the stiffnesses but not linear in K1 and K2 apart, so this is Gauss-
    Newton on (K1, K2) with the derivatives by differences."""
    k1, k2 = 20e3, 1e5
    for _ in range(6):
        rows = []
        for d in FIT_DELTAS:
            t = target(d, p)
            f = flat_force(d, k1, k2, RHO_INTERRADIAL * k1)
            h1, h2 = 1e-4 * k1, 1e-4 * max(k2, 1e3)
            j1 = (flat_force(d, k1 + h1, k2, RHO_INTERRADIAL * (k1 + h1)) - f) / h1 / t
            j2 = (flat_force(d, k1, k2 + h2, RHO_INTERRADIAL * k1) - f) / h2 / t
            rows.append((j1, j2, 1 - f / t))
        s11 = sum(a * a for a, _, _ in rows)
        s12 = sum(a * b for a, b, _ in rows)
        s22 = sum(b * b for _, b, _ in rows)
        t1 = sum(a * r for a, _, r in rows)
        t2 = sum(b * r for _, b, r in rows)
        det = s11 * s22 - s12 * s12
        k1, k2 = k1 + (t1 * s22 - t2 * s12) / det, k2 + (s11 * t2 - s12 * t1) / det
        if k2 < 0:
            k2 = 0.0
    return sig3(k1), sig3(k2)


def deflection_at(load, k1, k2, k):
    lo, hi = 0.0, 0.3
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if flat_force(mid, k1, k2, k) < load:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def tyre(p):
    k1, k2 = fit(p)
    k = sig3(RHO_INTERRADIAL * k1)
    # C_RADIAL: damping ratio ZETA for the wheel load F_ANCHOR (mass F/g) on
    # the tangent stiffness at that load; an element moving with the wheel
    # at speed v deflects at v sin(theta) and pushes up with c v sin^2(theta).
    d0 = deflection_at(F_ANCHOR, k1, k2, k)
    # (a secant over +-5 mm: the 5-degree ring's curve has small steps)
    kt = (flat_force(d0 + 5e-3, k1, k2, k) - flat_force(d0 - 5e-3, k1, k2, k)) / 1e-2
    s2 = 0.0
    for r in disc_radii(SHOULDER_DROP):
        for di, th in ring_flat(r, UNLOADED_RADIUS - d0):
            if di > 0:
                s2 += math.sin(th) ** 2
    c_total = 2 * ZETA * math.sqrt(kt * F_ANCHOR / G)
    c = sig3(c_total / s2)
    curve = [(d, target(d, p), flat_force(d, k1, k2, k), flat_force(d, k1, k2, 0.0))
             for d in (0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08)]
    logs = [(pen, log_force(pen, 0.1, k1, k2, 0.0), log_force(pen, 0.1, k1, k2, k))
            for pen in (0.03, 0.04)]
    return dict(p=p, k1=k1, k2=k2, k=k, c=c, d0=d0, kt=kt, c_total=c_total,
                curve=curve, logs=logs)


def tir_text(t):
    kpa = int(round(t["p"] / 1e3))
    L = []
    w = L.append
    w("$--------------------------------------------------------------------------")
    w("$ A 600/55-26.5-class forestry tyre at %d kPa: the class a Valmet 840" % kpa)
    w("$ forwarder runs on. Skog five-disc tyre property file (docs/formats/tyre.md).")
    w("$ Written by tyres/make_tyres.py; edit that script, not this file.")
    w("$ Every number says whether it is SOURCED (and from what) or RECONSTRUCTED.")
    w("$")
    w("$ Flat-ground load-deflection of this set (the five-disc model, N):")
    w("$   deflection  reconstructed  model  model without K_INTERRADIAL")
    for d, ft, fm, f0 in t["curve"]:
        w("$   %4.0f mm    %8.0f      %7.0f   %7.0f" % (d * 1e3, ft, fm, f0))
    w("$ On a log of radius 0.1 m (no other ground), N:")
    for pen, f0, fk in t["logs"]:
        w("$   pressed %2.0f mm: %6.0f without K_INTERRADIAL, %6.0f with it"
          % (pen * 1e3, f0, fk))
    w("$ Refitted for the ring (INTERRADIAL_MODEL = 1, model.md §4 revised): the")
    w("$ free elements beside the contact now carry load, so K1, K2 and with them")
    w("$ K_INTERRADIAL and C_RADIAL were fitted again to the same curve; the first")
    w("$ build's set (literal (3)-(4)) was K1 %s, K2 %s, K_INTERRADIAL %s, C_RADIAL %s."
      % FIRST_BUILD[kpa])
    w("$--------------------------------------------------------------------------")
    def kv(key, value, comment=None):
        line = "%-20s = %s" % (key, value)
        w(line if comment is None else "%-34s $ %s" % (line, comment))

    w("[MDI_HEADER]")
    kv("FILE_TYPE", "'tir'")
    kv("FILE_VERSION", "1.0")
    kv("FILE_FORMAT", "'ASCII'")
    w("[UNITS]")
    kv("LENGTH", "'meter'")
    kv("FORCE", "'newton'")
    kv("ANGLE", "'radians'")
    kv("MASS", "'kg'")
    kv("TIME", "'second'")
    w("[MODEL]")
    kv("PROPERTY_FILE_FORMAT", "'SKOG5DISC'")
    kv("OUTSIDE_MODE", "0", "edge height held off the grid (the library's default)")
    kv("INTERRADIAL_MODEL", "1", "the radial-interradial ring of model.md §4 (the default)")
    w("[DIMENSION]")
    kv("UNLOADED_RADIUS", "%.5f" % UNLOADED_RADIUS,
       "SOURCED: size designation: 26.5 in rim / 2 + 0.55 x 600 mm")
    kv("WIDTH", "%.3f" % SECTION_WIDTH, "SOURCED: size designation: 600 mm section width")
    kv("SHOULDER_DROP", "%.3f" % SHOULDER_DROP,
       "RECONSTRUCTED: rounded shoulders, 1 cm at 0.24 m off centre")
    w("[OPERATING_CONDITIONS]")
    if kpa == 100:
        kv("INFLATION_PRESSURE", "%.0f" % t["p"],
           "SOURCED: the report's test pressure (Fig. 47, 52-55)")
    else:
        kv("INFLATION_PRESSURE", "%.0f" % t["p"],
           "CHOSEN: a harder inflation (the report tested several)")
    w("[DISCRETISATION]")
    kv("DISCS", "%d" % DISCS, "SOURCED: the report's five discs (Fig. 14)")
    kv("ELEMENTS", "%d" % ELEMENTS, "SOURCED: model.md §2 default, 5 degrees")
    kv("REFERENCE_DISCS", "%d" % DISCS, "the counts K1, K2, K_INTERRADIAL are for")
    kv("REFERENCE_ELEMENTS", "%d" % ELEMENTS, "(model.md §4)")
    w("[VERTICAL]")
    kv("K1", "%.6g" % t["k1"], "RECONSTRUCTED: fitted to the curve above (make_tyres.py)")
    kv("K2", "%.6g" % t["k2"], "RECONSTRUCTED: fitted with K1")
    kv("K_INTERRADIAL", "%.6g" % t["k"],
       "RECONSTRUCTED: %.2f x K1: matters on a log, little on flat ground" % RHO_INTERRADIAL)
    kv("C_RADIAL", "%.6g" % t["c"],
       "RECONSTRUCTED: damping ratio %.2f, %.0f kN on the tyre" % (ZETA, F_ANCHOR / 1e3))
    w("[FRICTION]")
    kv("MU_SCALE", "1.0", "RECONSTRUCTED: the ground's mu as it is")
    w("[LONGITUDINAL]")
    kv("SLIP_A", "0.25", "RECONSTRUCTED: peak mu/mu0 0.88 at 37 % slip, 0.75 at 100 %")
    kv("SLIP_B", "10", "RECONSTRUCTED: with SLIP_A, the shape of the report's Fig. 18")
    w("[LATERAL]")
    kv("LATERAL_K", "5", "RECONSTRUCTED: 58 % of mu N at 10 degrees, 82 % at 20")
    w("[TRANSIENT]")
    kv("RELAXATION_LENGTH_X", "0.30", "RECONSTRUCTED: about the contact half-length at 5 cm")
    kv("RELAXATION_LENGTH_Y", "0.50", "RECONSTRUCTED: longer than sigma_x, as on pneumatic tyres")
    kv("C_TANGENTIAL", "0.2", "RECONSTRUCTED: damping ratio ~0.4 of the standstill spring: settles within ~1 s")
    kv("V_MIN", "0.05", "RECONSTRUCTED: a quarter of the slowest working speed, 0.2 m/s")
    w("[CONTACT_AREA]")
    kv("SUPERELLIPSE_N", "3.0", "RECONSTRUCTED: between ellipse (2) and rectangle")
    kv("CONTACT_HALF_WIDTH", "%.3f" % (SECTION_WIDTH / 2), "RECONSTRUCTED: half the section width")
    kv("ELEMENT_AREA", "0", "0: arc length x disc width (model.md §11)")
    return "\n".join(L) + "\n"


def main():
    check = "--check" in sys.argv[1:]
    bad = 0
    for p in PRESSURES:
        t = tyre(p)
        worst = max(abs(fm / ft - 1) for d, ft, fm, _ in t["curve"] if d >= 0.03)
        print("%3.0f kPa: K1 %.6g N/m, K2 %.6g N/m^2, K_INTERRADIAL %.6g N/m, C_RADIAL %.6g N s/m;"
              " 30 kN at %.1f mm, tangent %.0f kN/m; worst misfit 3-8 cm %.1f %%"
              % (p / 1e3, t["k1"], t["k2"], t["k"], t["c"], t["d0"] * 1e3, t["kt"] / 1e3,
                 worst * 100))
        path = os.path.join(HERE, "forestry_600_55_26.5_%dkPa.tir" % round(p / 1e3))
        text = tir_text(t)
        if check:
            try:
                with open(path) as f:
                    same = f.read() == text
            except OSError:
                same = False
            if not same:
                print("  %s differs from what the script writes" % path)
                bad = 1
        else:
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
    return bad


if __name__ == "__main__":
    sys.exit(main())

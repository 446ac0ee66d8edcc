#!/usr/bin/env python3
"""Reconstructed P10 test tracks as Geodimeter job files (tracks/README.md).

The report's six tracks at P10, Strängnäs, were surveyed with a Geodimeter
total station; the data are lost. This script makes up surveys the way a
crew records them: one or two station setups on known control points, a
reference object for the orientation, and per point the raw horizontal
angle, zenith angle and slope distance with instrument noise, the pole's
target height, and a point code. Points are denser on stones. Beside each
job it writes the area file (coordinates) that the instrument's own
reduction of those same observations gives, rounded to the millimetre as
an instrument records it, and the geo2grid options that put the grid in the
track's frame.

    python3 tracks/make_tracks.py [OUTDIR]     (default: the script's folder)

Everything is seeded: the same script writes the same files.
"""
import math
import os
import random
import sys

GON = math.pi / 200.0

# --- instrument and crew --------------------------------------------------
ANGLE_SIGMA_GON = 0.001  # 1 mgon (3"), a 3" total station
DIST_SIGMA_M = 0.002  # 2 mm
DIST_PPM = 2e-6  # + 2 ppm of the distance
POLE_TILT_M = 0.003  # the pole's tip against its prism: 3 mm, one sigma per axis
POLE_HEIGHTS = (1.300, 1.500)  # the two heights the crew uses
SITE_E, SITE_N, SITE_Z = 1000.0, 5000.0, 45.0  # the site's local grid


def gon(rad):
    return (rad / GON) % 400.0


class Track:
    """A track: its surface in its own frame (u along, v to the left) and
    where it lies in the site grid."""

    def __init__(self, number, title, length, width, bearing_gon, start_e, start_n, seed):
        self.number, self.title = number, title
        self.length, self.width = length, width
        self.bearing = bearing_gon * GON  # clockwise from north
        self.start_e, self.start_n = start_e, start_n
        self.rng = random.Random(seed)
        self.stones = []  # (u, v, R, h)
        self.logs = []  # (u, radius, height above ground)
        self.ground = lambda u, v: 0.0

    def to_site(self, u, v):
        # u along the bearing, v to its left (90 deg anticlockwise)
        se, sn = math.sin(self.bearing), math.cos(self.bearing)
        return (self.start_e + u * se - v * sn, self.start_n + u * sn + v * se)

    def height(self, u, v):
        z = self.ground(u, v)
        for (su, sv, r, h) in self.stones:
            d = math.hypot(u - su, v - sv)
            if d < r:  # the report's stone: a paraboloid of revolution (Fig. 29)
                z = max(z, self.ground(su, sv) + h * (1 - (d / r) ** 2))
        for (lu, r, h) in self.logs:
            # a log across the track, half buried: its axis at the ground,
            # its top h = r above it
            du = abs(u - lu)
            if du < r:
                z = max(z, self.ground(lu, v) + h - r + math.sqrt(r * r - du * du))
        return SITE_Z + z

    def code(self, u, v):
        for (su, sv, r, h) in self.stones:
            if math.hypot(u - su, v - sv) < r:
                return "STONE"
        for (lu, r, h) in self.logs:
            if abs(u - lu) < r:
                return "LOG"
        return "GROUND"

    def place_stones(self, count, rmin, rmax, hmin, hmax):
        tries = 0
        while len(self.stones) < count and tries < 20000:
            tries += 1
            r = self.rng.uniform(rmin, rmax)
            h = self.rng.uniform(hmin, hmax)
            u = self.rng.uniform(1.0 + r, self.length - 1.0 - r)
            v = self.rng.uniform(-self.width / 2 + r + 0.1, self.width / 2 - r - 0.1)
            if all(math.hypot(u - a, v - b) > r + c + 0.2 for (a, b, c, _) in self.stones):
                self.stones.append((u, v, r, h))

    def survey_points(self):
        """Where the crew puts the pole: (name, u, v) in walking order."""
        rng, pts = self.rng, []
        step, margin = 0.4, 0.6  # ground points every 0.4 m, 0.6 m beyond the edges
        nu = int(round((self.length + 2 * margin) / step))
        nv = int(round((self.width + 2 * margin) / step))
        for i in range(nu + 1):
            cols = range(nv + 1) if i % 2 == 0 else range(nv, -1, -1)  # walking back and forth
            for j in cols:
                u = -margin + i * step + (rng.uniform(-0.1, 0.1) if 0 < i < nu else 0.0)
                v = -self.width / 2 - margin + j * step + rng.uniform(-0.1, 0.1)
                if any(math.hypot(u - a, v - b) < c * 1.15 for (a, b, c, _) in self.stones):
                    continue
                if any(abs(u - lu) < r * 2.3 for (lu, r, _) in self.logs):
                    continue
                pts.append((u, v))
        for (su, sv, r, h) in self.stones:  # the top, then rings out to the foot
            pts.append((su, sv))
            for frac, n in ((0.35, 6), (0.7, 10), (0.95, 14), (1.15, 14)):
                phase = rng.uniform(0, 2 * math.pi)
                for q in range(n):
                    a = phase + 2 * math.pi * q / n
                    pts.append((su + frac * r * math.cos(a), sv + frac * r * math.sin(a)))
        for (lu, r, h) in self.logs:  # lines along the log: crest, flanks, feet
            for du in (-2.0, -1.15, -0.85, -0.5, 0.0, 0.5, 0.85, 1.15, 2.0):
                k = int((self.width + 2 * margin) / 0.2)
                for j in range(k + 1):
                    pts.append((lu + du * r, -self.width / 2 - margin + j * 0.2 + rng.uniform(-0.01, 0.01)))
        return pts


def make_tracks():
    tracks = []
    t = Track(1, "flat gravel reference track, 2 % crossfall", 25.0, 4.0, 63.5, 1010.0, 5020.0, 101)
    t.ground = lambda u, v: 0.02 * v + 0.01 * math.sin(2 * math.pi * u / 12.0)
    tracks.append(t)
    t = Track(2, "undulating track: waves 0.1 m high, 6 m long", 25.0, 4.0, 63.5, 1013.6, 5013.0, 202)
    t.ground = lambda u, v: 0.05 * math.sin(2 * math.pi * u / 6.0) + 0.01 * v
    tracks.append(t)
    t = Track(3, "side slope: 15 % across with scattered low stones", 25.0, 4.5, 63.5, 1017.2, 5006.0, 303)
    t.ground = lambda u, v: 0.15 * v + 0.02 * math.sin(2 * math.pi * u / 9.0)
    t.place_stones(6, 0.2, 0.35, 0.05, 0.12)
    tracks.append(t)
    t = Track(4, "ditch crossing: 0.35 m deep, 2.5 m wide, at 12 m", 25.0, 4.0, 63.5, 1020.8, 4999.0, 404)
    t.ground = lambda u, v: -0.35 * math.exp(-(((u - 12.0) / 0.9) ** 2)) + 0.01 * v
    tracks.append(t)
    t = Track(5, "stony track (the report's track 5): paraboloid stones 0.1-0.4 m high",
              25.0, 4.5, 63.5, 1024.4, 4992.0, 505)
    t.ground = lambda u, v: 0.03 * math.sin(2 * math.pi * u / 10.0) + 0.01 * math.cos(2 * math.pi * v / 4.0)
    t.place_stones(24, 0.25, 0.55, 0.10, 0.40)
    tracks.append(t)
    t = Track(6, "logs across the track: three, half buried, 0.12-0.2 m high", 25.0, 4.0, 63.5, 1028.0,
              4985.0, 606)
    t.ground = lambda u, v: 0.01 * v + 0.015 * math.sin(2 * math.pi * u / 8.0)
    t.logs = [(6.0, 0.12, 0.12), (12.5, 0.16, 0.16), (19.0, 0.20, 0.20)]
    tracks.append(t)
    return tracks


class Instrument:
    def __init__(self, rng):
        self.rng = rng

    def angle(self, rad):
        return rad + self.rng.gauss(0.0, ANGLE_SIGMA_GON * GON)

    def noise_gon(self):
        return self.rng.gauss(0.0, ANGLE_SIGMA_GON)

    def distance(self, d):
        return d + self.rng.gauss(0.0, DIST_SIGMA_M + DIST_PPM * d)


def reduce(st, ih, orient, ha_gon, va_gon, sd, th):
    """The instrument's reduction of one recorded observation (the rule
    geo2grid implements, written out again here on its own)."""
    az = (ha_gon + orient) * GON
    v = va_gon * GON
    hd = sd * math.sin(v)
    return (st[0] + hd * math.sin(az), st[1] + hd * math.cos(az), st[2] + ih + sd * math.cos(v) - th)


def write_track(t, outdir):
    rng = t.rng
    inst = Instrument(random.Random(t.number * 7919))
    # Control: two stations on either long side of the track, beyond its
    # ends, and a reference object far off (coordinates known from the
    # site's control survey, given to the millimetre).
    s1 = t.to_site(-3.0, t.width / 2 + 4.0)
    s2 = t.to_site(t.length + 3.0, -t.width / 2 - 4.0)
    ro = t.to_site(t.length / 2, t.width / 2 + 60.0)
    stations = [("S%d1" % t.number, s1[0], s1[1], SITE_Z + 0.8, 1.552),
                ("S%d2" % t.number, s2[0], s2[1], SITE_Z + 0.6, 1.604)]
    stations = [(n, round(e, 3), round(no, 3), round(z, 3), ih) for (n, e, no, z, ih) in stations]
    ro = (round(ro[0], 3), round(ro[1], 3))
    pts = t.survey_points()
    # the track's end marks on its centre line, which the crew also surveys
    named = [("A0", 0.0, 0.0), ("A%d" % int(t.length), t.length, 0.0)]
    named += [("%d" % (1001 + k), u, v) for k, (u, v) in enumerate(pts)]
    half = t.length / 2
    job = ["50=P10TRACK%d" % t.number, "51=12-06-97", "53=SKOGFORSK", "54=P10 STRANGNAS",
           "0=%s" % t.title, "0=RECONSTRUCTION made by tracks/make_tracks.py, not measured data",
           "23=1111"]
    area = ["50=P10TRACK%d" % t.number, "23=1111"]
    for si, (sname, se, sn, sz, ih) in enumerate(stations):
        mine = [p for p in named if (p[1] < half) == (si == 0)] if len(stations) > 1 else named
        # The circle is not oriented: its zero lies anywhere.
        circle0 = rng.uniform(0, 400.0)
        bearing_ro = gon(math.atan2(ro[0] - se, ro[1] - sn))
        reading_ro = (gon(inst.angle(bearing_ro * GON)) - circle0) % 400.0
        job += ["2=%s" % sname, "3=%.3f" % ih, "37=%.3f" % sn, "38=%.3f" % se, "39=%.3f" % sz]
        if si == 0:  # the reference bearing keyed in
            job += ["62=RO1", "21=%.4f" % bearing_ro, "7=%.4f" % reading_ro]
            orient = bearing_ro - reading_ro
        else:  # the reference object's coordinates
            job += ["62=RO1", "37=%.3f" % ro[1], "38=%.3f" % ro[0], "7=%.4f" % reading_ro]
            orient = gon(math.atan2(ro[0] - se, ro[1] - sn)) - reading_ro
        th = None
        for (name, u, v) in mine:
            e, n = t.to_site(u, v)
            z = t.height(u, v)
            pole = POLE_HEIGHTS[1] if t.code(u, v) == "STONE" else POLE_HEIGHTS[0]
            # the prism is where the pole puts it, a little off the tip
            pe = e + rng.gauss(0, POLE_TILT_M)
            pn = n + rng.gauss(0, POLE_TILT_M)
            de, dn, dz = pe - se, pn - sn, z + pole - (sz + ih)
            hd = math.hypot(de, dn)
            sd = math.hypot(hd, dz)
            ha = (gon(inst.angle(math.atan2(de, dn))) - circle0) % 400.0
            va = gon(inst.angle(math.atan2(hd, dz)))
            sdm = inst.distance(sd)
            block = ["5=%s" % name, "4=%s" % t.code(u, v)]
            if pole != th:  # the instrument records the target height when it changes
                block.append("6=%.3f" % pole)
                th = pole
            # face I only, but the end marks in both faces, as a check
            r4 = lambda x: float("%.4f" % x)
            if name.startswith("A"):
                h1, v1 = r4(ha), r4(va)
                h2 = r4((ha + 200.0 + inst.noise_gon()) % 400.0)
                v2 = r4(400.0 - va + inst.noise_gon())
                block += ["24=%.4f" % h1, "25=%.4f" % v1, "17=%.4f" % h2, "18=%.4f" % v2, "9=%.3f" % sdm]
                # the mean of the faces, as the reduction forms it
                d = (h2 - 200.0 - h1 + 200.0) % 400.0 - 200.0
                ha_used, va_used = h1 + d / 2.0, (v1 + 400.0 - v2) / 2.0
            else:
                block += ["7=%.4f" % ha, "8=%.4f" % va, "9=%.3f" % sdm]
                ha_used, va_used = r4(ha), r4(va)
            job += block
            ce, cn, cz = reduce((se, sn, sz), ih, orient, ha_used, va_used, float("%.3f" % sdm), pole)
            area += ["5=%s" % name, "4=%s" % t.code(u, v), "37=%.3f" % cn, "38=%.3f" % ce, "39=%.3f" % cz]
    base = os.path.join(outdir, "track%d" % t.number)
    with open(base + ".job", "w", newline="\r\n") as f:  # instruments write CRLF
        f.write("\n".join(job) + "\n")
    with open(base + ".are", "w", newline="\r\n") as f:
        f.write("\n".join(area) + "\n")
    with open(base + ".options", "w") as f:
        f.write("--axis A0,A%d --crop 0,%g,%g,%g\n" % (int(t.length), t.length, -t.width / 2, t.width / 2))
    return len(named)


def main():
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for t in make_tracks():
        n = write_track(t, outdir)
        print("track%d: %d points, %d stones, %d logs: %s" % (t.number, n, len(t.stones), len(t.logs), t.title))


if __name__ == "__main__":
    main()

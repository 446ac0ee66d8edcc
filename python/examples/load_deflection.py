"""Load-deflection curve of a tyre on flat ground, drawn with matplotlib.

    python load_deflection.py [TYRE.tir] [-o curve.png]

The tyre is pressed straight down at rest, one fresh step per deflection
(what `skog-rig static --deflections` does), and Fz is drawn against the
deflection with the contact area on a second axis. A rut profile joins
this plot once the library has soil (issue 12)."""
import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import skog  # noqa: E402


def load_deflection(params, deflections):
    ground = skog.Terrain.plane(0.0)
    r0 = params["UNLOADED_RADIUS"]
    fz, area = [], []
    for d in deflections:
        out = skog.Tyre(params).step(ground, centre=(0.0, 0.0, r0 - d), dt=1e-3)
        fz.append(out.force[2])
        area.append(out.area_elements)
    return np.array(fz), np.array(area)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tyre", nargs="?", help="tyre property file (default: the library's tyre)")
    ap.add_argument("-o", "--output", default="load_deflection.png")
    args = ap.parse_args()
    params = skog.TyreParams.load(args.tyre) if args.tyre else skog.TyreParams.default()
    deflections = np.linspace(0.0, 0.10, 201)
    fz, area = load_deflection(params, deflections)

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(deflections * 1e3, fz / 1e3, label="Fz")
    ax.set_xlabel("deflection, mm")
    ax.set_ylabel("Fz, kN")
    ax2 = ax.twinx()
    ax2.plot(deflections * 1e3, area, "--", color="tab:orange", label="contact area")
    ax2.set_ylabel("contact area (elements), m²")
    ax.set_title(args.tyre or "the library's default tyre", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    for d in (0.02, 0.04, 0.06):
        k = int(round(d / 0.0005))
        print("deflection %.0f mm: Fz %.1f kN, area %.3f m2" % (d * 1e3, fz[k] / 1e3, area[k]))
    print("wrote %s" % args.output)


if __name__ == "__main__":
    main()

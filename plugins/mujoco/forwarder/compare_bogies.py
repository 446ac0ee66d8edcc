"""Bogie and articulation angles of two forwarder runs, by distance:
skog-sim's CSV (ODE) and skog-mjsim's (MuJoCo), both with the Skog tyre.

    python compare_bogies.py ODE.csv MUJOCO.csv [--max-rms DEG] [--max-abs DEG]

Prints one line per angle (ranges, RMS and largest difference, the
correlation) and exits 1 when an angle differs by more than the limits."""
import argparse
import csv
import sys

import numpy as np

ANGLES = ("bogie_fl_deg", "bogie_fr_deg", "bogie_rl_deg", "bogie_rr_deg", "articulation_roll_deg")
SHOWN = ("articulation_deg",)  # held at 0 by both steering servos: printed, not checked


def load(path):
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ode")
    ap.add_argument("mujoco")
    ap.add_argument("--max-rms", type=float, default=0.5)
    ap.add_argument("--max-abs", type=float, default=2.0)
    args = ap.parse_args()
    o, m = load(args.ode), load(args.mujoco)
    moving = o["distance_m"] > 0.05  # from the first metres on: both driving
    d = o["distance_m"][moving]
    bad = 0
    for name in ANGLES + SHOWN:
        a = o[name][moving]
        b = np.interp(d, m["distance_m"], m[name])
        rms, worst = np.sqrt(np.mean((a - b) ** 2)), np.abs(a - b).max()
        print("%-22s ODE %6.2f..%6.2f  MuJoCo %6.2f..%6.2f  RMS %.2f  max %.2f deg  corr %.4f"
              % (name, a.min(), a.max(), b.min(), b.max(), rms, worst, np.corrcoef(a, b)[0, 1]))
        bad += name in ANGLES and (rms > args.max_rms or worst > args.max_abs)
    print("over %.2f m of track" % d[-1])
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()

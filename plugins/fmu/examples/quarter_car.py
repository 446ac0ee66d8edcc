"""A quarter-car rig over a cleat, with the tyre as an FMI 3.0 FMU driven
from Python by fmpy: the master of docs/hosts.md.

    python quarter_car.py skog_tyre.fmu [--load N] [--step S] [--z0 M --omega0 RAD/S]
                          [-o out.csv]

The rig is skog-rig dynamic's (docs/skog-rig.md): a hub of mass load/g on
a vertical slide with a damper c_s, carried along +x at constant speed
over a 50 mm triangular cleat at x = 0; the wheel spins freely (inertia I).
The master steps the FMU once per communication step h from the hub state
at its start, holds the force and moment it returns over that step, and
integrates the hub with semi-implicit Euler (the damper implicit). That is
skog-rig's friction coupling (a zero-order hold at 1 ms) applied to the
whole force."""
import argparse
import math
import shutil
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

GRAVITY = 9.81  # skog-rig's


def cleat_parameters(height=0.05, offset=0.0, mu=0.8):
    """The FMU's obstacle parameters for skog-rig's cleat: a box of side
    h*sqrt(2) turned 45 degrees about y, centred on the ground."""
    half = 0.5 * height * math.sqrt(2.0)
    return {"obstacleKind": 5, "obstacleCentre_x": offset,
            "obstacleRotation_w": math.cos(math.pi / 8), "obstacleRotation_y": math.sin(math.pi / 8),
            "obstacleSize_x": half, "obstacleSize_y": 5.0, "obstacleSize_z": half,
            "obstacleMu": mu, "groundMu": mu}


class TyreFMU:
    """The FMU instantiated for co-simulation, with its variables by name."""

    def __init__(self, fmu_path, parameters, log=None):
        self.md = read_model_description(fmu_path)
        self.unzipdir = extract(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="tyre")
        self.fmu.instantiate(loggingOn=False, logMessage=log)
        try:
            self.fmu.enterInitializationMode(startTime=0.0)
            for name, value in parameters.items():
                if isinstance(value, str):
                    self.fmu.setString([self.vr[name]], [value])
                elif isinstance(value, int):
                    self.fmu.setInt32([self.vr[name]], [value])
                else:
                    self.fmu.setFloat64([self.vr[name]], [value])
            self.fmu.exitInitializationMode()  # the FMU reads its files here
        except Exception:
            self.fmu.freeInstance()
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            raise
        self.inputs = [self.vr[n] for n in ("centre_x", "centre_y", "centre_z", "axis_x", "axis_y",
                                            "axis_z", "velocity_x", "velocity_y", "velocity_z",
                                            "angularVelocity_x", "angularVelocity_y",
                                            "angularVelocity_z")]

    def step(self, t, h, centre, axis, velocity, angular_velocity, outputs):
        self.fmu.setFloat64(self.inputs, list(centre) + list(axis) + list(velocity) +
                            list(angular_velocity))
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return self.fmu.getFloat64([self.vr[n] for n in outputs])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)


def run(fmu_path, tyre="forestry_600_55_26.5_100kPa.tir", load=25000.0, speed=1.0,
        c_susp=20000.0, inertia=60.0, x_from=-1.5, x_to=1.5, h=1e-3, z0=0.62, omega0=1.6):
    """The rig from x_from to x_to; returns rows (t, x, z, vz, omega, fz, fx, my).
    z0, omega0: the hub height and spin at the start (skog-rig dynamic's
    first row is its static start; the defaults are near the 100 kPa
    tyre's at 25 kN, and the rig settles on the 1.5 m before the cleat)."""
    mass = load / GRAVITY
    tyre_fmu = TyreFMU(fmu_path, dict(cleat_parameters(), tyreFile=tyre))
    axis = (0.0, 1.0, 0.0)
    z, vz, omega = z0, 0.0, omega0
    rows = []
    n = int(round((x_to - x_from) / speed / h))
    for k in range(n + 1):
        t = k * h
        x = x_from + speed * t
        fz, fx, my = tyre_fmu.step(t, h, (x, 0.0, z), axis, (speed, 0.0, vz), (0.0, omega, 0.0),
                                   ("force_z", "force_x", "moment_y"))
        rows.append((t, x, z, vz, omega, fz, fx, my))
        # the force of this step, held over it; the damper implicit
        vz = (vz + h * (fz - load) / mass) / (1.0 + h * c_susp / mass)
        z += h * vz
        omega += h * my / inertia
    tyre_fmu.close()
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--load", type=float, default=25000.0)
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--z0", type=float, default=0.62, help="hub height at the start, m")
    ap.add_argument("--omega0", type=float, default=1.6, help="wheel spin at the start, rad/s")
    ap.add_argument("-o", "--output", default="quarter_car.csv")
    args = ap.parse_args()
    rows = run(args.fmu, load=args.load, h=args.step, z0=args.z0, omega0=args.omega0)
    with tempfile.NamedTemporaryFile("w", dir=".", delete=False) as f:
        f.write("t,x,z,vz,omega,fz,fx,my\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in r) + "\n")
    shutil.move(f.name, args.output)
    fz = [r[5] for r in rows]
    fx = [r[6] for r in rows]
    print("Fz %.1f to %.1f N, Fx %.1f to %.1f N over the cleat; wrote %s"
          % (min(fz[1000:]), max(fz), min(fx), max(fx), args.output))


if __name__ == "__main__":
    main()

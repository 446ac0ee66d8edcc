"""The tyre FMU: valid for fmpy, every FMI 3.0 function present, the
library's own numbers through it, bad parameters and unsupported calls
refused with messages, and a quarter-car rig driven by fmpy over the cleat
agreeing with skog-rig dynamic."""
import csv
import ctypes
import math
import pathlib
import re
import shutil
import subprocess
import sys

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import skog

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples"))
import quarter_car  # noqa: E402


def test_fmpy_validates_the_fmu(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_binary_exports_every_fmi3_function_and_nothing_else(fmu_path, tmp_path):
    import fmpy
    header = (pathlib.Path(fmpy.__file__).parent / "c-code" / "fmi3FunctionTypes.h").read_text()
    declared = set(re.findall(r"\b(fmi3\w+)TYPE\b", header))
    assert len(declared) > 60
    unzip = quarter_car.extract(str(fmu_path), unzipdir=str(tmp_path / "unzipped"))
    so = pathlib.Path(unzip) / "binaries" / "x86_64-linux" / "skog_tyre.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True,
                        check=True).stdout
    exported = {line.split()[-1] for line in nm.splitlines() if line.split()[1] in "TtWw"}
    assert exported == declared, (declared - exported, exported - declared)


def fmu_with(fmu_path, log, **parameters):
    return quarter_car.TyreFMU(str(fmu_path), parameters,
                               log=lambda env, status, cat, msg: log.append(msg.decode()))


def test_outputs_are_the_library_tyre_step(fmu_path, repo_top):
    tyre_file = repo_top / "tyres" / "forestry_600_55_26.5_100kPa.tir"
    log = []
    f = fmu_with(fmu_path, log, tyreFile="forestry_600_55_26.5_100kPa.tir")  # from resources
    ground = skog.Terrain.plane(0.0)
    tyre = skog.Tyre(str(tyre_file))
    names = ("force_x", "force_z", "moment_y", "Fz", "slipRatio", "slipAngle", "contactArea",
             "meanPressure", "deflection")
    for k in range(50):  # rolling, slightly driven and steered: every output moves
        state = ((0.01 * k, 0.0, 0.62), (0.05, 0.998749, 0.0), (1.0, 0.1, 0.0), (0.0, 1.7, 0.0))
        got = f.step(k * 1e-3, 1e-3, *state, outputs=names)
        o = tyre.step(ground, *state, dt=1e-3)
    want = (o.force[0], o.force[2], o.moment[1], o.fz, o.slip_ratio, o.slip_angle,
            o.area_elements, o.mean_pressure, o.deflection)
    assert list(got) == list(want)  # the same library, the same arithmetic
    assert o.fz > 20000 and abs(o.slip_angle) > 0.01 and o.slip_ratio > 0
    f.close()
    assert log == []


def test_bad_parameters_are_refused_with_the_library_message(fmu_path, tmp_path):
    log = []
    with pytest.raises(FMICallException):
        fmu_with(fmu_path, log, tyreFile=str(tmp_path / "none.tir"))
    assert log and log[-1].startswith("tyreFile: ") and "none.tir" in log[-1], log
    bad = tmp_path / "bad.grid"
    bad.write_bytes(b"not a grid\n")
    log.clear()
    with pytest.raises(FMICallException):
        fmu_with(fmu_path, log, terrainFile=str(bad))
    assert log and log[-1].startswith("terrainFile: ") and "bad.grid" in log[-1], log
    log.clear()
    with pytest.raises(FMICallException):
        fmu_with(fmu_path, log, obstacleKind=9)
    assert log and log[-1].startswith("obstacle: "), log


def test_misuse_and_unsupported_calls_are_refused(fmu_path):
    log = []
    f = fmu_with(fmu_path, log)
    with pytest.raises(FMICallException):  # a fixed parameter after initialization
        f.fmu.setFloat64([f.vr["groundMu"]], [0.5])
    assert "groundMu is a fixed parameter" in log[-1]
    with pytest.raises(FMICallException):
        f.fmu.setFloat64([f.vr["Fz"]], [1.0])
    assert "Fz is an output" in log[-1]
    with pytest.raises(FMICallException):
        f.fmu.getFMUState()
    assert "fmi3GetFMUState: not supported" in log[-1]
    with pytest.raises(FMICallException):
        f.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0)
    assert "step size" in log[-1]
    with pytest.raises(FMICallException):  # a NaN input: an error, never a NaN output
        f.step(0.0, 1e-3, (0.0, 0.0, math.nan), (0, 1, 0), (0, 0, 0), (0, 0, 0), ("Fz",))
    assert "fmi3DoStep" in log[-1] and "tyre step failed" in log[-1]
    f.fmu.freeInstance()
    lib = ctypes.CDLL(str(pathlib.Path(f.unzipdir) / "binaries" / "x86_64-linux" /
                          "skog_tyre.so"))
    lib.fmi3InstantiateModelExchange.restype = ctypes.c_void_p
    assert lib.fmi3InstantiateModelExchange(b"me", b"", b"", 0, 0, None, None) is None
    shutil.rmtree(f.unzipdir)


def read_rig_csv(path):
    rows = [line for line in path.read_text().splitlines() if not line.startswith("#")]
    table = list(csv.DictReader(rows))[1:]  # the second line holds units
    return [{k: float(v) for k, v in r.items()} for r in table]


def test_quarter_car_over_the_cleat_agrees_with_skog_rig(fmu_path, rig_build, repo_top, tmp_path):
    out = tmp_path / "rig.csv"
    tyre_file = repo_top / "tyres" / "forestry_600_55_26.5_100kPa.tir"
    subprocess.run([str(rig_build / "bin" / "skog-rig"), "dynamic", "--tyre", str(tyre_file),
                    "--load", "25000", "-o", str(out), "--no-png", "--quiet"], check=True)
    rig = read_rig_csv(out)
    fmu_rows = quarter_car.run(str(fmu_path), load=25000.0, h=1e-3, z0=rig[0]["z"],
                               omega0=rig[0]["omega"])
    by_t = {round(r[0], 6): r for r in fmu_rows}
    pairs = [(r, by_t[round(r["t"], 6)]) for r in rig if round(r["t"], 6) in by_t]
    assert len(pairs) == len(rig) == 601
    dz = max(abs(a[2] - r["z"]) for r, a in pairs)
    rms = lambda k, i: math.sqrt(sum((a[i] - r[k]) ** 2 for r, a in pairs) / len(pairs))  # noqa
    fz_rms, fx_rms = rms("fz", 5), rms("fx", 6)
    fz_peak = max(r["fz"] for r in rig)
    fx_peak = max(abs(r["fx"]) for r in rig)
    print("quarter car vs skog-rig: hub height %.2g m max, Fz RMS %.2f N, Fx RMS %.2f N "
          "(peaks %.0f N, %.0f N)" % (dz, fz_rms, fx_rms, fz_peak, fx_peak))
    assert fz_peak > 27000 and fx_peak > 2000  # the cleat was crossed
    # Tolerances: the FMU master holds the whole force for 1 ms, skog-rig only
    # the friction part (CVODE integrates the radial part); that costs
    # micrometres of hub travel and a few newtons.
    assert dz < 5e-5  # 0.05 mm
    assert fz_rms < 1e-3 * 25000  # 0.1 % of the load
    assert fx_rms < 5e-3 * fx_peak  # 0.5 % of the peak Fx
    assert max(a[5] for _, a in pairs) == pytest.approx(fz_peak, rel=5e-3)

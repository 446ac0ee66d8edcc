"""The tyre through the Python package: parameters, stepping, elements as
arrays, and agreement with skog-rig static (the same library, so to the
digits skog-rig prints)."""
import csv
import re
import subprocess

import numpy as np
import pytest

import skog


def test_params_get_set_and_errors(tyre_file, tmp_path):
    text = tyre_file.read_text()
    k1 = float(re.search(r"^K1\s*=\s*([0-9.eE+-]+)", text, re.M).group(1))
    r0 = float(re.search(r"^UNLOADED_RADIUS\s*=\s*([0-9.eE+-]+)", text, re.M).group(1))
    p = skog.TyreParams.load(tyre_file)
    assert p["UNLOADED_RADIUS"] == r0 and p["discs"] == 5  # keys are case-insensitive
    q = p.copy()
    q["K1"] = 2 * k1
    assert q["K1"] == 2 * k1 and p["K1"] == k1  # the copy is a copy
    with pytest.raises(skog.UnknownKeyError) as e:
        p["NO_SUCH_KEY"] = 1
    assert "NO_SUCH_KEY" in str(e.value)
    with pytest.raises(skog.RangeError) as e:
        p["UNLOADED_RADIUS"] = -1
    assert "UNLOADED_RADIUS" in str(e.value)
    bad = tmp_path / "bad.tir"
    bad.write_text(re.sub(r"^K1(\s*)=\s*[0-9.eE+-]+", r"K1\1= lots", text, flags=re.M))
    with pytest.raises(skog.SkogError) as e:
        skog.TyreParams.load(bad)
    assert str(bad) in str(e.value) and "K1" in str(e.value)  # file, line and key


def fz_at_rest(tyre_file, deflection):
    tyre = skog.Tyre(tyre_file)
    r0 = skog.TyreParams.load(tyre_file)["UNLOADED_RADIUS"]
    return tyre, tyre.step(skog.Terrain.plane(0.0), centre=(0.0, 0.0, r0 - deflection), dt=1e-3)


def test_static_force_matches_skog_rig(tyre_file, build, tmp_path):
    out = tmp_path / "static.csv"
    subprocess.run([str(build / "bin" / "skog-rig"), "static", "--tyre", str(tyre_file),
                    "--deflections", "0.01,0.03,0.05,0.07", "-o", str(out), "--no-png",
                    "--quiet"], check=True)
    rows = [r for r in csv.reader(l for l in out.read_text().splitlines() if l[0] != "#")]
    header, units, data = rows[0], rows[1], rows[2:]
    col = {n: i for i, n in enumerate(header)}
    assert len(data) == 4
    for row in data:
        _, o = fz_at_rest(tyre_file, float(row[col["deflection"]]))
        # skog-rig prints 10 significant digits
        assert o.force[2] == pytest.approx(float(row[col["fz"]]), rel=1e-9)
        assert o.elements_in_contact == int(row[col["elements"]])
        assert o.area_elements == pytest.approx(float(row[col["area_elements"]]), rel=1e-7)


def test_parked_tyre_is_symmetric_and_its_elements_add_up(tyre_file):
    tyre, o = fz_at_rest(tyre_file, 0.04)
    assert o.in_contact and o.fz > 0
    # at rest on flat ground: no friction, no side force, force through the centre
    assert abs(o.force[0]) < 1e-6 * o.fz and abs(o.force[1]) < 1e-6 * o.fz
    assert np.abs(o.moment).max() < 1e-6 * o.fz
    el = tyre.elements()
    assert el.shape == (tyre.element_count,) == (5 * 72,)
    touching = el[el["in_contact"] == 1]
    assert len(touching) == o.elements_in_contact
    assert np.abs(touching["tip"][:, 2]).max() < 1e-9  # tips on the plane z = 0
    # an element just at the edge touches with zero force; none pulls
    assert (touching["pressure"] >= 0).all() and touching["force"].sum() > 0
    assert (el[el["in_contact"] == 0]["force"] == 0).all()
    # left-right symmetry of the five discs (disc 0 on the right)
    by_disc = [touching[touching["disc"] == d]["force"].sum() for d in range(5)]
    assert by_disc[0] == pytest.approx(by_disc[4], rel=1e-12)
    assert by_disc[1] == pytest.approx(by_disc[3], rel=1e-12)
    # mean pressure: the load over the elements' contact area, as tyre.h defines
    assert o.mean_pressure == pytest.approx(o.fz / o.area_elements, rel=1e-6)


def test_driven_wheel_pushes_forward_and_invalid_state_raises(tyre_file):
    ground = skog.Terrain.plane(0.0)
    r0 = skog.TyreParams.load(tyre_file)["UNLOADED_RADIUS"]
    fx = {}
    for name, spin in (("driven", 2.0), ("braked", 0.5)):
        tyre = skog.Tyre(tyre_file)
        for _ in range(500):  # 0.5 s at 1 m/s: the slip relaxes to steady state
            o = tyre.step(ground, centre=(0, 0, r0 - 0.04), velocity=(1.0, 0, 0),
                          angular_velocity=(0, spin / (r0 - 0.03), 0), dt=1e-3)
        fx[name] = o.fx
        assert o.slip_ratio * (1 if name == "driven" else -1) > 0
    assert fx["driven"] > 0.1 * o.fz and fx["braked"] < -0.1 * o.fz
    with pytest.raises(skog.InvalidArgumentError) as e:
        skog.Tyre().step(ground, centre=(0, 0, float("nan")))
    assert "tyre step" in str(e.value)

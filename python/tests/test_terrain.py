"""Terrain through the Python package: grids as arrays, the file round
trip, sampling and raycasting against closed forms, errors with the
library's messages."""
import numpy as np
import pytest

import skog


def plane_grid(a=0.1, b=-0.05, c=0.3, nx=21, ny=11, dx=0.5):
    x = np.arange(nx) * dx
    y = np.arange(ny) * dx
    return c + a * x[None, :] + b * y[:, None], dx


def test_grid_arrays_round_trip_bit_exact(tmp_path):
    rng = np.random.default_rng(1)
    z = rng.normal(0, 0.05, (9, 13))
    mu = rng.uniform(0.3, 0.9, (9, 13))
    t = skog.Terrain.grid(z, x0=-1.0, y0=2.0, dx=0.1, dy=0.2, mu=mu)
    t.provenance = "pytest: seeded normal heights"
    t.save(tmp_path / "t.grid")
    back = skog.Terrain.load(tmp_path / "t.grid")
    g = back.get_grid()
    assert (g["nx"], g["ny"], g["x0"], g["y0"], g["dx"], g["dy"]) == (13, 9, -1.0, 2.0, 0.1, 0.2)
    assert np.array_equal(g["z"], z) and np.array_equal(g["mu"], mu)
    assert np.array_equal(g["dzdx"], t.get_grid()["dzdx"])
    assert back.provenance == "pytest: seeded normal heights"


def test_sample_reproduces_a_plane_and_flags_outside():
    z, dx = plane_grid()
    t = skog.Terrain.grid(z, dx=dx)
    x = np.linspace(0.1, 9.9, 50)
    y = np.linspace(0.2, 4.8, 50)
    s = t.sample(x[:, None], y[None, :])  # a 50 x 50 batch by broadcasting
    assert s["z"].shape == (50, 50) and not s["outside"].any()
    # bicubic reproduces a linear surface and its gradient (to rounding)
    assert np.abs(s["z"] - (0.3 + 0.1 * x[:, None] - 0.05 * y[None, :])).max() < 1e-12
    assert np.abs(s["dzdx"] - 0.1).max() < 1e-12 and np.abs(s["dzdy"] + 0.05).max() < 1e-12
    assert np.abs(s["mu"] - 0.8).max() < 1e-15  # bilinear of a constant, to rounding
    off = t.sample([-1.0, 5.0, 11.0], [1.0, 1.0, 1.0])
    assert off["outside"].tolist() == [True, False, True]
    assert off["z"][0] == pytest.approx(0.3 - 0.05)  # edge-held value at x = 0


def test_raycast_plane_and_sphere_closed_forms():
    slope = 0.2
    t = skog.Terrain.plane(z0=0.1, dzdx=slope)
    origins = np.array([[0.0, 0.0, 2.0], [1.0, 3.0, 2.0], [-2.0, 0.0, 5.0]])
    down = np.array([0.0, 0.0, -1.0])
    r = t.raycast(origins, down, 10.0)
    assert r["hit"].all()
    expected = origins[:, 2] - (0.1 + slope * origins[:, 0])
    assert np.abs(r["dist"] - expected).max() < 1e-9
    assert np.abs(r["point"][:, 2] - (0.1 + slope * origins[:, 0])).max() < 1e-9
    miss = t.raycast([0.0, 0.0, 2.0], [0.0, 0.0, 1.0], 10.0)  # pointing up
    assert not miss["hit"] and np.isnan(miss["dist"])
    # a sphere of radius 0.25 on a flat plane, hit from above off its axis
    flat = skog.Terrain.plane(0.0)
    flat.add_obstacle("ellipsoid", centre=(1.0, 0.0, 0.0), size=(0.25, 0.25, 0.25))
    assert flat.obstacle_count == 1
    off = 0.15
    h = flat.raycast([1.0 + off, 0.0, 3.0], down, 10.0)
    assert h["dist"] == pytest.approx(3.0 - np.sqrt(0.25**2 - off**2), abs=1e-9)


def test_bad_grid_and_file_raise_with_the_library_message(tmp_path):
    z = np.zeros((4, 4))
    z[2, 1] = np.nan
    with pytest.raises(skog.InvalidArgumentError) as e:
        skog.Terrain.grid(z, dx=0.1)
    assert "finite" in str(e.value) or "NaN" in str(e.value), str(e.value)
    assert e.value.code == -1
    bad = tmp_path / "bad.grid"
    bad.write_bytes(b"not a grid file at all\n")
    with pytest.raises(skog.FormatError) as e:
        skog.Terrain.load(bad)
    assert str(bad) in str(e.value)
    with pytest.raises(skog.SkogIOError) as e:
        skog.Terrain.load(tmp_path / "missing.grid")
    assert "missing.grid" in str(e.value)
    with pytest.raises(skog.UnsupportedError):
        skog.Terrain.plane(0.0).get_grid()
    with pytest.raises(ValueError):
        skog.Terrain.plane(0.0).add_obstacle("pyramid", (0, 0, 0), (1, 1, 1))

"""Terrain: grids (NumPy arrays in and out), planes and obstacles; sampling
and raycasting of batches of points. World frame x, y horizontal, z up, SI.

A grid's layers are arrays of shape (ny, nx): element [j, i] is the node at
(x0 + i*dx, y0 + j*dy), which is the library's row order."""
import ctypes
import os

import numpy as np

from . import _lib
from ._lib import lib
from .errors import EOUTSIDE, NOHIT, OK, raise_for

BICUBIC, BILINEAR = 0, 1
ELLIPSOID, PARABOLOID, CYLINDER, CAPSULE, BOX = 1, 2, 3, 4, 5
_OBSTACLE_KINDS = {"ellipsoid": ELLIPSOID, "paraboloid": PARABOLOID, "stone": PARABOLOID,
                   "cylinder": CYLINDER, "stump": CYLINDER, "capsule": CAPSULE, "log": CAPSULE,
                   "box": BOX, "cleat": BOX}


def _layer(a, shape, name):
    if a is None:
        return None, None
    a = np.ascontiguousarray(a, dtype=np.float64)
    if a.shape != shape:
        raise ValueError("%s has shape %s, the grid is %s" % (name, a.shape, shape))
    return a, a.ctypes.data_as(_lib.c_double_p)


def _path(path):
    return os.fsencode(os.fspath(path))


class Terrain:
    """A skog_terrain. Build one with Terrain.load, Terrain.grid or
    Terrain.plane; add obstacles and choose the interpolation before
    sharing it (a built terrain is read-only and thread-safe in C)."""

    def __init__(self, handle):
        self._handle = ctypes.c_void_p(handle)

    # --- construction ---------------------------------------------------
    @classmethod
    def load(cls, path):
        """Reads a grid file (docs/formats/grid.md)."""
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_terrain_load(_path(path), ctypes.byref(out), ctypes.byref(err)), err)
        return cls(out.value)

    @classmethod
    def grid(cls, z, x0=0.0, y0=0.0, dx=1.0, dy=None, mu=None, mu_default=0.8,
             dzdx=None, dzdy=None, d2zdxdy=None):
        """A grid terrain from z of shape (ny, nx) (copied by the library).
        Slopes None: the library differences z."""
        z = np.ascontiguousarray(z, dtype=np.float64)
        if z.ndim != 2:
            raise ValueError("z must be a 2-D array (ny, nx), not %d-D" % z.ndim)
        d = _lib.GridDesc()
        d.struct_size = ctypes.sizeof(d)
        d.ny, d.nx = z.shape
        d.x0, d.y0, d.dx = x0, y0, dx
        d.dy = dx if dy is None else dy
        d.mu_default = mu_default
        d.z = z.ctypes.data_as(_lib.c_double_p)
        keep = [z]
        for name, a in (("dzdx", dzdx), ("dzdy", dzdy), ("mu", mu), ("d2zdxdy", d2zdxdy)):
            arr, ptr = _layer(a, z.shape, name)
            keep.append(arr)
            setattr(d, name, ptr)
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_terrain_create_grid(ctypes.byref(d), ctypes.byref(out),
                                               ctypes.byref(err)), err)
        return cls(out.value)

    @classmethod
    def plane(cls, z0=0.0, dzdx=0.0, dzdy=0.0, mu=0.8):
        """The plane z = z0 + dzdx*x + dzdy*y."""
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_terrain_create_plane(z0, dzdx, dzdy, mu, ctypes.byref(out),
                                                ctypes.byref(err)), err)
        return cls(out.value)

    def close(self):
        """Frees the terrain now (also done when it is garbage-collected).
        Tyres stepped on it must not be stepped on it again."""
        if self._handle and self._handle.value:
            lib.skog_terrain_free(self._handle)
        self._handle = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def _as_parameter_(self):
        if not self._handle:
            raise ValueError("the terrain is closed")
        return self._handle

    # --- grid, file, provenance ------------------------------------------
    def save(self, path):
        """Writes a grid file (bit-exact round trip; obstacles are not saved)."""
        err = _lib.Error()
        raise_for(lib.skog_terrain_save(self, _path(path), ctypes.byref(err)), err)

    def get_grid(self):
        """The grid as a dict: nx, ny, x0, y0, dx, dy, mu_default and the
        layers z, dzdx, dzdy, mu, d2zdxdy as (ny, nx) arrays (copies).
        UnsupportedError for a plane or callback terrain."""
        d = _lib.GridDesc()
        d.struct_size = ctypes.sizeof(d)
        raise_for(lib.skog_terrain_get_grid(self, ctypes.byref(d)), what="get_grid")
        shape = (d.ny, d.nx)
        out = {k: getattr(d, k) for k in ("nx", "ny", "x0", "y0", "dx", "dy", "mu_default")}
        for name in ("z", "dzdx", "dzdy", "mu", "d2zdxdy"):
            ptr = getattr(d, name)
            out[name] = np.ctypeslib.as_array(ptr, shape).copy() if ptr else None
        return out

    @property
    def provenance(self):
        return lib.skog_terrain_provenance(self).decode(errors="replace")

    @provenance.setter
    def provenance(self, text):
        err = _lib.Error()
        raise_for(lib.skog_terrain_set_provenance(
            self, None if text is None else text.encode(), ctypes.byref(err)), err)

    def set_interpolation(self, mode):
        """"bicubic" (default) or "bilinear" (the report's (50)-(52))."""
        code = {"bicubic": BICUBIC, "bilinear": BILINEAR}.get(mode, mode)
        raise_for(lib.skog_terrain_set_interpolation(self, code), what="set_interpolation")

    def add_obstacle(self, kind, centre, size, rotation=(1.0, 0.0, 0.0, 0.0), mu=0.0):
        """A convex obstacle on top (terrain.h): kind "ellipsoid",
        "paraboloid" (stone), "cylinder" (stump), "capsule" (log) or "box"
        (cleat); rotation a unit quaternion w, x, y, z; mu <= 0: the
        ground's friction."""
        ob = _lib.Obstacle()
        ob.struct_size = ctypes.sizeof(ob)
        if isinstance(kind, str) and kind not in _OBSTACLE_KINDS:
            raise ValueError("unknown obstacle kind %r (one of %s)" %
                             (kind, ", ".join(sorted(_OBSTACLE_KINDS))))
        ob.kind = _OBSTACLE_KINDS[kind] if isinstance(kind, str) else int(kind)
        ob.centre[:] = [float(v) for v in centre]
        ob.rotation[:] = [float(v) for v in rotation]
        ob.size[:] = [float(v) for v in size]
        ob.mu = mu
        err = _lib.Error()
        raise_for(lib.skog_terrain_add_obstacle(self, ctypes.byref(ob), ctypes.byref(err)), err)

    @property
    def obstacle_count(self):
        return lib.skog_terrain_obstacle_count(self)

    # --- queries ---------------------------------------------------------
    def sample(self, x, y):
        """Height, gradient and friction at points (any broadcastable
        shapes). Returns a dict of arrays z, dzdx, dzdy, mu and the bool
        array outside (True where the point is off the grid: the values
        there are the edge-held ones)."""
        x, y = np.broadcast_arrays(np.asarray(x, dtype=np.float64),
                                   np.asarray(y, dtype=np.float64))
        shape = x.shape
        xs, ys = x.ravel(), y.ravel()
        res = np.empty((xs.size, 4))
        outside = np.zeros(xs.size, dtype=bool)
        p = _lib.TerrainPoint()
        sample = lib.skog_terrain_sample
        for k in range(xs.size):
            rc = sample(self, xs[k], ys[k], ctypes.byref(p))
            if rc == EOUTSIDE:
                outside[k] = True
            elif rc != OK:
                raise_for(rc, what="sample at (%g, %g)" % (xs[k], ys[k]))
            res[k] = (p.z, p.dzdx, p.dzdy, p.mu)
        out = {n: res[:, i].reshape(shape) for i, n in enumerate(("z", "dzdx", "dzdy", "mu"))}
        out["outside"] = outside.reshape(shape)
        return out

    def raycast(self, origins, directions, max_dist):
        """The first crossing of each ray origin + t*dir/|dir| (arrays of
        shape (..., 3)) within max_dist. Returns a dict: dist (NaN where no
        hit), hit (bool), point (..., 3) (NaN where no hit), and z, dzdx,
        dzdy, mu of the terrain at the hit."""
        o = np.asarray(origins, dtype=np.float64)
        d = np.asarray(directions, dtype=np.float64)
        o, d = np.broadcast_arrays(o, d)
        if o.shape[-1:] != (3,):
            raise ValueError("origins and directions need a last axis of 3, not %s" % (o.shape,))
        shape = o.shape[:-1]
        o2, d2 = o.reshape(-1, 3), d.reshape(-1, 3)
        n = o2.shape[0]
        dist = np.full(n, np.nan)
        terr = np.full((n, 4), np.nan)
        dist_c, p = ctypes.c_double(), _lib.TerrainPoint()
        oc, dc = (ctypes.c_double * 3)(), (ctypes.c_double * 3)()
        cast = lib.skog_terrain_raycast
        for k in range(n):
            oc[:] = o2[k].tolist()
            dc[:] = d2[k].tolist()
            rc = cast(self, oc, dc, max_dist, ctypes.byref(dist_c), ctypes.byref(p))
            if rc == OK:
                dist[k] = dist_c.value
                terr[k] = (p.z, p.dzdx, p.dzdy, p.mu)
            elif rc != NOHIT:
                raise_for(rc, what="raycast from (%g, %g, %g)" % tuple(o2[k]))
        with np.errstate(invalid="ignore"):
            unit = d2 / np.linalg.norm(d2, axis=1, keepdims=True)
        point = o2 + dist[:, None] * unit
        out = {"dist": dist.reshape(shape), "hit": ~np.isnan(dist).reshape(shape),
               "point": point.reshape(shape + (3,))}
        for i, name in enumerate(("z", "dzdx", "dzdy", "mu")):
            out[name] = terr[:, i].reshape(shape)
        return out

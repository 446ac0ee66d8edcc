"""The tyre: parameters (a property file or the default, keys as in the
file), a per-wheel Tyre that steps on a Terrain, its output and its
elements as NumPy arrays."""
import ctypes
import os

import numpy as np

from . import _lib
from ._lib import lib
from .errors import raise_for

CONTACT, OUTSIDE, SLIDING = 1, 2, 4

_VECTORS = ("force", "moment", "contact_point", "contact_normal")
_SCALARS = ("fx", "fy", "fz", "mx", "my", "mz", "slip_ratio", "slip_angle", "deflection",
            "rolling_radius", "area_superellipse", "area_elements", "mean_pressure")

# The elements as a structured array laid out exactly as skog_tyre_element,
# so the library writes straight into it.
ELEMENT_DTYPE = np.dtype({
    "names": ["struct_size", "disc", "index", "theta", "deflection", "force", "pressure", "tip",
              "in_contact"],
    "formats": [np.uintp, np.intc, np.intc, np.float64, np.float64, np.float64, np.float64,
                (np.float64, 3), np.intc],
    "offsets": [getattr(_lib.TyreElement, n).offset for n in
                ("struct_size", "disc", "index", "theta", "deflection", "force", "pressure",
                 "tip", "in_contact")],
    "itemsize": ctypes.sizeof(_lib.TyreElement),
})


class TyreParams:
    """A parameter set. p["UNLOADED_RADIUS"] reads a key, p[key] = v sets
    it (range-checked by the library: RangeError, UnknownKeyError)."""

    def __init__(self, handle):
        self._handle = ctypes.c_void_p(handle)

    @classmethod
    def default(cls):
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_tyre_params_default(ctypes.byref(out), ctypes.byref(err)), err)
        return cls(out.value)

    @classmethod
    def load(cls, path):
        """Reads a tyre property file (docs/formats/tyre.md)."""
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_tyre_params_load(os.fsencode(os.fspath(path)), ctypes.byref(out),
                                            ctypes.byref(err)), err)
        return cls(out.value)

    def copy(self):
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_tyre_params_copy(self, ctypes.byref(out), ctypes.byref(err)), err)
        return TyreParams(out.value)

    def __getitem__(self, key):
        v = ctypes.c_double()
        raise_for(lib.skog_tyre_params_get(self, key.encode(), ctypes.byref(v)),
                  what="tyre parameter %r" % key)
        return v.value

    def __setitem__(self, key, value):
        err = _lib.Error()
        raise_for(lib.skog_tyre_params_set(self, key.encode(), float(value), ctypes.byref(err)),
                  err)

    def close(self):
        if self._handle and self._handle.value:
            lib.skog_tyre_params_free(self._handle)
        self._handle = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    @property
    def _as_parameter_(self):
        if not self._handle:
            raise ValueError("the tyre parameters are closed")
        return self._handle


class TyreOutput:
    """One step's output: force, moment, contact_point, contact_normal
    (world frame, arrays of 3), fx ... mz (tyre frame, ISO 8855), slip_ratio,
    slip_angle, deflection, rolling_radius, the two contact areas,
    mean_pressure, elements_in_contact and flags (CONTACT, OUTSIDE,
    SLIDING)."""

    def __init__(self, c_out):
        for name in _VECTORS:
            setattr(self, name, np.array(getattr(c_out, name)[:]))
        for name in _SCALARS:
            setattr(self, name, getattr(c_out, name))
        self.elements_in_contact = c_out.elements_in_contact
        self.flags = c_out.flags

    @property
    def in_contact(self):
        return bool(self.flags & CONTACT)

    def __repr__(self):
        return "TyreOutput(fz=%.6g, fx=%.6g, deflection=%.6g, elements_in_contact=%d)" % (
            self.fz, self.fx, self.deflection, self.elements_in_contact)


class Tyre:
    """One wheel's tyre (its relaxation and damping states). params: a
    TyreParams, a property file path, or None for the default tyre."""

    def __init__(self, params=None):
        if params is None:
            params = TyreParams.default()
        elif not isinstance(params, TyreParams):
            params = TyreParams.load(params)
        out, err = ctypes.c_void_p(), _lib.Error()
        raise_for(lib.skog_tyre_create(params, ctypes.byref(out), ctypes.byref(err)), err)
        self._handle = ctypes.c_void_p(out.value)
        self._wheel = _lib.WheelState()
        self._wheel.struct_size = ctypes.sizeof(self._wheel)
        self._out = _lib.TyreOutput()
        self._out.struct_size = ctypes.sizeof(self._out)

    def step(self, terrain, centre, axis=(0.0, 1.0, 0.0), velocity=(0.0, 0.0, 0.0),
             angular_velocity=(0.0, 0.0, 0.0), dt=1e-3):
        """Advances the states by dt and returns the TyreOutput for the
        wheel state (world frame; axis: unit spin axis to the wheel's left)."""
        w = self._wheel
        w.centre[:] = [float(v) for v in centre]
        w.axis[:] = [float(v) for v in axis]
        w.velocity[:] = [float(v) for v in velocity]
        w.angular_velocity[:] = [float(v) for v in angular_velocity]
        raise_for(lib.skog_tyre_step(self, terrain, ctypes.byref(w), dt, ctypes.byref(self._out)),
                  what="tyre step (centre %s, dt %g)" % (list(w.centre), dt))
        return TyreOutput(self._out)

    def reset(self):
        """Back to a new tyre's state."""
        lib.skog_tyre_reset(self)

    @property
    def element_count(self):
        return lib.skog_tyre_element_count(self)

    def elements(self):
        """The last step's elements as a structured array (fields disc,
        index, theta, deflection, force, pressure, tip (3), in_contact)."""
        n = self.element_count
        buf = np.zeros(n, dtype=ELEMENT_DTYPE)
        buf["struct_size"] = ELEMENT_DTYPE.itemsize
        got = lib.skog_tyre_elements(self, buf.ctypes.data_as(ctypes.POINTER(_lib.TyreElement)),
                                     n)
        raise_for(got, what="tyre elements")
        return buf[:got]

    def close(self):
        if self._handle and self._handle.value:
            lib.skog_tyre_free(self._handle)
        self._handle = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    @property
    def _as_parameter_(self):
        if not self._handle:
            raise ValueError("the tyre is closed")
        return self._handle

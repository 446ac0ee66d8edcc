"""Skog from Python: terrain, tyre parameters and the tyre of libskog.

    import skog
    ground = skog.Terrain.plane(0.0)
    tyre = skog.Tyre()                      # the library's default tyre
    out = tyre.step(ground, centre=(0, 0, 0.70), dt=1e-3)
    print(out.fz, tyre.elements()["pressure"].max())

Errors raise skog.SkogError (subclasses by code) with the library's message.
"""
from ._lib import library_path
from ._lib import lib as _clib
from .errors import (FormatError, InvalidArgumentError, RangeError, SkogError, SkogIOError,
                     UnknownKeyError, UnsupportedError)
from .terrain import Terrain
from .tyre import CONTACT, OUTSIDE, SLIDING, ELEMENT_DTYPE, Tyre, TyreOutput, TyreParams

__version__ = "0.1.0"


def library_version():
    """The version string of the libskog actually loaded."""
    return _clib.skog_version_string().decode()


__all__ = ["Terrain", "Tyre", "TyreParams", "TyreOutput", "SkogError", "InvalidArgumentError",
           "SkogIOError", "FormatError", "RangeError", "UnknownKeyError", "UnsupportedError",
           "CONTACT", "OUTSIDE", "SLIDING", "ELEMENT_DTYPE", "library_path", "library_version"]

"""The ctypes view of libskog's public headers (lib/include/skog/*.h).

Every struct here mirrors its C declaration field for field; each carries
struct_size, which the library checks, so a mismatch is refused rather than
misread. The library is found, in order, at $SKOG_LIBRARY, at the path
recorded when the package was installed (setup.py), or as libskog.so.0 on
the loader's path."""
import ctypes
import os

c_double_p = ctypes.POINTER(ctypes.c_double)


class Error(ctypes.Structure):
    _fields_ = [("code", ctypes.c_int), ("message", ctypes.c_char * 256)]


class GridDesc(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_size_t),
        ("nx", ctypes.c_size_t), ("ny", ctypes.c_size_t),
        ("x0", ctypes.c_double), ("y0", ctypes.c_double),
        ("dx", ctypes.c_double), ("dy", ctypes.c_double),
        ("z", c_double_p), ("dzdx", c_double_p), ("dzdy", c_double_p), ("mu", c_double_p),
        ("mu_default", ctypes.c_double),
        ("d2zdxdy", c_double_p),
    ]


class TerrainPoint(ctypes.Structure):
    _fields_ = [("z", ctypes.c_double), ("dzdx", ctypes.c_double),
                ("dzdy", ctypes.c_double), ("mu", ctypes.c_double)]


class Obstacle(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_size_t),
        ("kind", ctypes.c_int),
        ("centre", ctypes.c_double * 3),
        ("rotation", ctypes.c_double * 4),
        ("size", ctypes.c_double * 3),
        ("mu", ctypes.c_double),
    ]


class WheelState(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_size_t),
        ("centre", ctypes.c_double * 3), ("axis", ctypes.c_double * 3),
        ("velocity", ctypes.c_double * 3), ("angular_velocity", ctypes.c_double * 3),
    ]


class TyreOutput(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_size_t),
        ("force", ctypes.c_double * 3), ("moment", ctypes.c_double * 3),
        ("fx", ctypes.c_double), ("fy", ctypes.c_double), ("fz", ctypes.c_double),
        ("mx", ctypes.c_double), ("my", ctypes.c_double), ("mz", ctypes.c_double),
        ("slip_ratio", ctypes.c_double), ("slip_angle", ctypes.c_double),
        ("deflection", ctypes.c_double), ("rolling_radius", ctypes.c_double),
        ("area_superellipse", ctypes.c_double), ("area_elements", ctypes.c_double),
        ("mean_pressure", ctypes.c_double),
        ("contact_point", ctypes.c_double * 3), ("contact_normal", ctypes.c_double * 3),
        ("elements_in_contact", ctypes.c_int), ("flags", ctypes.c_int),
    ]


class TyreElement(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_size_t),
        ("disc", ctypes.c_int), ("index", ctypes.c_int),
        ("theta", ctypes.c_double), ("deflection", ctypes.c_double),
        ("force", ctypes.c_double), ("pressure", ctypes.c_double),
        ("tip", ctypes.c_double * 3),
        ("in_contact", ctypes.c_int),
    ]


def _library_path():
    path = os.environ.get("SKOG_LIBRARY")
    if path:
        return path
    try:
        from . import _install_config
        if _install_config.LIBRARY:
            return _install_config.LIBRARY
    except ImportError:
        pass
    return "libskog.so.0"


def _load():
    path = _library_path()
    try:
        lib = ctypes.CDLL(path)
    except OSError as e:
        raise ImportError("skog: cannot load libskog (%s); set SKOG_LIBRARY to its path" % e)
    P = ctypes.POINTER
    vp = ctypes.c_void_p
    err = P(Error)
    d3 = ctypes.c_double * 3
    sig = {
        "skog_version_string": (ctypes.c_char_p, []),
        "skog_version_number": (ctypes.c_uint, []),
        "skog_strerror": (ctypes.c_char_p, [ctypes.c_int]),
        "skog_terrain_create_grid": (ctypes.c_int, [P(GridDesc), P(vp), err]),
        "skog_terrain_create_plane": (ctypes.c_int, [ctypes.c_double] * 4 + [P(vp), err]),
        "skog_terrain_load": (ctypes.c_int, [ctypes.c_char_p, P(vp), err]),
        "skog_terrain_save": (ctypes.c_int, [vp, ctypes.c_char_p, err]),
        "skog_terrain_free": (None, [vp]),
        "skog_terrain_set_provenance": (ctypes.c_int, [vp, ctypes.c_char_p, err]),
        "skog_terrain_provenance": (ctypes.c_char_p, [vp]),
        "skog_terrain_get_grid": (ctypes.c_int, [vp, P(GridDesc)]),
        "skog_terrain_set_interpolation": (ctypes.c_int, [vp, ctypes.c_int]),
        "skog_terrain_sample": (ctypes.c_int, [vp, ctypes.c_double, ctypes.c_double,
                                               P(TerrainPoint)]),
        "skog_terrain_raycast": (ctypes.c_int, [vp, d3, d3, ctypes.c_double, c_double_p,
                                                P(TerrainPoint)]),
        "skog_terrain_add_obstacle": (ctypes.c_int, [vp, P(Obstacle), err]),
        "skog_terrain_obstacle_count": (ctypes.c_size_t, [vp]),
        "skog_tyre_params_default": (ctypes.c_int, [P(vp), err]),
        "skog_tyre_params_load": (ctypes.c_int, [ctypes.c_char_p, P(vp), err]),
        "skog_tyre_params_copy": (ctypes.c_int, [vp, P(vp), err]),
        "skog_tyre_params_set": (ctypes.c_int, [vp, ctypes.c_char_p, ctypes.c_double, err]),
        "skog_tyre_params_get": (ctypes.c_int, [vp, ctypes.c_char_p, c_double_p]),
        "skog_tyre_params_free": (None, [vp]),
        "skog_tyre_create": (ctypes.c_int, [vp, P(vp), err]),
        "skog_tyre_reset": (None, [vp]),
        "skog_tyre_free": (None, [vp]),
        "skog_tyre_step": (ctypes.c_int, [vp, vp, P(WheelState), ctypes.c_double,
                                          P(TyreOutput)]),
        "skog_tyre_element_count": (ctypes.c_size_t, [vp]),
        "skog_tyre_elements": (ctypes.c_int, [vp, P(TyreElement), ctypes.c_size_t]),
    }
    for name, (restype, argtypes) in sig.items():
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = argtypes
    return lib, path


lib, library_path = _load()

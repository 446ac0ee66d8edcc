"""Where the tests find the repository (tyre files) and the build tree
(skog-rig): $SKOG_TOP and $SKOG_BUILD, by default this checkout's."""
import os
import pathlib

import pytest

TOP = pathlib.Path(os.environ.get("SKOG_TOP", pathlib.Path(__file__).resolve().parents[2]))
BUILD = pathlib.Path(os.environ.get("SKOG_BUILD", TOP / "build"))
TYRE_100 = TOP / "tyres" / "forestry_600_55_26.5_100kPa.tir"


@pytest.fixture
def top():
    return TOP


@pytest.fixture
def build():
    return BUILD


@pytest.fixture
def tyre_file():
    return TYRE_100

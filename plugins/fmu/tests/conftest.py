"""The FMU under test and the build it came from ($SKOG_BUILD, by default
this checkout's build/)."""
import os
import pathlib

import pytest

TOP = pathlib.Path(os.environ.get("SKOG_TOP", pathlib.Path(__file__).resolve().parents[3]))
BUILD = pathlib.Path(os.environ.get("SKOG_BUILD", TOP / "build"))


@pytest.fixture
def fmu_path():
    return BUILD / "fmu" / "skog_tyre.fmu"


@pytest.fixture
def rig_build():
    return BUILD


@pytest.fixture
def repo_top():
    return TOP

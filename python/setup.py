"""Records where libskog was at install time, so that `import skog` finds a
library that is not on the loader's path (a build tree, say).

    SKOG_LIBRARY=/path/to/libskog.so.0 pip install ./python

Without SKOG_LIBRARY the package looks for libskog.so.0 on the loader's
path at import time (an installed libskog)."""
import os

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithLibrary(build_py):
    def run(self):
        super().run()
        library = os.environ.get("SKOG_LIBRARY", "")
        if library:
            library = os.path.abspath(library)
        target = os.path.join(self.build_lib, "skog", "_install_config.py")
        with open(target, "w") as f:
            f.write('"""Written by setup.py at install time."""\nLIBRARY = %r\n' % library)


setup(cmdclass={"build_py": BuildPyWithLibrary})

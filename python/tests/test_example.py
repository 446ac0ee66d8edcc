"""The example script runs and draws its PNG (docs/hosts.md shows it)."""
import subprocess
import sys


def test_load_deflection_example(top, tyre_file, tmp_path):
    png = tmp_path / "curve.png"
    run = subprocess.run([sys.executable, str(top / "python" / "examples" / "load_deflection.py"),
                          str(tyre_file), "-o", str(png)], capture_output=True, text=True,
                         check=True)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the 40 mm point is skog-rig static's (docs/skog-rig.md: 19305 N)
    assert "deflection 40 mm: Fz 19.3 kN" in run.stdout, run.stdout

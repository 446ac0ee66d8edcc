"""The example script runs and draws its PNG (docs/hosts.md shows it), and
its figures are skog-rig static's at the same deflections."""
import csv
import subprocess
import sys


def test_load_deflection_example(top, build, tyre_file, tmp_path):
    png = tmp_path / "curve.png"
    run = subprocess.run([sys.executable, str(top / "python" / "examples" / "load_deflection.py"),
                          str(tyre_file), "-o", str(png)], capture_output=True, text=True,
                         check=True)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = tmp_path / "static.csv"
    subprocess.run([str(build / "bin" / "skog-rig"), "static", "--tyre", str(tyre_file),
                    "--deflections", "0.02,0.04,0.06", "-o", str(table), "--no-png", "--quiet"],
                   check=True)
    lines = [l for l in table.read_text().splitlines() if not l.startswith("#")]
    rows = list(csv.DictReader(lines))[1:]
    for r in rows:
        line = "deflection %.0f mm: Fz %.1f kN" % (float(r["deflection"]) * 1e3,
                                                  float(r["fz"]) / 1e3)
        assert line in run.stdout, (line, run.stdout)

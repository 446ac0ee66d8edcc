"""A figure of the table against a factor, one line per combination of
the other varying parameters, as a PNG by gnuplot (pngcairo). A factor
whose values are not all numbers (a tyre file) is placed at even steps
and labelled by its values' file names."""
import os
import shutil
import subprocess

from .errors import SweepError, UsageError
from .outputs import temporary_beside
from .summary import is_number


def label(v):
    return os.path.basename(v) if os.sep in v else v


def quote(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def plot(header, table, figure, factor, varying, out):
    if figure not in header[2:]:
        raise UsageError(f"--plot {figure}: not a column of the table (see its header)")
    if factor not in varying:
        raise UsageError(f"--against {factor}: not a factor of the sweep ({', '.join(varying) or 'none'})")
    if not shutil.which("gnuplot"):
        raise SweepError("gnuplot: not found (Debian: apt-get install gnuplot-nox)")
    fi, xi = header.index(figure), header.index(factor)
    others = [header.index(k) for k in varying if k != factor]
    rows = [r for r in table if r[1] == "complete" and is_number(r[fi])]
    if not rows:
        raise SweepError(f"--plot {figure}: no complete run has a value")
    xs = []
    for r in table:
        if r[xi] not in xs:
            xs.append(r[xi])
    numeric = all(is_number(x) for x in xs)
    series = {}
    for r in rows:
        key = ", ".join(f"{header[i]} {label(r[i])}" for i in others) or figure
        x = r[xi] if numeric else str(xs.index(r[xi]))
        series.setdefault(key, []).append((float(x), r[fi]))
    script = [
        "set terminal pngcairo size 900,560 font 'sans,11' noenhanced",
        "set output OUT",
        f"set title {quote(f'{figure} against {factor}')} noenhanced",
        f"set xlabel {quote(factor)} noenhanced",
        f"set ylabel {quote(figure)} noenhanced",
        "set key below noenhanced",
        "set grid",
    ]
    if not numeric:
        tics = ", ".join(f"{quote(label(x))} {i}" for i, x in enumerate(xs))
        script += [f"set xtics ({tics})", f"set xrange [-0.5:{len(xs) - 0.5}]"]
    plots = []
    for n, (key, pts) in enumerate(series.items()):
        script.append(f"$d{n} << EOD")
        script += [f"{x!r} {y}" for x, y in sorted(pts)]
        script.append("EOD")
        plots.append(f"$d{n} using 1:2 with linespoints lw 2 pt 7 title {quote(key)}")
    script.append("plot " + ", ".join(plots))
    fd, tmp = temporary_beside(out)
    os.close(fd)
    try:
        text = "\n".join(script).replace("set output OUT", f"set output {quote(tmp)}") + "\n"
        p = subprocess.run(["gnuplot"], input=text, capture_output=True, text=True, timeout=120)
        if p.returncode != 0 or os.path.getsize(tmp) == 0:
            msg = (p.stderr.strip().splitlines() or ["no output"])[-1]
            raise SweepError(f"gnuplot failed for {out}: {msg}")
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)

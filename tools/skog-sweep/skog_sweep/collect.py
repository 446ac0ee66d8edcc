"""One table of all runs: the id, the run's state, its parameters (as the
sweep file gives them) and the figures of its summary (summary.py), the
timing last. Tab-separated, a header line; '-' where a run has no value
(not complete, or a figure its summary lacks)."""
import os

from . import plan
from .execute import COMPLETE, SUMMARY
from .outputs import write_atomic
from .summary import parse


def gather(ws, runs, timing=True):
    params = plan.columns(ws.sweep)
    rows, fig_cols, time_cols = [], [], []
    for r in runs:
        state = ws.state(r)
        figs, tim = [], []
        if state == COMPLETE:
            with open(os.path.join(ws.run_dir(r), SUMMARY), errors="replace") as f:
                figs, tim = parse(f.read())
        for cols, got in ((fig_cols, figs), (time_cols, tim)):
            for name, _ in got:
                if name not in cols:
                    cols.append(name)
        rows.append((r, state, dict(figs), dict(tim)))
    header = ["id", "state"] + params + fig_cols + (time_cols if timing else [])
    table = []
    for r, state, figs, tim in rows:
        row = [r.id, state] + [r.params.get(k, "-") for k in params]
        row += [figs.get(c, "-") for c in fig_cols]
        if timing:
            row += [tim.get(c, "-") for c in time_cols]
        table.append(row)
    return header, table


def tsv(header, table):
    return "".join("\t".join(row) + "\n" for row in [header] + table)


def write(path, header, table):
    write_atomic(path, tsv(header, table))


def align(rows):
    """Rows of text as columns two blanks apart (plan, status, --show)."""
    widths = [max(len(r[j]) for r in rows) for j in range(len(rows[0]))]
    return "".join("  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip() + "\n" for r in rows)


def aligned(header, table, columns):
    idx = [header.index(c) for c in columns]
    return align([[header[i] for i in idx]] + [[row[i] for i in idx] for row in table])
